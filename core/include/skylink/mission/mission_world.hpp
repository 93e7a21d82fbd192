// Everything missions of one scenario share, built once: the network, the link model, the
// power model and the cell ids. Read-only after construction, so threads share it; each
// thread makes its own sampler.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/mission/link_sampler.hpp"
#include "skylink/mission/mission.hpp"
#include "skylink/power/rotary_wing_power.hpp"

namespace skylink {

class RadioMap;

class MissionWorld {
 public:
  explicit MissionWorld(const Scenario& scenario);
  MissionWorld(const Scenario& scenario, Cells cells);

  const Scenario& scenario() const { return scenario_; }
  const LinkModel& link_model() const { return link_; }
  const RotaryWingPower& power() const { return power_; }
  const std::shared_ptr<const std::vector<std::int32_t>>& cell_ids() const { return cell_ids_; }

  // A sampler for one thread: the exact model.
  std::unique_ptr<LinkSampler> make_exact_sampler() const;

  // The sampler missions use, for one thread: the radio map cache when radio_map.enabled
  // (built on first use per altitude, on every core), the exact model otherwise.
  std::unique_ptr<LinkSampler> make_sampler(double altitude_m) const;

  // The radio map of one altitude, built (or loaded from radio_map.cache_dir) on first use.
  std::shared_ptr<const RadioMap> radio_map(double altitude_m) const;

  // What a3 missions at one altitude share (the neighbour table), built on first use.
  std::shared_ptr<const MeasurementContext> measurement_context(double altitude_m) const;

  // A mission on the scenario's random-direction path for this seed; with
  // link.handover.model a3 it flies the a3 model.
  Mission make_mission(std::uint64_t seed) const;
  Mission make_mission(MissionPlan plan) const;

 private:
  Scenario scenario_;
  LinkModel link_;
  RotaryWingPower power_;
  std::shared_ptr<const std::vector<std::int32_t>> cell_ids_;
  // Radio maps by altitude, built on first use; guarded because workers share the world.
  mutable std::mutex maps_mutex_;
  mutable std::map<double, std::shared_ptr<const RadioMap>> maps_;
  mutable std::map<double, std::shared_ptr<const MeasurementContext>> contexts_;
};

}  // namespace skylink
