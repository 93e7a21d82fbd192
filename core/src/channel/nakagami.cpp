#include "skylink/channel/nakagami.hpp"

#include <cmath>

namespace skylink {

double gamma_mgf(double z, double mean, double m) {
  // (1 + z mean/m)^-m, through log1p so that small z*mean keeps its precision.
  return std::exp(-m * std::log1p(z * mean / m));
}

double mixture_mgf(double z, const MixtureLink& link) {
  const double los = gamma_mgf(z, link.mean_los, link.m_los);
  if (link.p_los >= 1.0) return los;
  return link.p_los * los + (1.0 - link.p_los) * gamma_mgf(z, link.mean_nlos, link.m_nlos);
}

}  // namespace skylink
