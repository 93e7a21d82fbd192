// Standard normals by the ziggurat method (Marsaglia and Tsang, "The Ziggurat Method for
// Generating Random Variables", J. Stat. Softw. 5(8), 2000), with 256 layers: the half
// density f(x) = exp(-x^2 / 2) is covered by 255 rectangles and a base strip with its tail,
// all of equal area v. One 64-bit draw picks the layer (bits 0-7), the sign (bit 8) and the
// abscissa (bits 11-63, 53 bits); ~99 % of draws return after one multiply and one compare.
// The rest test the wedge under the curve or, from the base strip, draw the tail beyond r
// (Marsaglia 1964). Exact in law, like the polar method (random.hpp), and ~4x cheaper per
// normal; the a3 model's fast fading draws millions of them per mission.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace skylink {

class ZigguratNormal {
 public:
  static constexpr int kLayers = 256;
  // The base strip's right edge for 256 layers (Marsaglia and Tsang 2000, Section 2).
  static constexpr double kTailStart = 3.6541528853610088;

  // The layer edges x_0 > x_1 = r > ... > x_256 = 0 and f at them.
  struct Tables {
    std::array<double, kLayers + 1> x{};
    std::array<double, kLayers + 1> f{};
  };
  static const Tables& tables() {
    static const Tables t = build_tables();
    return t;
  }

  // A standard normal from next_u64(), a source of uniform 64-bit words.
  template <class Bits>
  double operator()(Bits&& next_u64) const {
    const Tables& t = kTables != nullptr ? *kTables : tables();
    const std::uint64_t b = next_u64();
    const auto layer = static_cast<std::size_t>(b & 0xFFu);
    const double x = static_cast<double>(b >> 11) * 0x1.0p-53 * t.x[layer];
    // Inside the layer's core rectangle: ~99 % of draws.
    if (x < t.x[layer + 1]) [[likely]] {
      // Bit 8 into the sign bit, without a branch that would miss half the time.
      return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) | ((b & 0x100u) << 55));
    }
    return rare(t, b, next_u64);
  }

 private:
  static Tables build_tables();

  // The wedge between a layer's rectangle and the curve, or the tail; then new draws until
  // one is accepted. Kept out of line so that the common path stays small.
  template <class Bits>
  static double rare(const Tables& t, std::uint64_t b, Bits&& next_u64) {
    for (;;) {
      const auto layer = static_cast<std::size_t>(b & 0xFFu);
      const bool negative = (b & 0x100u) != 0;
      const double x = static_cast<double>(b >> 11) * 0x1.0p-53 * t.x[layer];
      if (x < t.x[layer + 1]) return negative ? -x : x;
      if (layer == 0) {
        const double tail = sample_tail(next_u64);
        return negative ? -tail : tail;
      }
      // Accept when under f.
      const double y = t.f[layer] + uniform(next_u64) * (t.f[layer + 1] - t.f[layer]);
      if (y < std::exp(-0.5 * x * x)) return negative ? -x : x;
      b = next_u64();
    }
  }
  template <class Bits>
  static double uniform(Bits&& next_u64) {
    return static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
  }
  // The normal tail beyond r (Marsaglia 1964): a = -ln(U1) / r, b = -ln(U2) until 2b > a^2.
  template <class Bits>
  static double sample_tail(Bits&& next_u64) {
    for (;;) {
      const double a = -std::log(1.0 - uniform(next_u64)) / kTailStart;  // U in (0, 1]
      const double b = -std::log(1.0 - uniform(next_u64));
      if (2.0 * b > a * a) return kTailStart + a;
    }
  }

  // The tables without tables()'s guard on the common path; null only during static
  // initialisation, when tables() is used instead.
  static inline const Tables* const kTables = &tables();
};

}  // namespace skylink
