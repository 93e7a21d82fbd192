// Unit conversions and physical constants. Every dB <-> linear conversion in Skylink goes
// through these helpers, so a quantity's unit is always visible at the call site.
#pragma once

#include <cmath>
#include <numbers>

namespace skylink {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kSpeedOfLight_mps = 299'792'458.0;

inline double db_to_linear(double value_dB) { return std::pow(10.0, value_dB / 10.0); }
inline double linear_to_db(double ratio) { return 10.0 * std::log10(ratio); }
inline double dBm_to_mW(double power_dBm) { return db_to_linear(power_dBm); }
inline double mW_to_dBm(double power_mW) { return linear_to_db(power_mW); }
inline constexpr double deg_to_rad(double angle_deg) { return angle_deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double angle_rad) { return angle_rad * 180.0 / kPi; }

// Wraps an angle to (-180, 180] degrees.
inline double wrap_deg(double angle_deg) {
  double wrapped = std::fmod(angle_deg + 180.0, 360.0);
  if (wrapped <= 0.0) wrapped += 360.0;
  return wrapped - 180.0;
}

}  // namespace skylink
