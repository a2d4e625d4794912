#include "sim/sampling/exact_motion.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace uavsim::sim {

ExactMotionChecker::ExactMotionChecker(const ClearanceMonitor::Geometry& geometry,
                                       double inflation_m, const Bounds& bounds,
                                       double resolution_m)
    : inflation_m_(inflation_m),
      bounds_(bounds),
      resolution_m_(resolution_m),
      monitor_(geometry, inflation_m) {
  if (!(resolution_m > 0.0)) {
    throw std::invalid_argument("ExactMotionChecker: the motion resolution must be positive");
  }
}

double ExactMotionChecker::clearance_m(const Eigen::Vector3d& p_W) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const ClearanceMonitor::Sample sample = monitor_.query(p_W, 0.0);
  return sample.clearance_m ? *sample.clearance_m : std::numeric_limits<double>::infinity();
}

bool ExactMotionChecker::isValid(const Eigen::Vector3d& p_W) const {
  return bounds_.contains(p_W) && clearance_m(p_W) >= 0.0;
}

bool ExactMotionChecker::isMotionValid(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                                       double* last_valid_fraction) const {
  const double length_m = (b_W - a_W).norm();
  double s_m = 0.0, last_valid_m = 0.0;
  // Bounds are convex: both ends inside means the whole segment is.
  bool valid = bounds_.contains(a_W) && bounds_.contains(b_W);
  while (valid) {
    const Eigen::Vector3d p_W = length_m > 0.0 ? a_W + (s_m / length_m) * (b_W - a_W) : a_W;
    const double c_m = clearance_m(p_W);
    if (c_m < 0.0) {
      valid = false;
      break;
    }
    last_valid_m = s_m;
    if (s_m >= length_m) break;
    s_m = std::min(length_m, s_m + std::max(c_m, resolution_m_));
  }
  if (!valid && last_valid_fraction != nullptr) {
    *last_valid_fraction = length_m > 0.0 ? last_valid_m / length_m : 0.0;
  }
  return valid;
}

std::int64_t ExactMotionChecker::clearanceQueries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return monitor_.stats().queries;
}

std::vector<Eigen::Vector3d> shortcutPath(const ExactMotionChecker& checker,
                                          const std::vector<Eigen::Vector3d>& path_W) {
  if (path_W.size() < 3) return path_W;
  std::vector<Eigen::Vector3d> out{path_W.front()};
  std::size_t i = 0;
  while (i + 1 < path_W.size()) {
    std::size_t j = path_W.size() - 1;
    while (j > i + 1 && !checker.isMotionValid(path_W[i], path_W[j])) --j;
    out.push_back(path_W[j]);
    i = j;
  }
  return out;
}

}  // namespace uavsim::sim
