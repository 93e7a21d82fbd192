// Reproducible random numbers: std::mt19937_64 bits, own conversions, splitmix64 seeding.
#include "skylink/mobility/random.hpp"

#include <cmath>
#include <limits>

namespace skylink {

std::size_t Rng::uniform_index(std::size_t n) {
  // Accept only draws below the largest multiple of n, so every residue is equally likely.
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = max - (max % range + 1) % range;  // largest multiple of n, - 1
  std::uint64_t bits = next_u64();
  while (bits > limit) bits = next_u64();
  return static_cast<std::size_t>(bits % range);
}

double Rng::standard_normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  // (u, v) uniform in the unit disc without its centre; u f and v f, f = sqrt(-2 ln s / s),
  // are then independent standard normals.
  double u = 0.0, v = 0.0, s = 0.0;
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

// Steele, Lea, Flood, OOPSLA 2014: state += golden gamma, then the variant-13 mix.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t Rng::derive_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(splitmix64(seed) ^ stream);
}

}  // namespace skylink
