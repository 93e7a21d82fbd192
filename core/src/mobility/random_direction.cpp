// The random-direction (RD) mobility pattern of 3GPP TR 36.777 as the Sky Limits paper uses
// it (Section II-A): a uniform random start, then straight legs in uniform random directions.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "skylink/common/units.hpp"
#include "skylink/mobility/random.hpp"
#include "skylink/mobility/trajectory.hpp"

namespace skylink {
namespace {

// Bit flags of the area edges a point lies on.
constexpr unsigned kLeft = 1;
constexpr unsigned kRight = 2;
constexpr unsigned kBottom = 4;
constexpr unsigned kTop = 8;

struct Box {
  double half_width_m;
  double half_height_m;
};

struct Direction {
  double dx;
  double dy;
};

Direction direction_at(double angle_rad) {
  return {std::cos(angle_rad), std::sin(angle_rad)};
}

// Distance along d from p (inside the box) to the first edge, and which edges are hit there.
double distance_to_edge(const Point2& p, const Direction& d, const Box& box, unsigned& hits) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double tx = kInf;
  double ty = kInf;
  if (d.dx > 0.0) tx = (box.half_width_m - p.x_m) / d.dx;
  if (d.dx < 0.0) tx = (-box.half_width_m - p.x_m) / d.dx;
  if (d.dy > 0.0) ty = (box.half_height_m - p.y_m) / d.dy;
  if (d.dy < 0.0) ty = (-box.half_height_m - p.y_m) / d.dy;
  const double t = std::max(0.0, std::min(tx, ty));
  hits = 0;
  if (tx <= ty) hits |= d.dx > 0.0 ? kRight : kLeft;
  if (ty <= tx) hits |= d.dy > 0.0 ? kTop : kBottom;
  return t;
}

// Moves p by t along d, keeps it inside against rounding, and puts it exactly on the edges
// that were hit, so that later tests of "on the edge" can use exact comparisons.
void advance(Point2& p, const Direction& d, double t, const Box& box, unsigned hits) {
  p.x_m = std::clamp(p.x_m + t * d.dx, -box.half_width_m, box.half_width_m);
  p.y_m = std::clamp(p.y_m + t * d.dy, -box.half_height_m, box.half_height_m);
  if (hits & kLeft) p.x_m = -box.half_width_m;
  if (hits & kRight) p.x_m = box.half_width_m;
  if (hits & kBottom) p.y_m = -box.half_height_m;
  if (hits & kTop) p.y_m = box.half_height_m;
}

unsigned edges_touched(const Point2& p, const Box& box) {
  unsigned edges = 0;
  if (p.x_m == -box.half_width_m) edges |= kLeft;
  if (p.x_m == box.half_width_m) edges |= kRight;
  if (p.y_m == -box.half_height_m) edges |= kBottom;
  if (p.y_m == box.half_height_m) edges |= kTop;
  return edges;
}

// A direction uniform over those pointing into the box from a point on the given edges (the
// full circle when on none): a half circle on an edge, a quarter circle in a corner.
Direction inward_direction(unsigned edges, Rng& rng) {
  constexpr double kHalfPi = 0.5 * kPi;
  struct Arc {
    double start_rad;
    double span_rad;
  };
  Arc arc{0.0, 2.0 * kPi};  // on no edge, or on opposite edges of a degenerate box
  switch (edges) {
    case kLeft:
      arc = {-kHalfPi, kPi};
      break;
    case kRight:
      arc = {kHalfPi, kPi};
      break;
    case kBottom:
      arc = {0.0, kPi};
      break;
    case kTop:
      arc = {kPi, kPi};
      break;
    case kLeft | kBottom:
      arc = {0.0, kHalfPi};
      break;
    case kLeft | kTop:
      arc = {-kHalfPi, kHalfPi};
      break;
    case kRight | kBottom:
      arc = {kHalfPi, kHalfPi};
      break;
    case kRight | kTop:
      arc = {kPi, kHalfPi};
      break;
    default:
      break;
  }
  return direction_at(arc.start_rad + arc.span_rad * rng.uniform01());
}

// One leg of length `leg_m` that bounces off the edges like a billiard ball.
void reflecting_leg(Point2& p, Direction d, double leg_m, const Box& box,
                    std::vector<Point2>& vertices) {
  double remaining = leg_m;
  while (remaining > 0.0) {
    unsigned hits = 0;
    const double t = distance_to_edge(p, d, box, hits);
    if (remaining <= t) {
      advance(p, d, remaining, box, 0);
      vertices.push_back(p);
      return;
    }
    advance(p, d, t, box, hits);
    if (t > 0.0) vertices.push_back(p);
    if (hits & (kLeft | kRight)) d.dx = -d.dx;
    if (hits & (kBottom | kTop)) d.dy = -d.dy;
    remaining -= t;
  }
}

std::vector<Point2> reflect_path(Point2 p, double path_m, double leg_m, const Box& box, Rng& rng) {
  std::vector<Point2> vertices{p};
  double remaining = path_m;
  while (remaining > 0.0) {
    const double leg = std::min(leg_m, remaining);
    reflecting_leg(p, direction_at(rng.uniform(0.0, 2.0 * kPi)), leg, box, vertices);
    remaining -= leg;
  }
  return vertices;
}

std::vector<Point2> redraw_path(Point2 p, double path_m, double leg_m, const Box& box, Rng& rng) {
  std::vector<Point2> vertices{p};
  double remaining = path_m;
  Direction d = inward_direction(edges_touched(p, box), rng);
  while (remaining > 0.0) {
    const double leg = std::min(leg_m, remaining);
    unsigned hits = 0;
    const double t = distance_to_edge(p, d, box, hits);
    if (leg <= t) {
      advance(p, d, leg, box, 0);
      remaining -= leg;
    } else {  // the leg would leave the area: cut it at the edge
      advance(p, d, t, box, hits);
      remaining -= t;
    }
    if (vertices.back().x_m != p.x_m || vertices.back().y_m != p.y_m) vertices.push_back(p);
    d = inward_direction(edges_touched(p, box), rng);
  }
  return vertices;
}

}  // namespace

Trajectory make_random_direction_trajectory(const MissionConfig& mission,
                                            const std::array<double, 2>& area_m,
                                            std::uint64_t seed) {
  auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  if (!positive(mission.path_length_m) || !positive(mission.leg_length_m) || !positive(area_m[0]) ||
      !positive(area_m[1])) {
    throw std::invalid_argument(
        "random-direction trajectory: path_length_m, leg_length_m and the area must be > 0");
  }
  const bool reflect = mission.boundary == "reflect";
  if (!reflect && mission.boundary != "redraw") {
    throw std::invalid_argument(
        "random-direction trajectory: boundary must be \"reflect\" or "
        "\"redraw\", got \"" +
        mission.boundary + "\"");
  }
  const Box box{0.5 * area_m[0], 0.5 * area_m[1]};
  Rng rng(Rng::derive_seed(seed, kTrajectoryRngStream));
  const Point2 start{rng.uniform(-box.half_width_m, box.half_width_m),
                     rng.uniform(-box.half_height_m, box.half_height_m)};
  return Trajectory(
      reflect ? reflect_path(start, mission.path_length_m, mission.leg_length_m, box, rng)
              : redraw_path(start, mission.path_length_m, mission.leg_length_m, box, rng));
}

}  // namespace skylink
