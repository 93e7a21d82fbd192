// Argument checks shared by the bandit policies; each throws std::invalid_argument.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace skylink::bandit_detail {

// Throws unless arms >= 1.
void check_arm_count(std::string_view policy, std::size_t arms);

// Throws unless feasible_arms is non-empty, strictly ascending and every index is < arms.
void check_feasible_arms(std::string_view policy, std::span<const std::size_t> feasible_arms,
                         std::size_t arms);

// Throws unless arm < arms and reward is finite.
void check_update(std::string_view policy, std::size_t arm, double reward, std::size_t arms);

// Throws unless value is finite.
void check_finite(std::string_view policy, std::string_view parameter, double value);

// Throws unless value is finite and >= 0 (exploration constants).
void check_non_negative(std::string_view policy, std::string_view parameter, double value);

// Throws unless value is finite and > 0 (variances).
void check_positive(std::string_view policy, std::string_view parameter, double value);

}  // namespace skylink::bandit_detail
