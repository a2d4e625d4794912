#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <mutex>
#include <vector>

#include "sim/clearance/clearance_monitor.h"
#include "sim/model/world.h"

namespace uavsim::sim {

// State and motion validity of a sphere of radius inflation_m (the safety radius plus the
// vehicle's) against a world's exact geometry (every object, line, pad and the ground), inside
// the world's bounds: what the sampling planners check instead of a voxel grid.
//
// A motion is checked by conservative advancement: at a point of exact clearance c >= 0 no
// point within c of it can be blocked, so the check steps on by c and never steps over an
// obstacle. Where c is below resolution_m it steps by resolution_m: only there can a thinner
// sliver of an obstacle than that be missed. Thread-safe (one query at a time).
class ExactMotionChecker {
 public:
  // Keeps a reference to `geometry`, which must outlive the checker. Throws
  // std::invalid_argument for a radius or resolution that is not positive.
  ExactMotionChecker(const ClearanceMonitor::Geometry& geometry, double inflation_m,
                     const Bounds& bounds, double resolution_m);

  // Signed clearance of the sphere at p_W (negative: overlapping); +infinity in an empty world.
  double clearance_m(const Eigen::Vector3d& p_W) const;
  // Inside the bounds and clear (clearance >= 0).
  bool isValid(const Eigen::Vector3d& p_W) const;
  // True when the whole segment a_W to b_W is valid. Otherwise false and, when given,
  // *last_valid_fraction is where along it (0 at a, 1 at b) the last point checked valid lies.
  bool isMotionValid(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                     double* last_valid_fraction = nullptr) const;

  double inflation_m() const { return inflation_m_; }
  const Bounds& bounds() const { return bounds_; }
  std::int64_t clearanceQueries() const;

 private:
  double inflation_m_;
  Bounds bounds_;
  double resolution_m_;
  mutable std::mutex mutex_;
  mutable ClearanceMonitor monitor_;  // the exact distances; its minima and events are unused
};

// A path's shortcut by line of sight against the exact geometry: from each kept point, on to
// the farthest later point of `path_W` a valid motion reaches. Keeps both ends; a path of fewer
// than three points is returned as it is.
std::vector<Eigen::Vector3d> shortcutPath(const ExactMotionChecker& checker,
                                          const std::vector<Eigen::Vector3d>& path_W);

}  // namespace uavsim::sim
