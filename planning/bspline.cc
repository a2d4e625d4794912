#include "planning/bspline.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace uavsim::planning {

std::array<double, 4> uniformCubicBasis(double u, int derivative) {
  const double v = 1.0 - u;
  switch (derivative) {
    case 0:
      return {v * v * v / 6.0, (3 * u * u * u - 6 * u * u + 4) / 6.0,
              (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6.0, u * u * u / 6.0};
    case 1:
      return {-v * v / 2.0, (3 * u * u - 4 * u) / 2.0, (-3 * u * u + 2 * u + 1) / 2.0, u * u / 2.0};
    case 2:
      return {v, 3 * u - 2, -3 * u + 1, u};
    case 3:
      return {-1.0, 3.0, -3.0, 1.0};
    default:
      throw std::invalid_argument("uniformCubicBasis: derivative must be 0, 1, 2 or 3");
  }
}

UniformCubicBspline::UniformCubicBspline(std::vector<Eigen::Vector3d> control_points_W)
    : points_(std::move(control_points_W)) {
  if (points_.size() < 4) {
    throw std::invalid_argument(
        "UniformCubicBspline: needs at least 4 control points (use clamped() for fewer)");
  }
  for (const Eigen::Vector3d& p : points_) {
    if (!p.allFinite())
      throw std::invalid_argument("UniformCubicBspline: a control point is not finite");
  }
}

UniformCubicBspline UniformCubicBspline::clamped(const std::vector<Eigen::Vector3d>& points_W) {
  if (points_W.empty()) throw std::invalid_argument("UniformCubicBspline::clamped: needs a point");
  std::vector<Eigen::Vector3d> p;
  p.reserve(points_W.size() + 4);
  p.insert(p.end(), 2, points_W.front());
  p.insert(p.end(), points_W.begin(), points_W.end());
  p.insert(p.end(), 2, points_W.back());
  return UniformCubicBspline(std::move(p));
}

Eigen::Vector3d UniformCubicBspline::evaluateSpan(int span, double t, int derivative) const {
  assert(span >= 0 && span < spanCount());
  const std::array<double, 4> n = uniformCubicBasis(t, derivative);
  // Relative to P_k+1 (the basis sums to one, its derivatives to zero), so that repeated points
  // cancel exactly: a clamped curve starts and ends exactly on its ends, at rest.
  const Eigen::Vector3d& o = points_[span + 1];
  const Eigen::Vector3d rel =
      n[0] * (points_[span] - o) + n[2] * (points_[span + 2] - o) + n[3] * (points_[span + 3] - o);
  return derivative == 0 ? Eigen::Vector3d(o + rel) : rel;
}

Eigen::Vector3d UniformCubicBspline::evaluate(double u, int derivative) const {
  const double clamped = std::clamp(u, 0.0, static_cast<double>(spanCount()));
  const int span = std::min(static_cast<int>(std::floor(clamped)), spanCount() - 1);
  return evaluateSpan(span, clamped - span, derivative);
}

}  // namespace uavsim::planning
