// Gamma(a, 1) variates for a shape a >= 1 by the squeeze-and-reject method of Marsaglia and
// Tsang ("A Simple Method for Generating Gamma Variables", ACM Trans. Math. Softw. 26(3),
// 2000): with d = a - 1/3 and c = 1 / sqrt(9 d), draw a standard normal x and U uniform,
// v = (1 + c x)^3; accept d v when U < 1 - 0.0331 x^4 (the squeeze, ~98 % of draws for
// a >= 1) or ln U < x^2 / 2 + d (1 - v + ln v). Exact in law.
#pragma once

#include <cmath>

namespace skylink {

class GammaVariate {
 public:
  explicit GammaVariate(double shape = 1.0)
      : d_(shape - 1.0 / 3.0), c_(1.0 / std::sqrt(9.0 * (shape - 1.0 / 3.0))) {}

  // normal(): a standard normal; uniform01(): a uniform on [0, 1).
  template <class Normal, class Uniform>
  double operator()(Normal&& normal, Uniform&& uniform01) const {
    for (;;) {
      const double x = normal();
      double v = 1.0 + c_ * x;
      if (v <= 0.0) continue;
      v = v * v * v;
      const double u = uniform01();
      const double x2 = x * x;
      if (u < 1.0 - 0.0331 * x2 * x2) return d_ * v;
      if (std::log(u) < 0.5 * x2 + d_ * (1.0 - v + std::log(v))) return d_ * v;
    }
  }

 private:
  double d_;
  double c_;
};

}  // namespace skylink
