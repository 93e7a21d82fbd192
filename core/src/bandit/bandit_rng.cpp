#include "bandit_rng.hpp"

#include <cmath>

namespace skylink::bandit_detail {

double BanditRng::uniform01() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

std::size_t BanditRng::uniform_index(std::size_t n) {
  const auto bound = static_cast<std::uint64_t>(n);
  // (2^64 - bound) mod bound == 2^64 mod bound, computed in 64-bit unsigned arithmetic.
  const std::uint64_t threshold = (0 - bound) % bound;
  for (;;) {
    const std::uint64_t bits = engine_();
    if (bits >= threshold) return static_cast<std::size_t>(bits % bound);
  }
}

}  // namespace skylink::bandit_detail
