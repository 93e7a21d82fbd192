#include "skylink/mission/mission_world.hpp"

#include "skylink/mission/exact_sampler.hpp"
#include "skylink/network/cells_csv.hpp"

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

Mission MissionWorld::make_mission(std::uint64_t seed) const {
  return make_mission(make_mission_plan(scenario_, seed));
}

Mission MissionWorld::make_mission(MissionPlan plan) const {
  return Mission(std::move(plan), power_, cell_ids_);
}

}  // namespace skylink
