// A mission in flight, one segment at a time: the policy's speed for the segment goes in,
// the segment's measurements come out. The DDS service and the offline CLI both fly
// missions through this class, so lock-step KPIs over DDS equal the offline ones bit for bit.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "skylink/handover/a3_link.hpp"
#include "skylink/mission/link_sampler.hpp"
#include "skylink/mission/mission_plan.hpp"
#include "skylink/mission/mission_run.hpp"
#include "skylink/mission/segment_result.hpp"
#include "skylink/mobility/speed_profile.hpp"
#include "skylink/power/rotary_wing_power.hpp"

namespace skylink {

using SampleSink = std::function<void(const SampleRecord&)>;

class Mission {
 public:
  // cell_ids maps the sampler's serving index to the operator's cell_id. With an A3Link the
  // mission flies the a3 handover model in time (docs/model.md Section 10); without, the
  // paper's association at every path sample.
  Mission(MissionPlan plan, RotaryWingPower power,
          std::shared_ptr<const std::vector<std::int32_t>> cell_ids,
          std::optional<A3Link> a3 = std::nullopt);

  const MissionPlan& plan() const { return plan_; }
  std::size_t next_segment() const { return next_segment_; }
  bool done() const { return next_segment_ >= plan_.segments; }
  double speed_mps() const { return speed_mps_; }

  // Arms of V reachable from the current speed within the next segment (paper's V~).
  std::vector<std::size_t> feasible_arms() const;

  // Flies the next segment at speeds_mps[arm]. Throws std::invalid_argument when the mission
  // is done or the arm is out of range or not reachable under a_max; nothing changes then.
  SegmentResult fly_segment(std::size_t arm, LinkSampler& sampler, const SampleSink& sink = {});

  MissionSummary summary() const;

 private:
  // The link along the segment [start_m, end_m) flown with `profile`, into r: at every path
  // sample (ideal model) or at every measurement instant (a3 model).
  void walk_samples(const SpeedProfile& profile, double start_m, double end_m, SegmentResult& r,
                    LinkSampler& sampler, const SampleSink& sink);
  void walk_instants(const SpeedProfile& profile, double start_m, double end_m, SegmentResult& r,
                     LinkSampler& sampler, const SampleSink& sink);

  MissionPlan plan_;
  RotaryWingPower power_;
  std::shared_ptr<const std::vector<std::int32_t>> cell_ids_;
  std::size_t next_segment_ = 0;
  double speed_mps_ = 0.0;
  std::size_t next_sample_ = 0;  // index of the next path sample to evaluate
  LinkState state_;              // state of the last evaluated sample
  double time_s_ = 0.0;
  double distance_m_ = 0.0;
  double energy_J_ = 0.0;
  double disconnected_s_ = 0.0;
  std::uint32_t handovers_ = 0;
  HandoverEventTotals events_;
  std::optional<A3Link> a3_;
  std::size_t next_instant_ = 0;    // a3: index of the next measurement instant, t = k T_L1
  std::size_t instant_sample_ = 0;  // a3: the path sample of the last instant
  // Sample positions k * spacing within this distance of a segment end belong to it.
  static constexpr double kPositionSlack_m = 1e-9;
};

}  // namespace skylink
