// Shared helpers of the mission tests: a small scenario that flies fast, a world built from it
// once, a policy wrapper that records what it was offered, and field-by-field comparisons.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "skylink/bandit/policy.hpp"
#include "skylink/config/scenario.hpp"
#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mission/sweep.hpp"

namespace skylink::test {

// 2 km x 2 km area (ISD 1 km), a 1 km path of 20 segments of 50 m, legs of 300 m, 1 m sampling,
// the radio map enabled without a disk cache.
Scenario small_mission_scenario();

// The world of small_mission_scenario(), built once and shared (it is read-only).
const MissionWorld& small_world();

// Flies the world's mission for `seed` with the policy named `policy` (policy_spec syntax)
// on the exact sampler.
MissionRun fly(const MissionWorld& world, const std::string& policy, std::uint64_t seed,
               bool record_samples = false);

// Forwards to another policy and remembers every feasible set it was offered and every arm
// it returned.
class RecordingPolicy final : public SpeedPolicy {
 public:
  explicit RecordingPolicy(std::unique_ptr<SpeedPolicy> inner) : inner_(std::move(inner)) {}

  std::string name() const override { return inner_->name(); }
  std::size_t select(std::span<const std::size_t> feasible_arms) override;
  void update(std::size_t arm, double reward) override { inner_->update(arm, reward); }

  const std::vector<std::vector<std::size_t>>& offered() const { return offered_; }
  const std::vector<std::size_t>& chosen() const { return chosen_; }

 private:
  std::unique_ptr<SpeedPolicy> inner_;
  std::vector<std::vector<std::size_t>> offered_;
  std::vector<std::size_t> chosen_;
};

// Every field compared with ==, so that a difference names the field.
void expect_identical(const SegmentResult& a, const SegmentResult& b);
void expect_identical(const SampleRecord& a, const SampleRecord& b);
void expect_identical(const MissionSummary& a, const MissionSummary& b);
void expect_identical(const MissionRun& a, const MissionRun& b);
void expect_identical(const Stat& a, const Stat& b, const std::string& what);
void expect_identical(const SweepRow& a, const SweepRow& b);

}  // namespace skylink::test
