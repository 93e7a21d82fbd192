// Arc-length parametrised polyline.
#include "skylink/mobility/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace skylink {

Trajectory::Trajectory(std::vector<Point2> vertices) : vertices_(std::move(vertices)) {
  if (vertices_.empty()) throw std::invalid_argument("Trajectory: needs at least one vertex");
  cumulative_m_.reserve(vertices_.size());
  cumulative_m_.push_back(0.0);
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    if (!std::isfinite(vertices_[i].x_m) || !std::isfinite(vertices_[i].y_m)) {
      throw std::invalid_argument("Trajectory: vertex " + std::to_string(i) + " is not finite");
    }
    if (i == 0) continue;
    const double leg = std::hypot(vertices_[i].x_m - vertices_[i - 1].x_m,
                                  vertices_[i].y_m - vertices_[i - 1].y_m);
    cumulative_m_.push_back(cumulative_m_.back() + leg);
  }
}

Point2 Trajectory::position_at(double s_m) const {
  if (!(s_m > 0.0)) return vertices_.front();
  if (s_m >= length_m()) return vertices_.back();
  // The leg [i - 1, i] with cumulative[i - 1] <= s < cumulative[i]; it has positive length.
  const auto next = std::upper_bound(cumulative_m_.begin(), cumulative_m_.end(), s_m);
  const auto i = static_cast<std::size_t>(next - cumulative_m_.begin());
  const Point2& a = vertices_[i - 1];
  const Point2& b = vertices_[i];
  const double fraction = (s_m - cumulative_m_[i - 1]) / (cumulative_m_[i] - cumulative_m_[i - 1]);
  return {a.x_m + fraction * (b.x_m - a.x_m), a.y_m + fraction * (b.y_m - a.y_m)};
}

}  // namespace skylink
