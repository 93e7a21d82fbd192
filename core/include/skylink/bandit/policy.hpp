// The speed-selection policy: a multi-armed bandit over the arms 0..K-1, where arm k is the k-th
// speed of the speed set V of the paper (Section IV-B). One round is one path segment.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace skylink {

// A bandit policy. Per round the caller
//   1. passes the feasible arms (the speeds reachable under a_max, the set V~ of Eq. (UCB)) to
//      select(), which returns one of them, and
//   2. after flying the segment, reports that arm's reward (paper Eq. (reward), computed by the
//      caller) to update().
// feasible_arms must be non-empty, strictly ascending and below the arm count; otherwise
// select() throws std::invalid_argument. update() throws std::invalid_argument for an arm out
// of range or a non-finite reward. Policies never see the reward noise or the true means.
// Rounds are counted by select() calls; every update() is one observation (arm, reward).
class SpeedPolicy {
 public:
  virtual ~SpeedPolicy() = default;

  virtual std::string name() const = 0;
  virtual std::size_t select(std::span<const std::size_t> feasible_arms) = 0;
  virtual void update(std::size_t arm, double reward) = 0;

  // For logging and inspection. mean_rewards()[k] is the policy's current reward estimate of
  // arm k (the plain mean for UCB, the windowed or discounted mean for SW-UCB and D-UCB, 0 for an
  // arm without data); pull_counts()[k] is the total number of updates arm k has received.
  // Empty when a policy keeps no such statistics.
  virtual std::vector<double> mean_rewards() const { return {}; }
  virtual std::vector<std::uint64_t> pull_counts() const { return {}; }
};

}  // namespace skylink
