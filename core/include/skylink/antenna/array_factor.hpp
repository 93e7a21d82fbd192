// The vertical N-element ULA of the paper (Section II-B), normalised by N^2:
//   G_A(theta) = 10 log10( sin^2(N psi / 2) / (N^2 sin^2(psi / 2)) ),
//   psi = 2 pi (d / lambda) (cos theta - cos theta_t).
// For d = lambda / 2 this is the paper's formula with pi (cos theta - cos theta_t).
// sin(N x) / sin(x) = U_{N-1}(cos x), the Chebyshev polynomial of the second kind, so the
// factor is evaluated as (U_{N-1}(cos(psi/2)) / N)^2: no 0/0 at the steering angle.
#pragma once

namespace skylink {

// Linear power factor in [0, 1]; 1 exactly at theta = theta_t.
double array_factor_linear(int elements, double spacing_wavelengths, double cos_theta,
                           double cos_tilt);
double array_factor_dB(int elements, double spacing_wavelengths, double theta_deg,
                       double tilt_deg);

// (U_{N-1}(c) / N)^2 for c = cos(psi / 2); the building block shared with the batched engine.
inline double normalised_chebyshev_power(int elements, double c) {
  double u_prev = 1.0;  // U_0
  double u = 2.0 * c;   // U_1
  if (elements == 1) return 1.0;
  for (int k = 2; k < elements; ++k) {
    const double next = 2.0 * c * u - u_prev;
    u_prev = u;
    u = next;
  }
  const double ratio = u / elements;
  return ratio * ratio;
}

}  // namespace skylink
