#include "skylink/mission/policy_spec.hpp"

#include <cmath>

#include "skylink/bandit/policy_factory.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/common/field_error.hpp"
#include "skylink/mobility/random.hpp"

namespace skylink {
namespace {

const char* kAllowed = "ucb, random, fixed:V (V in the speed set, m/s), swucb, ducb, thompson";

}  // namespace

PolicySpec parse_policy_spec(const std::string& text, const std::string& field) {
  PolicySpec spec;
  spec.text = text;
  if (text == "ucb" || text == "random" || text == "swucb" || text == "ducb" ||
      text == "thompson") {
    spec.kind = text;
    return spec;
  }
  if (text.rfind("fixed:", 0) == 0) {
    const auto v = parse_csv_number(text.substr(6));
    if (v && std::isfinite(*v) && *v > 0.0) {
      spec.kind = "fixed";
      spec.fixed_speed_mps = *v;
      return spec;
    }
  }
  throw InputError({{field, text, kAllowed}});
}

std::vector<PolicySpec> parse_policy_list(const std::string& comma_separated,
                                          const std::string& field) {
  std::vector<PolicySpec> specs;
  FieldErrors errors;
  for (const std::string& item : split_csv_line(comma_separated)) {
    try {
      specs.push_back(parse_policy_spec(item, field));
    } catch (const InputError& e) {
      errors.insert(errors.end(), e.errors().begin(), e.errors().end());
    }
  }
  if (specs.empty() && errors.empty()) errors.push_back({field, comma_separated, kAllowed});
  if (!errors.empty()) throw InputError(std::move(errors));
  return specs;
}

std::unique_ptr<SpeedPolicy> make_policy(const PolicySpec& spec,
                                         const std::vector<double>& speeds_mps,
                                         const LearningConfig& learning,
                                         std::uint64_t mission_seed, const std::string& field) {
  const std::size_t arms = speeds_mps.size();
  const std::uint64_t seed = Rng::derive_seed(mission_seed, kPolicyRngStream);
  if (spec.kind == "ucb") return make_ucb_policy(arms, learning.c);
  if (spec.kind == "random") return make_random_policy(arms, seed);
  if (spec.kind == "swucb") {
    return make_sliding_window_ucb_policy(arms, learning.c,
                                          static_cast<std::size_t>(learning.window_segments));
  }
  if (spec.kind == "ducb") return make_discounted_ucb_policy(arms, learning.c, learning.discount);
  if (spec.kind == "thompson") return make_thompson_policy(arms, seed);
  if (spec.kind == "fixed") {
    for (std::size_t k = 0; k < arms; ++k) {
      if (std::abs(speeds_mps[k] - spec.fixed_speed_mps) < 1e-9) return make_fixed_policy(arms, k);
    }
    throw InputError({{field, spec.text,
                       "fixed:V with V in the speed set {" + format_number(speeds_mps.front()) +
                           ", ..., " + format_number(speeds_mps.back()) + "} m/s"}});
  }
  throw InputError({{field, spec.text, kAllowed}});
}

}  // namespace skylink
