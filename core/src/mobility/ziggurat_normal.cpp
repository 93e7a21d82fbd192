// The ziggurat's layer table (Marsaglia and Tsang 2000, Section 2), computed once.
#include "skylink/mobility/ziggurat_normal.hpp"

#include <numbers>

namespace skylink {

ZigguratNormal::Tables ZigguratNormal::build_tables() {
  Tables z;
  auto f = [](double x) { return std::exp(-0.5 * x * x); };
  const double r = kTailStart;
  // Each layer's area: the base strip's rectangle r f(r) plus the tail beyond r,
  // int_r^inf f = sqrt(pi / 2) erfc(r / sqrt(2)).
  const double v = r * f(r) + std::sqrt(std::numbers::pi / 2.0) * std::erfc(r / std::sqrt(2.0));
  z.x[0] = v / f(r);  // the base strip as a rectangle of area v
  z.x[1] = r;
  // x_{i+1} = f^-1(f(x_i) + v / x_i): the next rectangle stacked on layer i.
  for (int i = 1; i < kLayers - 1; ++i) {
    const double y = f(z.x[i]) + v / z.x[i];
    z.x[i + 1] = std::sqrt(-2.0 * std::log(y));
  }
  z.x[kLayers] = 0.0;
  for (int i = 0; i <= kLayers; ++i) z.f[i] = f(z.x[i]);
  return z;
}

}  // namespace skylink
