// Per-arm pull counts and running mean rewards, as updated in the paper's Algorithm 1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace skylink::bandit_detail {

class ArmStatistics {
 public:
  explicit ArmStatistics(std::size_t arms) : counts_(arms, 0), means_(arms, 0.0) {}

  // Algorithm 1, lines 17-18: n_v += 1; r_v = [(n_v - 1) r_v + r] / n_v, written as the
  // equivalent running mean r_v += (r - r_v) / n_v.
  void add(std::size_t arm, double reward) {
    ++counts_[arm];
    means_[arm] += (reward - means_[arm]) / static_cast<double>(counts_[arm]);
  }

  std::uint64_t count(std::size_t arm) const { return counts_[arm]; }
  double mean(std::size_t arm) const { return means_[arm]; }
  const std::vector<std::uint64_t>& counts() const { return counts_; }
  const std::vector<double>& means() const { return means_; }

 private:
  std::vector<std::uint64_t> counts_;
  std::vector<double> means_;
};

}  // namespace skylink::bandit_detail
