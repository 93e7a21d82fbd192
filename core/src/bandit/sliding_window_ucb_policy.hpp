// Sliding-window UCB (SW-UCB) of Garivier & Moulines, "On upper-confidence bound policies for
// switching bandit problems", ALT 2011: UCB on the last `window` observations only, so the
// policy tracks reward means that change over the mission.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "skylink/bandit/policy.hpp"

namespace skylink::bandit_detail {

class SlidingWindowUcbPolicy final : public SpeedPolicy {
 public:
  SlidingWindowUcbPolicy(std::size_t arms, double c, std::size_t window);

  std::string name() const override { return "sw-ucb"; }
  std::size_t select(std::span<const std::size_t> feasible_arms) override;
  void update(std::size_t arm, double reward) override;
  // Means over the window (0 for an arm absent from it); counts are totals since the start.
  std::vector<double> mean_rewards() const override { return window_means_; }
  std::vector<std::uint64_t> pull_counts() const override { return total_counts_; }

 private:
  struct Observation {
    std::size_t arm;
    double reward;
  };

  std::size_t arms_;
  double c_;
  std::size_t window_;
  std::uint64_t round_ = 0;                   // t: the number of select() calls so far
  std::deque<Observation> history_;           // the last `window` observations, oldest first
  std::vector<std::uint64_t> window_counts_;  // N_t(window, v)
  std::vector<double> window_means_;          // mean of arm v over the window
  std::vector<std::uint64_t> total_counts_;
};

}  // namespace skylink::bandit_detail
