// skylink-fleet-report: a learner fleet against a benchmark fleet, both written by
// skylink-agent on the same seeds: mean T_tr, P, T_D and HO rate of each, f, and a bar chart.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "skylink/agent/fleet_report.hpp"
#include "skylink/client/output_files.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/client/version.hpp"
#include "skylink/common/field_error.hpp"

namespace {

// --weights, else --config's learning.objective_weights, else the learner's scenario.yaml
// (skylink-agent writes it), else the paper scenario's.
std::array<double, 4> weights_of(const std::string& weights, const std::string& config,
                                 const std::string& learner_dir) {
  if (!weights.empty()) return skylink::agent::parse_weights(weights, "--weights");
  std::string path = config;
  if (path.empty() && std::filesystem::exists(learner_dir + "/scenario.yaml")) {
    path = learner_dir + "/scenario.yaml";
  }
  return skylink::client::load_scenario_arg(path).learning.objective_weights;
}

}  // namespace

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("fleet-report");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");

  CLI::App app{"skylink-fleet-report: a learner fleet against a benchmark fleet on the same seeds"};
  std::string learner, benchmark, weights, config, out;
  bool plot = true;
  app.add_option("--learner", learner, "skylink-agent --out folder of the learner")->required();
  app.add_option("--benchmark", benchmark, "skylink-agent --out folder of the benchmark")
      ->required();
  app.add_option(
      "--weights", weights,
      "a1,a2,a3,a4 of f for T_tr, P, T_D, HO rate (default: learning.objective_weights)");
  app.add_option("--config", config, "Scenario YAML for the default weights");
  app.add_option("--out", out, "Output folder")->required();
  app.add_flag("!--no-plot", plot, "Skip fleet_report.png");
  app.set_version_flag("--version",
                       std::string("skylink-fleet-report ") + skylink::client::kVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad command line is bad input, as in every tool.
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    // Every bad input at once: the two folders and the weights.
    skylink::FieldErrors errors;
    auto check_folder = [&errors](const char* option, const std::string& dir) {
      if (!std::filesystem::is_directory(dir)) {
        errors.push_back({option, dir, "an existing skylink-agent --out folder"});
      }
    };
    check_folder("--learner", learner);
    check_folder("--benchmark", benchmark);
    std::array<double, 4> w{};
    try {
      w = weights_of(weights, config, learner);
    } catch (const skylink::InputError& e) {
      errors.insert(errors.end(), e.errors().begin(), e.errors().end());
    }
    if (!errors.empty()) throw skylink::InputError(std::move(errors));
    const auto comparison = skylink::agent::compare_fleets(
        skylink::agent::read_fleet_runs(learner), skylink::agent::read_fleet_runs(benchmark), w);
    std::printf("%s\n", skylink::agent::format_comparison(comparison).c_str());
    skylink::client::ensure_directory(out);
    skylink::agent::write_comparison_csv(out + "/fleet_report.csv", comparison);
    skylink::client::write_json_file(out + "/fleet_report.json",
                                     skylink::agent::comparison_json(comparison));
    if (plot && !skylink::agent::plot_comparison(comparison, out)) {
      spdlog::error("fleet-report: fleet_report.png failed (see above); CSV and JSON are written");
      return 1;
    }
    spdlog::info("fleet-report: wrote {}/fleet_report.{{csv,json{}}}", out, plot ? ",png" : "");
    return 0;
  } catch (const skylink::InputError& e) {
    spdlog::error("fleet-report: {} bad input field(s):", e.errors().size());
    for (const auto& error : e.errors()) spdlog::error("  {}", error.to_string());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("fleet-report: {}", e.what());
    return 1;
  }
}
