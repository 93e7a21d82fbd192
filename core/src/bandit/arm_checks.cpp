#include "arm_checks.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace skylink::bandit_detail {

namespace {

[[noreturn]] void fail(std::string_view policy, const std::string& what) {
  throw std::invalid_argument(std::string(policy) + ": " + what);
}

}  // namespace

void check_arm_count(std::string_view policy, std::size_t arms) {
  if (arms == 0) fail(policy, "arms=0, allowed: >= 1");
}

void check_feasible_arms(std::string_view policy, std::span<const std::size_t> feasible_arms,
                         std::size_t arms) {
  if (feasible_arms.empty()) fail(policy, "select() needs at least one feasible arm, got none");
  for (std::size_t i = 0; i < feasible_arms.size(); ++i) {
    if (feasible_arms[i] >= arms) {
      fail(policy, "feasible arm " + std::to_string(feasible_arms[i]) +
                       " out of range, allowed: 0.." + std::to_string(arms - 1));
    }
    if (i > 0 && feasible_arms[i] <= feasible_arms[i - 1]) {
      fail(policy, "feasible arms must be strictly ascending, got " +
                       std::to_string(feasible_arms[i - 1]) + " before " +
                       std::to_string(feasible_arms[i]));
    }
  }
}

void check_update(std::string_view policy, std::size_t arm, double reward, std::size_t arms) {
  if (arm >= arms) {
    fail(policy, "update() arm=" + std::to_string(arm) + " out of range, allowed: 0.." +
                     std::to_string(arms - 1));
  }
  if (!std::isfinite(reward)) {
    fail(policy, "update() reward must be finite, got " + std::to_string(reward));
  }
}

void check_finite(std::string_view policy, std::string_view parameter, double value) {
  if (!std::isfinite(value)) {
    fail(policy, std::string(parameter) + "=" + std::to_string(value) + ", allowed: finite");
  }
}

void check_non_negative(std::string_view policy, std::string_view parameter, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    fail(policy, std::string(parameter) + "=" + std::to_string(value) + ", allowed: finite, >= 0");
  }
}

void check_positive(std::string_view policy, std::string_view parameter, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    fail(policy, std::string(parameter) + "=" + std::to_string(value) + ", allowed: finite, > 0");
  }
}

}  // namespace skylink::bandit_detail
