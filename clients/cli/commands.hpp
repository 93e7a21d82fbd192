// Subcommands of `skylink`. Each adds itself to the app; its callback stores the exit code:
// 0 done, 1 failed while running, 2 bad input (every bad field is reported).
#pragma once

#include <CLI/CLI.hpp>

namespace skylink::cli {

void add_probe_command(CLI::App& app, int& exit_code);
void add_map_command(CLI::App& app, int& exit_code);
void add_power_command(CLI::App& app, int& exit_code);
void add_cells_command(CLI::App& app, int& exit_code);
void add_fly_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);

// Runs `body`, turning InputError into exit code 2 and other exceptions into 1, logged.
int run_command(const char* name, const std::function<void()>& body);

}  // namespace skylink::cli
