// Policies by name, as the CLI and the agents take them: ucb, random, fixed:V, swucb, ducb,
// thompson. Each is built with the scenario's learning parameters and a seed derived from
// the mission seed, so a policy's own randomness never shifts the trajectory's.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "skylink/bandit/policy.hpp"
#include "skylink/config/scenario.hpp"

namespace skylink {

struct PolicySpec {
  std::string kind;               // ucb, random, fixed, swucb, ducb, thompson
  double fixed_speed_mps = 0.0;   // for fixed
  std::string text;               // as given, e.g. "fixed:12"
};

// Throws InputError naming `field` on an unknown name or a bad fixed speed.
PolicySpec parse_policy_spec(const std::string& text, const std::string& field = "--policy");
std::vector<PolicySpec> parse_policy_list(const std::string& comma_separated,
                                          const std::string& field = "--policies");

inline constexpr std::uint64_t kPolicyRngStream = 0x706F6C69;  // "poli"

// Throws InputError when a fixed speed is not in the speed set.
// `field` names the option the spec came from in error messages.
std::unique_ptr<SpeedPolicy> make_policy(const PolicySpec& spec,
                                         const std::vector<double>& speeds_mps,
                                         const LearningConfig& learning,
                                         std::uint64_t mission_seed,
                                         const std::string& field = "--policy");

}  // namespace skylink
