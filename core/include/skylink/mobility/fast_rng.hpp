// A fast reproducible generator for the a3 model's fading, which draws millions of variates
// per mission: xoshiro256++ (Blackman and Vigna, "Scrambled Linear Pseudorandom Number
// Generators", ACM Trans. Math. Softw. 47(4), 2021), seeded through splitmix64 as its
// authors recommend, with random.hpp's conversions to doubles and the ziggurat's normals.
// About 1 ns per 64-bit word, against std::mt19937_64's ~6 (docs/performance.md); like it,
// the same bits everywhere.
#pragma once

#include <cstdint>

#include "skylink/mobility/random.hpp"
#include "skylink/mobility/ziggurat_normal.hpp"

namespace skylink {

class FastRng {
 public:
  // The splitmix64 sequence from seed: its k-th word is splitmix64(seed + k * gamma).
  explicit FastRng(std::uint64_t seed)
      : s0_(splitmix64(seed)),
        s1_(splitmix64(seed + kGamma)),
        s2_(splitmix64(seed + 2 * kGamma)),
        s3_(splitmix64(seed + 3 * kGamma)) {}

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s0_ + s3_, 23) + s0_;
    const std::uint64_t t = s1_ << 17;
    s2_ ^= s0_;
    s3_ ^= s1_;
    s1_ ^= s2_;
    s0_ ^= s3_;
    s2_ ^= t;
    s3_ = rotl(s3_, 45);
    return result;
  }
  // Uniform on [0, 1) with 53 random bits, as Rng::uniform01().
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double ziggurat_normal() {
    return ZigguratNormal{}([this] { return next_u64(); });
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  static constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ULL;
  // The four state words 16 bytes apart: stored side by side, GCC packs their stores into
  // one vector store (vpinsrq, vinserti128), which doubles the cost of a fading step on
  // a znver3 CPU (docs/performance.md: 193 against 93 ns for nine fading steps).
  alignas(16) std::uint64_t s0_;
  alignas(16) std::uint64_t s1_;
  alignas(16) std::uint64_t s2_;
  alignas(16) std::uint64_t s3_;
};

}  // namespace skylink
