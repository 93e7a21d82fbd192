// Policies by name: what parses, what is refused, and that refusals name the field and value.
#include "skylink/mission/policy_spec.hpp"

#include <gtest/gtest.h>

#include "skylink/common/field_error.hpp"
#include "skylink/mobility/speed_set.hpp"

namespace skylink {
namespace {

// The first error of the InputError thrown by f; fails the test when nothing is thrown.
template <class F>
FieldErrors errors_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.errors();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

TEST(PolicySpec, ParsesEveryKnownName) {
  for (const char* name : {"ucb", "random", "swucb", "ducb", "thompson"}) {
    const PolicySpec spec = parse_policy_spec(name);
    EXPECT_EQ(spec.kind, name);
    EXPECT_EQ(spec.text, name);
  }
  const PolicySpec fixed = parse_policy_spec("fixed:12");
  EXPECT_EQ(fixed.kind, "fixed");
  EXPECT_EQ(fixed.fixed_speed_mps, 12.0);
  EXPECT_EQ(fixed.text, "fixed:12");
  EXPECT_EQ(parse_policy_spec("fixed:2.5").fixed_speed_mps, 2.5);
}

TEST(PolicySpec, ParseErrorsNameTheFieldAndValue) {
  for (const char* bad : {"bogus", "UCB", "fixed", "fixed:", "fixed:abc", "fixed:-3", "fixed:0",
                          "fixed:inf", "fixed:nan", "ucb "}) {
    SCOPED_TRACE(bad);
    const FieldErrors errors = errors_of([&] { parse_policy_spec(bad); });
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].field, "--policy");
    EXPECT_EQ(errors[0].value, bad);
    EXPECT_NE(errors[0].allowed.find("ucb"), std::string::npos);
  }
  const FieldErrors custom = errors_of([] { parse_policy_spec("greedy", "agent.policy"); });
  ASSERT_EQ(custom.size(), 1u);
  EXPECT_EQ(custom[0].field, "agent.policy");
  EXPECT_EQ(custom[0].value, "greedy");
}

TEST(PolicySpec, ListReportsEveryBadItem) {
  const std::vector<PolicySpec> ok = parse_policy_list("ucb,thompson,fixed:5");
  ASSERT_EQ(ok.size(), 3u);
  EXPECT_EQ(ok[2].kind, "fixed");

  const FieldErrors errors = errors_of([] { parse_policy_list("ucb,bogus,fixed:x"); });
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].field, "--policies");
  EXPECT_EQ(errors[0].value, "bogus");
  EXPECT_EQ(errors[1].field, "--policies");
  EXPECT_EQ(errors[1].value, "fixed:x");

  const FieldErrors empty = errors_of([] { parse_policy_list(""); });
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_EQ(empty[0].field, "--policies");
}

TEST(PolicySpec, FixedSpeedMustBeInTheSpeedSet) {
  const std::vector<double> speeds = make_speed_set(1.0, 30.0, 1.0);
  const LearningConfig learning;
  for (const char* bad : {"fixed:12.5", "fixed:31", "fixed:0.5"}) {
    SCOPED_TRACE(bad);
    const FieldErrors errors =
        errors_of([&] { make_policy(parse_policy_spec(bad), speeds, learning, 1); });
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].field, "--policy");
    EXPECT_EQ(errors[0].value, bad);
    EXPECT_NE(errors[0].allowed.find("30"), std::string::npos) << errors[0].allowed;
  }
  // fixed:12 flies arm 11 (V = {1, ..., 30}) whenever it is reachable.
  auto fixed = make_policy(parse_policy_spec("fixed:12"), speeds, learning, 1);
  const std::vector<std::size_t> all{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  EXPECT_EQ(fixed->select(all), 11u);
}

TEST(PolicySpec, MakesEveryKind) {
  const std::vector<double> speeds = make_speed_set(1.0, 30.0, 1.0);
  for (const char* name : {"ucb", "random", "swucb", "ducb", "thompson", "fixed:7"}) {
    SCOPED_TRACE(name);
    auto policy = make_policy(parse_policy_spec(name), speeds, LearningConfig{}, 3);
    ASSERT_NE(policy, nullptr);
    const std::vector<std::size_t> feasible{0, 1, 2};
    const std::size_t arm = policy->select(feasible);
    EXPECT_LE(arm, 2u);
    policy->update(arm, 0.5);
  }
}

}  // namespace
}  // namespace skylink
