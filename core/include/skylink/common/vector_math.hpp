// Vectorised cos and atan2 over arrays of doubles. Eigen 3.4 vectorises exp, log and sqrt
// for double but falls back to scalar libm calls for cos and atan2, which then dominate the
// per-position link evaluation. These loops are branch-free so the compiler vectorises
// them; exact range reduction and truncated series with remainders below 1e-16 keep them
// within a few ulps of libm (tests/core/common/vector_math_test.cpp checks 1e-15 absolute).
#pragma once

#include <cstddef>

namespace skylink {

// out[i] = cos(x[i]) for finite x[i]; out may alias x.
void vector_cos(const double* x, double* out, std::size_t n);

// out[i] = atan2(y[i], x[i]) in (-pi, pi] for finite inputs, atan2(0, 0) = 0.
void vector_atan2(const double* y, const double* x, double* out, std::size_t n);

}  // namespace skylink
