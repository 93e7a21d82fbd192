// Error of the a3 model's precomputed tables against the exact link model, sample by sample
// on mission paths (10 km, 1 m samples, h = 150 m):
//   - tile powers (tile_powers.hpp): each tile candidate's interpolated mean power against
//     its exact one, in dB;
//   - corner states (corner_states.hpp): the second to fourth strongest cells' interpolated
//     SINR and rate against their exact ones, how often the table answers, and how often
//     its connectivity differs from the exact one, for several hole bands on the sub-grids.
// Usage: a3_shortcut_error [MISSIONS, default 10]. Exit 2 on a bad argument.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "skylink/mission/mission_world.hpp"

namespace {

using namespace skylink;

struct Errors {
  std::vector<double> values;
  void add(double v) { values.push_back(std::abs(v)); }
  std::string summary() {
    if (values.empty()) return "-";
    std::sort(values.begin(), values.end());
    const double mean =
        std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
    const double p99 =
        values[static_cast<std::size_t>(0.99 * static_cast<double>(values.size() - 1))];
    char text[96];
    std::snprintf(text, sizeof text, "%.4f / %.4f / %.4f", mean, p99, values.back());
    return text;
  }
};

struct BandTally {
  double band_rel = 0.0;
  std::size_t answered = 0, flips = 0;
  Errors sinr_dB, rate_rel;
};

}  // namespace

int main(int argc, char** argv) {
  const int missions = argc > 1 ? std::atoi(argv[1]) : 10;
  if (missions < 1) {
    std::fprintf(stderr, "a3_shortcut_error: MISSIONS: got '%s', allowed a whole number >= 1\n",
                 argc > 1 ? argv[1] : "");
    return 2;
  }
  Scenario scenario;
  scenario.link.handover.model = "a3";
  const MissionWorld world(scenario);
  const LinkModel& model = world.link_model();
  const double altitude_m = scenario.uav.altitude_m;
  const auto context = world.measurement_context(altitude_m);
  const TilePowers& tiles = *context->tile_powers;
  const CornerStates& corners = *context->corner_states;

  Errors power_dB, near_power_dB;
  std::vector<BandTally> bands;
  for (const double band : {0.0, 0.001, 0.01, 0.025, kHoleBand_rel}) {
    BandTally tally;
    tally.band_rel = band;
    bands.push_back(tally);
  }
  std::size_t asked = 0;
  LinkWorkspace ws = model.make_workspace();
  std::vector<double> los(model.cell_count()), nlos(model.cell_count()), p_los(model.cell_count());
  std::vector<double> exact_los(model.cell_count()), exact_nlos(model.cell_count()),
      exact_p(model.cell_count());
  std::vector<std::int32_t> order(model.cell_count());
  std::vector<std::int32_t> exact_entries;
  for (int m = 1; m <= missions; ++m) {
    const MissionPlan plan = make_mission_plan(scenario, static_cast<std::uint64_t>(m));
    const double length_m = plan.trajectory->length_m();
    for (double s_m = 0.0; s_m < length_m; s_m += plan.sample_spacing_m) {
      const Point2 xy = plan.trajectory->position_at(s_m);
      const Position3 p{xy.x_m, xy.y_m, altitude_m};
      const auto cells = tiles.powers_at(p, los.data(), nlos.data(), p_los.data(), exact_entries);
      model.state_powers_mW(p, cells.data(), cells.size(), exact_los.data(), exact_nlos.data(),
                            exact_p.data());
      // The entries the table leaves to the exact model are exact by construction.
      for (const std::int32_t k : exact_entries) {
        const auto e = static_cast<std::size_t>(k);
        los[e] = exact_los[e];
        nlos[e] = exact_nlos[e];
        p_los[e] = exact_p[e];
      }
      double strongest_mW = 0.0;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        strongest_mW =
            std::max(strongest_mW, mean_over_los_state(exact_p[k], exact_los[k], exact_nlos[k]));
      }
      for (std::size_t k = 0; k < cells.size(); ++k) {
        const double exact_mW = mean_over_los_state(exact_p[k], exact_los[k], exact_nlos[k]);
        const double error_dB =
            10.0 * std::log10(mean_over_los_state(p_los[k], los[k], nlos[k]) / exact_mW);
        power_dB.add(error_dB);
        if (exact_mW > 0.1 * strongest_mW) near_power_dB.add(error_dB);
      }
      // The runners-up at p, exactly.
      model.compute_powers(p, ws);
      std::iota(order.begin(), order.end(), 0);
      std::partial_sort(order.begin(), order.begin() + 4, order.end(),
                        [&](std::int32_t a, std::int32_t b) {
                          return ws.powers.mean_mW[a] > ws.powers.mean_mW[b];
                        });
      for (int r = 1; r < 4; ++r) {
        const std::int32_t cell = order[static_cast<std::size_t>(r)];
        const LinkMetrics exact = model.metrics(ws, static_cast<std::size_t>(cell));
        ++asked;
        for (BandTally& b : bands) {
          LinkState state;
          if (!corners.state(p, cell, state, b.band_rel)) continue;
          ++b.answered;
          b.flips += state.disconnected != exact.disconnected ? 1 : 0;
          b.sinr_dB.add(state.sinr_dB - exact.sinr_dB);
          // Relative to the exact rate, or to the target where the rate is below it.
          b.rate_rel.add((state.rate_bps - exact.rate_bps) /
                         std::max(exact.rate_bps, model.target_rate_bps()));
        }
      }
    }
  }
  std::printf("a3 tables against the exact model, %d missions (10 km, 1 m samples, h = %.0f m)\n",
              missions, altitude_m);
  std::printf(
      "tile powers: %.1f %% of entries evaluated exactly; %zu candidate powers, error "
      "[dB] mean / p99 / max: %s\n",
      100.0 * tiles.exact_fraction(), power_dB.values.size(), power_dB.summary().c_str());
  std::printf("  of them within 10 dB of the tile's strongest: %zu, error [dB]: %s\n",
              near_power_dB.values.size(), near_power_dB.summary().c_str());
  std::printf("corner states: %zu runner-up states asked (2nd-4th strongest cell per sample)\n",
              asked);
  std::printf(
      "| hole band | answered | connectivity flips | SINR error [dB] mean / p99 / max | "
      "rate error [rel] mean / p99 / max |\n| --- | --- | --- | --- | --- |\n");
  for (BandTally& b : bands) {
    std::printf("| %.1f %% | %.1f %% | %zu | %s | %s |\n", 100.0 * b.band_rel,
                100.0 * static_cast<double>(b.answered) / static_cast<double>(asked), b.flips,
                b.sinr_dB.summary().c_str(), b.rate_rel.summary().c_str());
  }
  return 0;
}
