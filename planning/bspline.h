#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace uavsim::planning {

// The four uniform cubic B-spline basis functions on one span, u in [0, 1] (the landing study's
// section 1.3): N0 = (1 - u)^3 / 6, N1 = (3u^3 - 6u^2 + 4) / 6, N2 = (-3u^3 + 3u^2 + 3u + 1) / 6,
// N3 = u^3 / 6; and their derivatives in u (order 0 to 3).
std::array<double, 4> uniformCubicBasis(double u, int derivative = 0);

// A uniform cubic B-spline C(u) = sum_i N_i(u) P_i with parameter u in [0, spanCount()]: span k
// (0-based) is shaped by control points P_k .. P_k+3 with the basis above at u - k. C2 across
// the knots. clamped() repeats the first and last point three times, so the curve starts and
// ends exactly on them with zero first and second derivatives (at rest), and its first and last
// spans are straight.
class UniformCubicBspline {
 public:
  // Throws std::invalid_argument for fewer than 4 control points or a non-finite one.
  explicit UniformCubicBspline(std::vector<Eigen::Vector3d> control_points_W);
  // The curve that starts on points.front() and ends on points.back() at rest: both repeated
  // three times. Needs at least one point (one point gives a curve that stays on it).
  static UniformCubicBspline clamped(const std::vector<Eigen::Vector3d>& points_W);

  const std::vector<Eigen::Vector3d>& controlPoints() const { return points_; }
  int spanCount() const { return static_cast<int>(points_.size()) - 3; }

  // The derivative of C of the given order (0 to 3) in u; u is clamped to [0, spanCount()].
  // At a knot the span on its right is used (the last knot uses the last span).
  Eigen::Vector3d evaluate(double u, int derivative = 0) const;
  // The same on span k at local parameter t in [0, 1] (for continuity checks across knots).
  Eigen::Vector3d evaluateSpan(int span, double t, int derivative = 0) const;

 private:
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace uavsim::planning
