// Everything missions of one scenario share, built once: the network, the link model, the
// power model and the cell ids. Read-only after construction, so threads share it; each
// thread makes its own sampler.
#pragma once

#include <memory>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/mission/link_sampler.hpp"
#include "skylink/mission/mission.hpp"
#include "skylink/power/rotary_wing_power.hpp"

namespace skylink {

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

  // A mission on the scenario's random-direction path for this seed.
  Mission make_mission(std::uint64_t seed) const;
  Mission make_mission(MissionPlan plan) const;

 private:
  Scenario scenario_;
  LinkModel link_;
  RotaryWingPower power_;
  std::shared_ptr<const std::vector<std::int32_t>> cell_ids_;
};

}  // namespace skylink
