// Tests of the reproducible random numbers.
#include "skylink/mobility/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <set>

namespace skylink {
namespace {

TEST(Rng, EngineIsTheStandardMt19937_64) {
  // C++ [rand.predef]: the 10000th output of a default-constructed mt19937_64 (seed 5489) is
  // 9981545732273789042.
  Rng rng(5489);
  for (int i = 0; i < 9999; ++i) (void)rng.next_u64();
  EXPECT_EQ(rng.next_u64(), 9981545732273789042ULL);
}

TEST(Rng, Uniform01UsesTheTop53Bits) {
  Rng a(7);
  Rng b(7);
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t bits = b.next_u64();
    const double u = a.uniform01();
    EXPECT_EQ(u, static_cast<double>(bits >> 11) / 9007199254740992.0);  // 2^53
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Rng, UniformCoversTheInterval) {
  Rng rng(11);
  double lo = 1e300;
  double hi = -1e300;
  double sum = 0.0;
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) {
    const double x = rng.uniform(-3.0, 5.0);
    ASSERT_GE(x, -3.0);
    ASSERT_LE(x, 5.0);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    sum += x;
  }
  EXPECT_LT(lo, -2.99);
  EXPECT_GT(hi, 4.99);
  // Mean 1, standard error 8 / sqrt(12 * 1e5) = 0.0073; allow 5 sigma.
  EXPECT_NEAR(sum / kDraws, 1.0, 0.037);
}

TEST(Rng, UniformIndexIsInRangeAndBalanced) {
  Rng rng(3);
  std::array<int, 7> counts{};
  constexpr int kDraws = 70000;
  for (int i = 0; i < kDraws; ++i) {
    const std::size_t k = rng.uniform_index(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  // Expected 10000 each, standard deviation ~93; allow 6 sigma.
  for (int count : counts) EXPECT_NEAR(count, 10000, 560);
  EXPECT_EQ(rng.uniform_index(1), 0u);
}

TEST(Rng, Splitmix64MatchesTheReference) {
  // First output of Vigna's splitmix64.c with state 0.
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
}

TEST(Rng, DerivedSeedsAreDeterministicAndDistinct) {
  EXPECT_EQ(Rng::derive_seed(1, 2), Rng::derive_seed(1, 2));
  std::set<std::uint64_t> seeds;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (std::uint64_t stream = 0; stream < 20; ++stream) {
      seeds.insert(Rng::derive_seed(seed, stream));
    }
  }
  EXPECT_EQ(seeds.size(), 400u);
}

}  // namespace
}  // namespace skylink
