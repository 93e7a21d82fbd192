// Semantic checks of a scenario: every field against its allowed range, all reported at once.
#pragma once

#include "skylink/common/field_error.hpp"
#include "skylink/config/scenario.hpp"

namespace skylink {

// The 36.777 UMa-AV formulas hold for 22.5 m < h <= 300 m (paper Section II-B).
inline constexpr double kMinAltitude_m = 22.5;
inline constexpr double kMaxAltitude_m = 300.0;

FieldErrors validate_scenario(const Scenario& scenario);

}  // namespace skylink
