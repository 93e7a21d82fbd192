// Reproducible random numbers. std::mt19937_64 produces the same bits everywhere (the
// standard fixes its output), but std::uniform_real_distribution and friends do not, so the
// conversion to doubles and indices is done here, identically on every compiler and library.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

#include "skylink/mobility/ziggurat_normal.hpp"

namespace skylink {

// Standard normals by the Marsaglia polar method (Marsaglia & Bray 1964) from uniforms on
// [0, 1): (u, v) uniform in the unit disc without its centre, then u f and v f with
// f = sqrt(-2 ln s / s) are independent standard normals; the second waits for the next call.
class PolarNormal {
 public:
  template <class Uniform01>
  double operator()(Uniform01&& uniform01) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0, v = 0.0, s = 0.0;
    do {
      u = 2.0 * uniform01() - 1.0;
      v = 2.0 * uniform01() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }

 private:
  double spare_ = 0.0;
  bool has_spare_ = false;
};

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t next_u64() { return engine_(); }
  // Uniform on [0, 1) with 53 random bits: (bits >> 11) * 2^-53.
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Uniform on [a, b) (b itself may come out when rounding a + (b - a) u).
  double uniform(double a, double b) { return a + (b - a) * uniform01(); }
  // Uniform on {0, ..., n - 1}, unbiased (rejection of the top partial block); n must be > 0.
  std::size_t uniform_index(std::size_t n);
  // Standard normal (PolarNormal).
  double standard_normal() {
    return normal_([this] { return uniform01(); });
  }
  // Standard normal by the ziggurat (ziggurat_normal.hpp): another stream of normals from the
  // same bits, for the a3 model's fast fading.
  double ziggurat_normal() {
    return ZigguratNormal{}([this] { return next_u64(); });
  }

  // An independent seed for stream `stream` of a run seeded with `seed`: splitmix64
  // (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014)
  // applied to the seed and then to its mix with the stream number.
  static std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

 private:
  std::mt19937_64 engine_;
  PolarNormal normal_;
};

// The splitmix64 finaliser: a bijection of 64-bit words with good avalanche.
std::uint64_t splitmix64(std::uint64_t x);

}  // namespace skylink
