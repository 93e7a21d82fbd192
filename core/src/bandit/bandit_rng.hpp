// Random numbers for the randomised policies, bit-reproducible across standard libraries:
// std::mt19937_64 (its output is fixed by the C++ standard) with our own transforms, never the
// implementation-defined std::*_distribution. Private to the bandit module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

#include "skylink/mobility/random.hpp"

namespace skylink::bandit_detail {

class BanditRng {
 public:
  explicit BanditRng(std::uint64_t seed) : engine_(seed) {}

  // Uniform on [0, 1): the top 53 bits of one engine output, times 2^-53.
  double uniform01();

  // Uniform integer in [0, n), n >= 1, without modulo bias: outputs below 2^64 mod n are
  // rejected, the rest are reduced mod n.
  std::size_t uniform_index(std::size_t n);

  // Standard normal by the Marsaglia polar method (PolarNormal).
  double standard_normal() {
    return normal_([this] { return uniform01(); });
  }

 private:
  std::mt19937_64 engine_;
  PolarNormal normal_;
};

}  // namespace skylink::bandit_detail
