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

double BanditRng::standard_normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  // Marsaglia polar: (u, v) uniform in the unit disc minus the origin; then u*f and v*f with
  // f = sqrt(-2 ln s / s) are independent standard normals.
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_normal_ = v * f;
  has_spare_normal_ = true;
  return u * f;
}

}  // namespace skylink::bandit_detail
