// Layer-3 filtering of a measurement, TS 36.331 Section 5.5.3.2:
//   F_n = (1 - a) F_{n-1} + a M_n,  a = 1 / 2^(k/4),  F_0 = M_1,
// with k the filterCoefficient (k = 0 gives a = 1: the filter is off). M_n is in dBm.
#pragma once

#include <cmath>

namespace skylink {

inline double l3_filter_weight(int filter_coefficient) {
  return 1.0 / std::exp2(static_cast<double>(filter_coefficient) / 4.0);
}

class L3Filter {
 public:
  explicit L3Filter(double weight = 1.0) : a_(weight) {}

  // The filtered value after measurement m (the first measurement is taken as it is).
  double update(double m) {
    value_ = started_ ? (1.0 - a_) * value_ + a_ * m : m;
    started_ = true;
    return value_;
  }
  double value() const { return value_; }
  bool started() const { return started_; }

 private:
  double a_;
  double value_ = 0.0;
  bool started_ = false;
};

}  // namespace skylink
