// Tests of evaluate_grid (radiomap/grid.hpp): independent of the thread count, and every
// point equal to LinkModel::evaluate there.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

#include "skylink/network/hex_layout.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink {
namespace {

class EvaluateGridTest : public testing::TestWithParam<double> {
 protected:
  Scenario scenario_;
  LinkModel model_{scenario_, make_hex_layout(scenario_.network, scenario_.antenna)};
  // 13 x 9 points around the centre site and its neighbours.
  GridSpec spec() const { return GridSpec{-600.0, 600.0, -450.0, 350.0, 100.0, GetParam()}; }
};

void expect_bit_identical(const GridPoint& a, const GridPoint& b, std::size_t index) {
  EXPECT_EQ(a.serving, b.serving) << index;
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.rx_dBm), std::bit_cast<std::uint32_t>(b.rx_dBm))
      << index;
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.sinr_dB), std::bit_cast<std::uint32_t>(b.sinr_dB))
      << index;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.se_bps_per_Hz),
            std::bit_cast<std::uint64_t>(b.se_bps_per_Hz))
      << index;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.rate_bps), std::bit_cast<std::uint64_t>(b.rate_bps))
      << index;
  EXPECT_EQ(a.disconnected, b.disconnected) << index;
}

TEST_P(EvaluateGridTest, SameResultForOneTwoAndThreeThreads) {
  const Grid one = evaluate_grid(model_, spec(), 1);
  ASSERT_EQ(one.points.size(), 13u * 9u);
  for (unsigned threads : {2u, 3u}) {
    const Grid many = evaluate_grid(model_, spec(), threads);
    ASSERT_EQ(many.points.size(), one.points.size());
    for (std::size_t n = 0; n < one.points.size(); ++n) {
      expect_bit_identical(many.points[n], one.points[n], n);
    }
  }
}

TEST_P(EvaluateGridTest, EveryPointIsTheModelsEvaluation) {
  const GridSpec s = spec();
  const Grid grid = evaluate_grid(model_, s, 2);
  LinkWorkspace ws = model_.make_workspace();
  for (std::size_t j = 0; j < s.ny(); ++j) {
    for (std::size_t i = 0; i < s.nx(); ++i) {
      const LinkMetrics m = model_.evaluate({s.x(i), s.y(j), s.height_m}, ws);
      GridPoint expected;
      expected.serving = static_cast<std::int32_t>(m.serving);
      expected.rx_dBm = static_cast<float>(m.rx_dBm);
      expected.sinr_dB = static_cast<float>(m.sinr_dB);
      expected.se_bps_per_Hz = m.se_bps_per_Hz;
      expected.rate_bps = m.rate_bps;
      expected.disconnected = m.disconnected;
      expect_bit_identical(grid.at(i, j), expected, j * s.nx() + i);
    }
  }
}

TEST_P(EvaluateGridTest, ReportsProgressToTheEnd) {
  const GridSpec s = spec();
  std::vector<std::size_t> done;
  evaluate_grid(model_, s, 1, [&](std::size_t d, std::size_t total) {
    EXPECT_EQ(total, s.nx() * s.ny());
    done.push_back(d);
  });
  ASSERT_EQ(done.size(), s.ny());  // once per row
  for (std::size_t r = 0; r < done.size(); ++r) EXPECT_EQ(done[r], (r + 1) * s.nx());
}

INSTANTIATE_TEST_SUITE_P(Heights, EvaluateGridTest, testing::Values(60.0, 150.0));

}  // namespace
}  // namespace skylink
