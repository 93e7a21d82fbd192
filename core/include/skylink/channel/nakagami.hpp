// Nakagami-m fading: the power gain Omega ~ Gamma(shape m, scale 1/m), E[Omega] = 1
// (paper Section II-B). Its moment generating function drives the exact ergodic rate.
#pragma once

namespace skylink {

// E[exp(-z X)] for X = mean * Omega: (1 + z mean / m)^-m.
double gamma_mgf(double z, double mean, double m);

// A link whose LoS state is random: LoS with probability p_los (mean power mean_los, shape
// m_los), NLoS otherwise. Its MGF is the two-term mixture of the Gamma MGFs.
struct MixtureLink {
  double p_los = 1.0;
  double mean_los = 0.0;
  double mean_nlos = 0.0;
  double m_los = 3.0;
  double m_nlos = 1.0;
};

double mixture_mgf(double z, const MixtureLink& link);

}  // namespace skylink
