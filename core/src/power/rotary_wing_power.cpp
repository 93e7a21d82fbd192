// Rotary-wing propulsion power, Zeng, Xu, Zhang, IEEE TWC 18(4), 2019, Eq. (12).
#include "skylink/power/rotary_wing_power.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace skylink {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("RotaryWingPower: " + what);
}

bool finite_nonnegative(double value) {
  return std::isfinite(value) && value >= 0.0;
}
bool finite_positive(double value) {
  return std::isfinite(value) && value > 0.0;
}

// The induced factor (sqrt(1 + x^2) - x)^(1/2) with x = V^2 / (2 v0^2), written as
// (sqrt(1 + x^2) + x)^(-1/2): the difference form cancels catastrophically for large x.
double induced_factor(double x) {
  return 1.0 / std::sqrt(std::hypot(1.0, x) + x);
}

// 15-point Gauss-Kronrod rule with its embedded 7-point Gauss rule (QUADPACK qk15).
constexpr std::array<double, 8> kKronrodNodes{
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kKronrodWeights{
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// Gauss weights for the Kronrod nodes 1, 3, 5 and 7 (0-based).
constexpr std::array<double, 4> kGaussWeights{
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct RuleResult {
  double kronrod;
  double gauss;
};

RuleResult gauss_kronrod_15(const std::function<double(double)>& f, double a, double b) {
  const double centre = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  const double f_centre = f(centre);
  double kronrod = kKronrodWeights[7] * f_centre;
  double gauss = kGaussWeights[3] * f_centre;
  for (std::size_t i = 0; i < 7; ++i) {
    const double offset = half * kKronrodNodes[i];
    const double pair = f(centre - offset) + f(centre + offset);
    kronrod += kKronrodWeights[i] * pair;
    if (i % 2 == 1) gauss += kGaussWeights[i / 2] * pair;
  }
  return {kronrod * half, gauss * half};
}

// Recursive bisection until |K15 - G7| (a pessimistic bound on the K15 error) meets the
// interval's share of the absolute tolerance.
double adaptive_integral(const std::function<double(double)>& f, double a, double b,
                         double tolerance, int depth) {
  const RuleResult rule = gauss_kronrod_15(f, a, b);
  const double error = std::abs(rule.kronrod - rule.gauss);
  const double floor = 50.0 * std::numeric_limits<double>::epsilon() * std::abs(rule.kronrod);
  if (error <= tolerance || error <= floor || depth >= 40) return rule.kronrod;
  const double middle = 0.5 * (a + b);
  return adaptive_integral(f, a, middle, 0.5 * tolerance, depth + 1) +
         adaptive_integral(f, middle, b, 0.5 * tolerance, depth + 1);
}

double integrate(const std::function<double(double)>& f, double a, double b,
                 double relative_tolerance) {
  const double rough = gauss_kronrod_15(f, a, b).kronrod;
  return adaptive_integral(f, a, b, relative_tolerance * std::abs(rough), 0);
}

// Minimiser of a smooth objective on [lo, hi] whose derivative sign is known analytically.
// A coarse scan brackets the global minimum; inside the bracket the stationary point is found
// by bisection on the derivative sign, which reaches the last bits of the argument. (Comparing
// objective values, as golden-section search does, stalls near sqrt(eps) relative because the
// objective is flat at its minimum.) Without a sign change in the bracket the minimum sits at
// an end of the range, and golden-section search on the objective finds it.
double minimise(const std::function<double(double)>& objective,
                const std::function<double(double)>& slope, double lo, double hi) {
  if (hi <= lo) return lo;
  constexpr int kScanPoints = 256;
  const double step = (hi - lo) / (kScanPoints - 1);
  auto grid = [&](int k) { return k == kScanPoints - 1 ? hi : lo + k * step; };
  int best = 0;
  double best_value = objective(lo);
  for (int k = 1; k < kScanPoints; ++k) {
    const double value = objective(grid(k));
    if (value < best_value) {
      best_value = value;
      best = k;
    }
  }
  double a = grid(best > 0 ? best - 1 : 0);
  double b = grid(best < kScanPoints - 1 ? best + 1 : kScanPoints - 1);
  if (slope(a) < 0.0 && slope(b) > 0.0) {
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double middle = 0.5 * (a + b);
      if (middle <= a || middle >= b) break;
      (slope(middle) < 0.0 ? a : b) = middle;
    }
    return 0.5 * (a + b);
  }
  const double inverse_golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - inverse_golden * (b - a);
  double d = a + inverse_golden * (b - a);
  double fc = objective(c);
  double fd = objective(d);
  while (b - a > 1e-10) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - inverse_golden * (b - a);
      fc = objective(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + inverse_golden * (b - a);
      fd = objective(d);
    }
  }
  // The range ends are candidates too: golden-section never evaluates them.
  double result = 0.5 * (a + b);
  if (objective(lo) <= objective(result)) result = lo;
  if (objective(hi) < objective(result)) result = hi;
  return result;
}

void require_speed_range(double v_lo, double v_hi) {
  require(finite_nonnegative(v_lo) && std::isfinite(v_hi) && v_hi >= v_lo,
          "speed range needs 0 <= v_lo <= v_hi, got [" + std::to_string(v_lo) + ", " +
              std::to_string(v_hi) + "]");
}

}  // namespace

RotaryWingPower::RotaryWingPower(const PowerConfig& config)
    : config_(config),
      drag_coefficient_(0.5 * config.fuselage_drag_ratio * config.air_density_kg_per_m3 *
                        config.rotor_solidity * config.rotor_disc_area_m2) {
  require(finite_nonnegative(config.blade_profile_power_W), "blade_profile_power_W must be >= 0");
  require(finite_nonnegative(config.induced_power_W), "induced_power_W must be >= 0");
  require(finite_positive(config.tip_speed_mps), "tip_speed_mps must be > 0");
  require(finite_positive(config.induced_velocity_mps), "induced_velocity_mps must be > 0");
  require(finite_nonnegative(config.fuselage_drag_ratio), "fuselage_drag_ratio must be >= 0");
  require(finite_nonnegative(config.air_density_kg_per_m3), "air_density_kg_per_m3 must be >= 0");
  require(finite_nonnegative(config.rotor_solidity), "rotor_solidity must be >= 0");
  require(finite_nonnegative(config.rotor_disc_area_m2), "rotor_disc_area_m2 must be >= 0");
}

double RotaryWingPower::power_W(double speed_mps) const {
  const double v = std::abs(speed_mps);
  const double v2 = v * v;
  const double tip = config_.tip_speed_mps;
  const double v0 = config_.induced_velocity_mps;
  const double blade = config_.blade_profile_power_W * (1.0 + 3.0 * v2 / (tip * tip));
  const double induced = config_.induced_power_W * induced_factor(v2 / (2.0 * v0 * v0));
  const double parasite = drag_coefficient_ * v2 * v;
  return blade + induced + parasite;
}

double RotaryWingPower::hover_power_W() const {
  return config_.blade_profile_power_W + config_.induced_power_W;
}

double RotaryWingPower::energy_per_m_J(double speed_mps) const {
  const double v = std::abs(speed_mps);
  if (v == 0.0) return std::numeric_limits<double>::infinity();
  return power_W(v) / v;
}

// dP/dV of Eq. (12). With x = V^2 / (2 v0^2) and g(x) = (sqrt(1 + x^2) + x)^(-1/2),
// dg/dx = -g / (2 sqrt(1 + x^2)) and dx/dV = V / v0^2.
double RotaryWingPower::power_derivative_W_per_mps(double speed_mps) const {
  const double v = speed_mps;
  const double tip = config_.tip_speed_mps;
  const double v0 = config_.induced_velocity_mps;
  const double x = v * v / (2.0 * v0 * v0);
  const double blade = 6.0 * config_.blade_profile_power_W * v / (tip * tip);
  const double induced =
      -config_.induced_power_W * induced_factor(x) * v / (2.0 * v0 * v0 * std::hypot(1.0, x));
  const double parasite = 3.0 * drag_coefficient_ * v * v;
  return blade + induced + parasite;
}

double RotaryWingPower::min_power_speed_mps(double v_lo, double v_hi) const {
  require_speed_range(v_lo, v_hi);
  return minimise([this](double v) { return power_W(v); },
                  [this](double v) { return power_derivative_W_per_mps(v); }, v_lo, v_hi);
}

double RotaryWingPower::max_range_speed_mps(double v_lo, double v_hi) const {
  require_speed_range(v_lo, v_hi);
  constexpr double kTinySpeed_mps = 1e-6;  // P / V is +inf at 0
  const double lo = std::max(v_lo, kTinySpeed_mps);
  if (v_hi <= lo) return v_hi;
  // d(P/V)/dV = (V P' - P) / V^2 has the sign of V P' - P.
  return minimise([this](double v) { return power_W(v) / v; },
                  [this](double v) { return v * power_derivative_W_per_mps(v) - power_W(v); }, lo,
                  v_hi);
}

double RotaryWingPower::ramp_energy_J(double v_start_mps, double v_end_mps,
                                      double duration_s) const {
  require(finite_nonnegative(v_start_mps) && finite_nonnegative(v_end_mps),
          "ramp speeds must be finite and >= 0");
  require(finite_nonnegative(duration_s), "ramp duration must be finite and >= 0");
  if (duration_s == 0.0) return 0.0;
  if (v_start_mps == v_end_mps) return power_W(v_start_mps) * duration_s;
  // With u = t / duration, the energy is duration * integral_0^1 P(v_start + u dv) du.
  const double dv = v_end_mps - v_start_mps;
  const auto power_at = [&](double u) { return power_W(v_start_mps + u * dv); };
  constexpr double kRelativeTolerance = 1e-12;
  return duration_s * integrate(power_at, 0.0, 1.0, kRelativeTolerance);
}

}  // namespace skylink
