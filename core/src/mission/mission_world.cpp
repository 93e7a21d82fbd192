#include "skylink/mission/mission_world.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "skylink/mission/exact_sampler.hpp"
#include "skylink/mobility/random.hpp"
#include "skylink/network/cells_csv.hpp"
#include "skylink/radiomap/radio_map.hpp"

namespace skylink {
namespace {

std::shared_ptr<const std::vector<std::int32_t>> ids_of(const Cells& cells) {
  auto ids = std::make_shared<std::vector<std::int32_t>>();
  ids->reserve(cells.size());
  for (const Cell& c : cells) ids->push_back(c.cell_id);
  return ids;
}

// Rng::derive_seed stream of the a3 model's measurements ("meas").
constexpr std::uint64_t kMeasurementStream = 0x6d656173;

}  // namespace

MissionWorld::MissionWorld(const Scenario& scenario)
    : MissionWorld(scenario, build_network(scenario)) {}

MissionWorld::MissionWorld(const Scenario& scenario, Cells cells)
    : scenario_(scenario),
      link_(scenario, cells),
      power_(scenario.uav.power),
      cell_ids_(ids_of(cells)) {}

std::unique_ptr<LinkSampler> MissionWorld::make_exact_sampler() const {
  return std::make_unique<ExactSampler>(link_, scenario_.link.handover_hysteresis_dB);
}

std::shared_ptr<const RadioMap> MissionWorld::radio_map(double altitude_m) const {
  std::lock_guard lock(maps_mutex_);
  auto& map = maps_[altitude_m];
  if (!map) {
    map = load_or_build_radio_map(scenario_, link_, altitude_m,
                                  std::max(1u, std::thread::hardware_concurrency()));
  }
  return map;
}

std::unique_ptr<LinkSampler> MissionWorld::make_sampler(double altitude_m) const {
  if (!scenario_.radio_map.enabled) return make_exact_sampler();
  return std::make_unique<RadioMapSampler>(radio_map(altitude_m), link_,
                                           scenario_.link.handover_hysteresis_dB);
}

Mission MissionWorld::make_mission(std::uint64_t seed) const {
  return make_mission(make_mission_plan(scenario_, seed));
}

std::shared_ptr<const MeasurementContext> MissionWorld::measurement_context(
    double altitude_m) const {
  std::lock_guard lock(maps_mutex_);
  auto& context = contexts_[altitude_m];
  if (!context) {
    // Whole tiles covering the area: the last row and column may reach past its edge.
    GridSpec spec = radio_map_spec(scenario_, altitude_m);
    spec.step_m = kNeighbourTile_m;
    spec.x_max_m =
        spec.x_min_m + std::max(1.0, std::ceil((spec.x_max_m - spec.x_min_m) / kNeighbourTile_m)) *
                           kNeighbourTile_m;
    spec.y_max_m =
        spec.y_min_m + std::max(1.0, std::ceil((spec.y_max_m - spec.y_min_m) / kNeighbourTile_m)) *
                           kNeighbourTile_m;
    const HandoverConfig& config = scenario_.link.handover;
    auto built = std::make_shared<MeasurementContext>();
    built->link = &link_;
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    const auto t0 = std::chrono::steady_clock::now();
    auto table = std::make_shared<const NeighbourTable>(build_neighbour_table(
        link_, spec, static_cast<std::size_t>(config.measured_cells) + 1, threads));
    // Interpolated candidate powers only with fading: without it the measurements are
    // deterministic, and rank cells by their exact mean powers as the ideal model does.
    auto powers =
        config.fading ? std::make_shared<const TilePowers>(link_, table, threads) : nullptr;
    auto states = std::make_shared<const CornerStates>(link_, spec, threads);
    const double tiles = static_cast<double>(table->begin.size() - 1);
    spdlog::info(
        "a3: tile table h={} m: {:.0f} tiles of {} m, {:.1f} candidates each, "
        "{:.1f} MB (cells {:.1f}, corner powers {:.1f}, corner states {:.1f}), {:.1f} % of "
        "powers exact, {} hole-edge sub-grids, built in {:.2f} s",
        altitude_m, tiles, kNeighbourTile_m, static_cast<double>(table->cells.size()) / tiles,
        static_cast<double>(table->memory_bytes() + (powers ? powers->memory_bytes() : 0) +
                            states->memory_bytes()) /
            1e6,
        static_cast<double>(table->memory_bytes()) / 1e6,
        static_cast<double>(powers ? powers->memory_bytes() : 0) / 1e6,
        static_cast<double>(states->memory_bytes()) / 1e6,
        powers ? 100.0 * powers->exact_fraction() : 100.0, states->refined_pairs(),
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    built->neighbours = std::move(table);
    built->tile_powers = std::move(powers);
    built->corner_states = std::move(states);
    built->config = config;
    built->carrier_GHz = scenario_.network.carrier_GHz;
    built->nakagami_m_los = scenario_.channel.nakagami_m_los;
    built->nakagami_m_nlos = scenario_.channel.nakagami_m_nlos;
    context = std::move(built);
  }
  return context;
}

Mission MissionWorld::make_mission(MissionPlan plan) const {
  if (scenario_.link.handover.model != "a3") return Mission(std::move(plan), power_, cell_ids_);
  // The fading and LoS draws of a mission have their own stream of the mission seed.
  A3Link link(measurement_context(plan.altitude_m),
              Rng::derive_seed(plan.seed, kMeasurementStream));
  return Mission(std::move(plan), power_, cell_ids_, std::move(link));
}

}  // namespace skylink
