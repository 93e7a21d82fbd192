#include "skylink/common/vector_math.hpp"

#include <cmath>
#include <numbers>

namespace skylink {
namespace {

constexpr double kPi = std::numbers::pi;
// 2 pi as the nearest double plus the remainder. x - k 2 pi is formed with fused
// multiply-adds, so each step rounds once: the reduced argument is exact to a few ulps for
// any |k| below 2^30, with or without FMA hardware (std::fma is exact in software too).
constexpr double kTwoPiHigh = 6.28318530717958623200e+00;
constexpr double kTwoPiLow = 2.44929359829470635445e-16;
// Adding and subtracting 1.5 * 2^52 rounds a double of magnitude < 2^51 to an integer.
constexpr double kRoundMagic = 6755399441055744.0;

inline double cos_one(double x) {
  const double k = (x * (1.0 / (2.0 * kPi)) + kRoundMagic) - kRoundMagic;
  const double r = std::fabs(std::fma(-k, kTwoPiLow, std::fma(-k, kTwoPiHigh, x)));  // [0, pi]
  const bool fold = r > kPi / 2.0;  // cos(r) = -cos(pi - r)
  const double t = fold ? kPi - r : r;
  // Taylor series of cos on [0, pi/2] to t^22/22!, remainder (pi/2)^24/24! < 1e-19,
  // in Horner form 1 - t^2/(1*2) (1 - t^2/(3*4) (1 - ...)).
  const double t2 = t * t;
  double acc = 1.0;
  for (int n = 22; n >= 2; n -= 2) acc = 1.0 - t2 * acc * (1.0 / (n * (n - 1.0)));
  return fold ? -acc : acc;
}

inline double atan2_one(double y, double x) {
  constexpr double kInvSqrt3 = 0.57735026918962576451;
  constexpr double kTanPi12 = 0.26794919243112270647;
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  const double big = ax > ay ? ax : ay;
  const double small = ax > ay ? ay : ax;
  const double q = big > 0.0 ? small / big : 0.0;  // first octant, q in [0, 1]
  // atan(q) = pi/6 + atan((q - c)/(1 + q c)), c = 1/sqrt(3), keeps |t| <= tan(pi/12).
  const bool shifted = q > kTanPi12;
  const double t = shifted ? (q - kInvSqrt3) / (1.0 + q * kInvSqrt3) : q;
  // atan(t) = t sum_n (-1)^n t^(2n)/(2n+1); 0.268^31/31 < 1e-19 past n = 14.
  const double t2 = t * t;
  double acc = 1.0 / 31.0;
  for (int n = 15; n >= 1; --n) acc = 1.0 / (2.0 * n - 1.0) - t2 * acc;
  double angle = t * acc + (shifted ? kPi / 6.0 : 0.0);
  angle = ay > ax ? kPi / 2.0 - angle : angle;
  angle = x < 0.0 ? kPi - angle : angle;
  return y < 0.0 ? -angle : angle;
}

}  // namespace

void vector_cos(const double* x, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = cos_one(x[i]);
}

void vector_atan2(const double* y, const double* x, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = atan2_one(y[i], x[i]);
}

}  // namespace skylink
