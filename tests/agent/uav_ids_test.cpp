// --uavs parsing, the content filter built from it, and the seed rule.
#include "skylink/agent/uav_ids.hpp"

#include <gtest/gtest.h>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/agent/uav_filter.hpp"
#include "skylink/common/field_error.hpp"

namespace skylink::agent {
namespace {

std::vector<std::uint32_t> ids(std::initializer_list<std::uint32_t> list) {
  return list;
}

TEST(UavIds, ParsesIdsAndRangesInAscendingOrder) {
  EXPECT_EQ(parse_uav_ids("3"), ids({3}));
  EXPECT_EQ(parse_uav_ids("1-4"), ids({1, 2, 3, 4}));
  EXPECT_EQ(parse_uav_ids("7-7"), ids({7}));
  EXPECT_EQ(parse_uav_ids("20, 1-3 ,9"), ids({1, 2, 3, 9, 20}));
  EXPECT_EQ(parse_uav_ids("0,4294967294"), ids({0, 4294967294U}));
  // 10 + 1 + 11 ids.
  const auto many = parse_uav_ids("1-10,20,30-40");
  EXPECT_EQ(many.size(), 22U);
  EXPECT_EQ(many.front(), 1U);
  EXPECT_EQ(many.back(), 40U);
}

// Each bad input gives one FieldError naming --uavs, the offending item and what is allowed.
void expect_error(const std::string& text, const std::string& value, const std::string& allowed) {
  SCOPED_TRACE("--uavs \"" + text + "\"");
  try {
    parse_uav_ids(text);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.errors().size(), 1U) << e.what();
    EXPECT_EQ(e.errors()[0].field, "--uavs");
    EXPECT_EQ(e.errors()[0].value, value);
    EXPECT_NE(e.errors()[0].allowed.find(allowed), std::string::npos) << e.errors()[0].allowed;
  }
}

TEST(UavIds, RejectsBadListsWithClearErrors) {
  expect_error("", "", "comma-separated uint32 ids");
  expect_error("  ", "  ", "comma-separated uint32 ids");
  expect_error("a", "a", "comma-separated uint32 ids");
  expect_error("5-1", "5-1", "a <= b");
  expect_error("1-10,5-6", "1-10 and 5-6", "do not overlap");
  expect_error("3,1-3", "1-3 and 3", "do not overlap");
  expect_error("4,4", "4 and 4", "do not overlap");
  expect_error("1,,2", "1,,2", "an id or range between the commas");
  expect_error("1-", "1-", "comma-separated uint32 ids");
  expect_error("-5", "-5", "comma-separated uint32 ids");
  expect_error("+5", "+5", "comma-separated uint32 ids");
  expect_error("1.5", "1.5", "comma-separated uint32 ids");
  expect_error("4294967296", "4294967296", "comma-separated uint32 ids");
  expect_error("4294967295", "4294967295", "up to 4294967294");
  expect_error("4294967290-4294967295", "4294967290-4294967295", "up to 4294967294");
  expect_error("1-10001", "1-10001 (10001 UAVs)", "at most 10000");
}

TEST(UavIds, ReportsEveryBadItem) {
  try {
    parse_uav_ids("x,9-2,3");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.errors().size(), 2U);
    EXPECT_EQ(e.errors()[0].value, "x");
    EXPECT_EQ(e.errors()[1].value, "9-2");
  }
}

TEST(UavIds, FormatsRunsOfConsecutiveIds) {
  EXPECT_EQ(format_uav_ids(ids({1, 2, 3, 7, 9, 10})), "1-3,7,9-10");
  EXPECT_EQ(format_uav_ids({}), "");
  EXPECT_EQ(parse_uav_ids(format_uav_ids(parse_uav_ids("5-8,2,12"))), ids({2, 5, 6, 7, 8, 12}));
  const auto ranges = to_ranges(ids({4, 5, 4294967295U}));
  ASSERT_EQ(ranges.size(), 2U);
  EXPECT_EQ(ranges[1].first, 4294967295U);
  EXPECT_EQ(ranges[1].last, 4294967295U);
}

TEST(UavFilter, OneRangeIsOneParameterOfTheUavIdClass) {
  const UavFilter f = make_uav_filter(parse_uav_ids("101-200"));
  EXPECT_EQ(f.filter_class, "SKYLINK_UAV_ID");
  EXPECT_EQ(f.expression, "uav_id");
  EXPECT_EQ(f.parameters, (std::vector<std::string>{"101-200"}));
  EXPECT_TRUE(f.exact);
}

TEST(UavFilter, EachRunIsOneParameter) {
  const UavFilter f = make_uav_filter(parse_uav_ids("1-3,7,9-10"));
  EXPECT_EQ(f.parameters, (std::vector<std::string>{"1-3", "7", "9-10"}));
  EXPECT_TRUE(f.exact);
}

TEST(UavFilter, TooManyRunsFallBackToTheBoundingRange) {
  // 1,3,5,7: four runs; with at most three parameters, [1, 7].
  const UavFilter f = make_uav_filter(ids({1, 3, 5, 7}), 3);
  EXPECT_EQ(f.parameters, (std::vector<std::string>{"1-7"}));
  EXPECT_FALSE(f.exact);
  EXPECT_TRUE(make_uav_filter(ids({1, 3, 5, 7}), 4).exact);
}

// The status filter lets the service's hello through (status.idl), and only our writer's.
TEST(UavFilter, TheStatusFilterPassesTheHelloAndNamesOurWriter) {
  dds::RegistrantOctets writer{};
  writer[0] = 0x01;
  writer[15] = 0xab;
  const UavFilter f = make_status_filter(parse_uav_ids("1-3,7"), writer);
  EXPECT_EQ(f.expression, "uav_id registration_writer");
  ASSERT_EQ(f.parameters.size(), 4u);
  EXPECT_EQ(f.parameters[0], "1-3");
  EXPECT_EQ(f.parameters[1], "7");
  EXPECT_EQ(f.parameters[2], "4294967295");
  EXPECT_EQ(f.parameters[3], dds::registrant_filter_parameter(writer));
  EXPECT_TRUE(f.exact);
}

TEST(SeedRule, TheIthIdOfTheListFliesSeedBasePlusI) {
  // --uavs 1-100 --seed-base 1 and --uavs 101-200 --seed-base 1 fly seeds 1..100 both.
  EXPECT_EQ(rd_seed_for(1, 1, 1), 1U);
  EXPECT_EQ(rd_seed_for(100, 1, 1), 100U);
  EXPECT_EQ(rd_seed_for(101, 101, 1), 1U);
  EXPECT_EQ(rd_seed_for(200, 101, 1), 100U);
  // Gaps in the list keep the id offset: --uavs 10,15 --seed-base 7 flies 7 and 12.
  EXPECT_EQ(rd_seed_for(15, 10, 7), 12U);
  // Wraps modulo 2^64.
  EXPECT_EQ(rd_seed_for(3, 1, UINT64_MAX), 1U);
}

}  // namespace
}  // namespace skylink::agent
