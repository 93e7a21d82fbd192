// Propulsion power of a rotary-wing UAV in steady level flight, after Zeng, Xu, Zhang,
// "Energy minimization for wireless communication with rotary-wing UAV", IEEE TWC 18(4),
// 2019, Eq. (12):
//
//   P(V) = P0 (1 + 3 V^2 / U_tip^2) + Pi (sqrt(1 + V^4 / (4 v0^4)) - V^2 / (2 v0^2))^(1/2)
//          + 1/2 d0 rho s A V^3
//
// The Sky Limits paper prints v0^2 inside the root; that is a typo, the original has v0^4.
#pragma once

#include "skylink/config/scenario.hpp"

namespace skylink {

class RotaryWingPower {
 public:
  // Throws std::invalid_argument unless P0, Pi, d0, rho, s, A are finite and >= 0 and
  // U_tip, v0 are finite and > 0 (Pi = 0 is allowed: it switches the induced term off).
  explicit RotaryWingPower(const PowerConfig& config);

  // P(V) for a horizontal speed V >= 0 (the model depends on V^2 and V^3; use |V|).
  double power_W(double speed_mps) const;
  // P(0) = P0 + Pi.
  double hover_power_W() const;
  // P(V) / V, energy per metre flown; +inf at V = 0.
  double energy_per_m_J(double speed_mps) const;

  // V_me: argmin of P on [v_lo, v_hi] (maximum-endurance speed).
  double min_power_speed_mps(double v_lo, double v_hi) const;
  // V_mr: argmin of P / V on [max(v_lo, tiny), v_hi] (maximum-range speed).
  double max_range_speed_mps(double v_lo, double v_hi) const;

  // Integral of P(v(t)) dt with v linear in t from v_start to v_end over duration_s
  // (adaptive Gauss-Kronrod, relative accuracy 1e-12). duration 0 gives 0; equal speeds give
  // P(v) * duration exactly.
  double ramp_energy_J(double v_start_mps, double v_end_mps, double duration_s) const;

  const PowerConfig& config() const { return config_; }

 private:
  double power_derivative_W_per_mps(double speed_mps) const;

  PowerConfig config_;
  double drag_coefficient_;  // 1/2 d0 rho s A, the K_u of the Sky Limits paper
};

}  // namespace skylink
