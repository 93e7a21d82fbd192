#include "skylink/agent/fleet_report.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "skylink/common/csv.hpp"
#include "skylink/common/field_error.hpp"

namespace skylink::agent {
namespace {

const char* const kIndicatorNames[4] = {"travel_time_s", "mean_power_W", "disconnected_s",
                                        "ho_rate_per_s"};
const char* const kIndicatorLabels[4] = {"T_tr [s]", "P [W]", "T_D [s]", "HO rate [1/s]"};

std::array<double, 4> as_array(const IndicatorMeans& m) {
  return {m.travel_time_s, m.mean_power_W, m.disconnected_s, m.ho_rate_per_s};
}

MissionSummary summary_from_json(const nlohmann::json& j) {
  MissionSummary s;
  s.segments = j.at("segments").get<std::size_t>();
  s.distance_m = j.at("distance_m").get<double>();
  s.travel_time_s = j.at("travel_time_s").get<double>();
  s.energy_J = j.at("energy_J").get<double>();
  s.mean_power_W = j.at("mean_power_W").get<double>();
  s.disconnected_s = j.at("disconnected_s").get<double>();
  s.handovers = j.at("handovers").get<std::uint32_t>();
  s.ho_rate_per_s = j.at("ho_rate_per_s").get<double>();
  s.ho_rate_per_km = j.at("ho_rate_per_km").get<double>();
  s.mean_speed_mps = j.at("mean_speed_mps").get<double>();
  return s;
}

}  // namespace

FleetRuns read_fleet_runs(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw std::runtime_error("fleet folder " + dir + " does not exist");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.rfind("uav-", 0) == 0 &&
        fs::exists(entry.path() / "summary.json")) {
      files.push_back(entry.path() / "summary.json");
    }
  }
  std::sort(files.begin(), files.end());  // the same order whatever the file system's
  FleetRuns runs;
  runs.dir = dir;
  for (const fs::path& file : files) {
    std::ifstream in(file);
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      const auto seed = j.at("seed").get<std::uint64_t>();
      if (runs.policy.empty()) runs.policy = j.at("policy").get<std::string>();
      if (!runs.by_seed.emplace(seed, summary_from_json(j)).second) ++runs.duplicate_seeds;
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("cannot read " + file.string() + ": " + e.what());
    }
  }
  return runs;
}

FleetComparison compare_fleets(const FleetRuns& learner, const FleetRuns& benchmark,
                               const std::array<double, 4>& weights) {
  FleetComparison c;
  c.learner_policy = learner.policy;
  c.benchmark_policy = benchmark.policy;
  c.weights = weights;
  std::vector<MissionSummary> l, b;
  for (const auto& [seed, summary] : learner.by_seed) {
    const auto it = benchmark.by_seed.find(seed);
    if (it == benchmark.by_seed.end()) {
      ++c.learner_only;
      continue;
    }
    l.push_back(summary);
    b.push_back(it->second);
  }
  c.matched = l.size();
  c.benchmark_only = benchmark.by_seed.size() - c.matched;
  if (c.matched == 0) {
    throw std::runtime_error("no rd_seed is flown in both " + learner.dir + " and " +
                             benchmark.dir + ": fly both fleets with the same --seed-base");
  }
  c.learner = mean_indicators(l);
  c.benchmark = mean_indicators(b);
  const auto lv = as_array(c.learner), bv = as_array(c.benchmark);
  for (std::size_t i = 0; i < 4; ++i) c.ratios[i] = indicator_ratio(lv[i], bv[i]);
  c.f = objective_f(c.learner, c.benchmark, weights);
  return c;
}

std::array<double, 4> parse_weights(const std::string& text, const std::string& field) {
  const std::vector<std::string> items = split_csv_line(text);
  if (items.size() != 4) {
    throw InputError({{field, text.empty() ? "no values" : std::to_string(items.size()) + " values",
                       "4 values a1,a2,a3,a4"}});
  }
  // The checks and the messages of `skylink sweep --weights` (validate_sweep).
  FieldErrors errors;
  std::array<double, 4> w{};
  double sum = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto v = parse_csv_number(items[i]);
    if (!v || !std::isfinite(*v) || *v < 0.0) {
      errors.push_back({field, items[i], "each >= 0"});
      continue;
    }
    w[i] = *v;
    sum += *v;
  }
  if (errors.empty() && std::abs(sum - 1.0) > 1e-9) {
    errors.push_back({field, "sum " + format_number(sum), "four weights summing to 1"});
  }
  if (!errors.empty()) throw InputError(std::move(errors));
  return w;
}

std::string format_comparison(const FleetComparison& c) {
  const auto lv = as_array(c.learner), bv = as_array(c.benchmark);
  std::string text =
      fmt::format("fleet report: learner {} against benchmark {} on {} common trajectories",
                  c.learner_policy, c.benchmark_policy, c.matched);
  if (c.learner_only + c.benchmark_only > 0) {
    text += fmt::format(" ({} learner-only and {} benchmark-only UAVs left out)", c.learner_only,
                        c.benchmark_only);
  }
  text += fmt::format("\n  {:<14} {:>14} {:>14} {:>10}\n", "PI", c.learner_policy,
                      c.benchmark_policy, "ratio");
  for (std::size_t i = 0; i < 4; ++i) {
    text += fmt::format("  {:<14} {:>14.6g} {:>14.6g} {:>10.4f}\n", kIndicatorLabels[i], lv[i],
                        bv[i], c.ratios[i]);
  }
  text += fmt::format("  f = {:.4f} with weights a = {},{},{},{} (f = 1 for the benchmark)", c.f,
                      format_number(c.weights[0]), format_number(c.weights[1]),
                      format_number(c.weights[2]), format_number(c.weights[3]));
  return text;
}

nlohmann::json comparison_json(const FleetComparison& c) {
  const auto lv = as_array(c.learner), bv = as_array(c.benchmark);
  nlohmann::json learner, benchmark, ratios;
  for (std::size_t i = 0; i < 4; ++i) {
    learner[kIndicatorNames[i]] = lv[i];
    benchmark[kIndicatorNames[i]] = bv[i];
    ratios[kIndicatorNames[i]] = c.ratios[i];
  }
  return {{"learner_policy", c.learner_policy},
          {"benchmark_policy", c.benchmark_policy},
          {"matched_uavs", c.matched},
          {"learner_only_uavs", c.learner_only},
          {"benchmark_only_uavs", c.benchmark_only},
          {"learner_mean", learner},
          {"benchmark_mean", benchmark},
          {"ratio", ratios},
          {"weights", c.weights},
          {"f", c.f}};
}

void write_comparison_csv(const std::string& path, const FleetComparison& c) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  const auto lv = as_array(c.learner), bv = as_array(c.benchmark);
  out << "indicator,learner,benchmark,ratio,weight\n";
  for (std::size_t i = 0; i < 4; ++i) {
    out << kIndicatorNames[i] << ',' << format_number(lv[i]) << ',' << format_number(bv[i]) << ','
        << format_number(c.ratios[i]) << ',' << format_number(c.weights[i]) << '\n';
  }
  out << "f,,," << format_number(c.f) << ",\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace skylink::agent
