#include "skylink/mission/mission_world.hpp"

#include "skylink/mission/exact_sampler.hpp"
#include "skylink/network/cells_csv.hpp"
#include "skylink/radiomap/radio_map.hpp"

#include <algorithm>
#include <thread>

namespace skylink {
namespace {

std::shared_ptr<const std::vector<std::int32_t>> ids_of(const Cells& cells) {
  auto ids = std::make_shared<std::vector<std::int32_t>>();
  ids->reserve(cells.size());
  for (const Cell& c : cells) ids->push_back(c.cell_id);
  return ids;
}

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

Mission MissionWorld::make_mission(MissionPlan plan) const {
  return Mission(std::move(plan), power_, cell_ids_);
}

}  // namespace skylink
