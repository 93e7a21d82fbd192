// Tests of the CSV helpers (common/csv.hpp).
#include "skylink/common/csv.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace skylink {
namespace {

TEST(FormatNumber, GivesTheShortestText) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(46.0), "46");
  EXPECT_EQ(format_number(-2.5), "-2.5");
  EXPECT_EQ(format_number(0.0), "0");
}

TEST(FormatNumber, RoundTripsRandomDoublesBitExactly) {
  std::mt19937_64 rng(7);
  int checked = 0;
  while (checked < 100'000) {
    const double value = std::bit_cast<double>(rng());  // every finite bit pattern, subnormals too
    if (!std::isfinite(value)) continue;
    ++checked;
    const std::string text = format_number(value);
    const auto back = parse_csv_number(text);
    ASSERT_TRUE(back.has_value()) << text;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(*back), std::bit_cast<std::uint64_t>(value)) << text;
  }
  // Values a cell plan actually holds.
  std::uniform_real_distribution<double> coordinate(-5000.0, 5000.0);
  for (int i = 0; i < 10'000; ++i) {
    const double value = coordinate(rng);
    ASSERT_EQ(parse_csv_number(format_number(value)), value);
  }
  for (double value :
       {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
        std::numeric_limits<double>::max(), -0.0}) {
    const auto back = parse_csv_number(format_number(value));
    ASSERT_TRUE(back.has_value()) << format_number(value);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(*back), std::bit_cast<std::uint64_t>(value));
  }
}

TEST(ParseCsvNumber, AcceptsWholeNumbers) {
  EXPECT_EQ(parse_csv_number("1.5"), 1.5);
  EXPECT_EQ(parse_csv_number("-3"), -3.0);
  EXPECT_EQ(parse_csv_number("+3"), 3.0);
  EXPECT_EQ(parse_csv_number("1e3"), 1000.0);
}

TEST(ParseCsvNumber, RejectsPartialOrNonNumbers) {
  EXPECT_FALSE(parse_csv_number("1.5x").has_value());
  EXPECT_FALSE(parse_csv_number("").has_value());
  EXPECT_FALSE(parse_csv_number("abc").has_value());
  EXPECT_FALSE(parse_csv_number("+").has_value());
  EXPECT_FALSE(parse_csv_number("1,5").has_value());
  EXPECT_FALSE(parse_csv_number(" 1").has_value());  // callers trim first (split_csv_line)
}

// One optional '+' is skipped before std::from_chars, which then accepts a '-': "+-1" must not
// read as -1 (strtod and std::stod reject it too).
TEST(ParseCsvNumber, RejectsAPlusFollowedByASign) {
  EXPECT_FALSE(parse_csv_number("+-1").has_value());
  EXPECT_FALSE(parse_csv_number("++1").has_value());
}

TEST(SplitCsvLine, SplitsAndTrims) {
  using V = std::vector<std::string>;
  EXPECT_EQ(split_csv_line("a,b,c"), (V{"a", "b", "c"}));
  EXPECT_EQ(split_csv_line("  a ,\tb\t, c \r"), (V{"a", "b", "c"}));
  EXPECT_EQ(split_csv_line("1,,3"), (V{"1", "", "3"}));
  EXPECT_EQ(split_csv_line(",x,"), (V{"", "x", ""}));
  EXPECT_EQ(split_csv_line(""), (V{""}));
  EXPECT_EQ(split_csv_line("   "), (V{""}));
  EXPECT_EQ(split_csv_line("a b, c"), (V{"a b", "c"}));  // inner spaces stay
}

TEST(JoinCsv, IsTheInverseOfSplitForTrimmedFields) {
  const std::vector<std::string> fields{"cell_id", "x_m", "", "7"};
  EXPECT_EQ(join_csv(fields), "cell_id,x_m,,7");
  EXPECT_EQ(split_csv_line(join_csv(fields)), fields);
  EXPECT_EQ(join_csv({}), "");
}

}  // namespace
}  // namespace skylink
