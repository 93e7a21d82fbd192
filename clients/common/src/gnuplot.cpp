#include "skylink/client/gnuplot.hpp"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <filesystem>
#include <fstream>

#include "skylink/client/spawn.hpp"

namespace skylink::client {

namespace {

PlotResult run_in_folder(const std::filesystem::path& script, const std::string& png) {
  SpawnOptions options;
  options.search_path = true;
  options.stdout_to_stderr = true;  // stdout may carry a command's table
  options.working_dir = script.parent_path().empty() ? "." : script.parent_path().string();
  // The script by its name in its folder: no path of the user's is ever parsed.
  const std::vector<std::string> argv{"gnuplot", script.filename().string()};
  int code = -1;
  try {
    code = wait_process(spawn_process(argv, options));
  } catch (const SpawnError& e) {
    if (e.error_code() == ENOENT || e.error_code() == EACCES) {
      spdlog::error(
          "plot: gnuplot is not installed (not found on PATH), so {} was not drawn; "
          "install it with scripts/install-deps.sh (Debian package gnuplot-nox)",
          png);
      return PlotResult::no_gnuplot;
    }
    spdlog::error("plot: {}, so {} was not drawn", e.what(), png);
    return PlotResult::failed;
  }
  if (code != 0) {
    spdlog::error(
        "plot: gnuplot failed on {} (exit {}; its messages are above), so {} was "
        "not drawn",
        script.string(), code, png);
    return PlotResult::failed;
  }
  return PlotResult::drawn;
}

}  // namespace

PlotResult run_gnuplot(const std::string& script_path) {
  const std::filesystem::path script(script_path);
  const std::filesystem::path png = script.parent_path() / (script.stem().string() + ".png");
  const PlotResult result = run_in_folder(script, png.filename().string());
  if (result != PlotResult::drawn) {
    // gnuplot leaves a blank image when it fails, and a former run's would not match the new
    // data: no picture is better than a wrong one.
    std::error_code ec;
    std::filesystem::remove(png, ec);
  }
  return result;
}

bool write_and_run_gnuplot(const std::string& script_path, const std::string& script) {
  std::ofstream out(script_path);
  out << script;
  out.close();
  if (!out) {
    spdlog::error("plot: cannot write {}", script_path);
    return false;
  }
  return run_gnuplot(script_path) == PlotResult::drawn;
}

}  // namespace skylink::client
