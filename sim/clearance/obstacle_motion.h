#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/model/dynamic_obstacle.h"

namespace uavsim::sim {

// Where a dynamic obstacle is, as a pure function of time: any t may be queried in any
// order, O(log n) by binary search over the cumulative arc length of its path.
// - The obstacle waits at its first point until start_s, then moves at speed_mps along a
//   polyline. Zero-length legs (< 1e-9 m) are dropped.
// - kWaypoints: the polyline is the waypoints; it stops at the last one, or with loop
//   goes on round the closed polygon (last back to first) forever, one lap taking
//   perimeter / speed_mps. A single waypoint is a stationary obstacle.
// - kRandomWalk: from waypoints_W[0], each leg ends at a point uniform in walk_region
//   (x, y, z from three uniforms of the stream, in that order), legs drawn up front to
//   cover speed_mps * max_time_s of travel (at most kMaxLegs); after them it stops.
// - v_W is the exact velocity of the leg (0 while waiting or stopped). At a leg's end
//   point the next leg's velocity is reported.
// - yaw_rad is the heading of the present leg's horizontal direction (a ground vehicle
//   faces where it drives); a vertical leg, a stop and the wait keep the last heading,
//   and it is 0 before the first horizontal leg.
class ObstacleMotion {
 public:
  static constexpr int kMaxLegs = 1000000;

  // seed: the obstacle's own stream, streamSeed(run_seed, "obstacle:" + name); only the
  // random walk draws from it. Throws std::invalid_argument without waypoints, for a
  // negative or non-finite speed_mps, start_s or max_time_s, or (random walk) a
  // walk_region with min_W > max_W.
  ObstacleMotion(const DynamicObstacle& obstacle, double max_time_s, std::uint64_t seed);

  Eigen::Vector3d p_W(double t_s) const;
  Eigen::Vector3d v_W(double t_s) const;
  double yaw_rad(double t_s) const;

  // The polyline's points (closed: the first repeated at the end when looping) and its
  // length (for a loop, the perimeter).
  const std::vector<Eigen::Vector3d>& points_W() const { return points_W_; }
  double length_m() const { return arc_m_.back(); }

 private:
  // Where along the path the obstacle is at t: leg index and distance into it; leg -1
  // before the start (or on a stationary path), legs() when stopped at the end.
  struct Place {
    int leg = -1;
    double into_m = 0.0;
    bool later_lap = false;
  };
  Place place(double t_s) const;
  int legs() const { return static_cast<int>(points_W_.size()) - 1; }
  void addPoint(const Eigen::Vector3d& p_W);

  double speed_mps_;
  double start_s_;
  bool loop_ = false;
  std::vector<Eigen::Vector3d> points_W_;
  std::vector<double> arc_m_;           // arc length at each point, arc_m_[0] = 0
  std::vector<Eigen::Vector3d> dir_W_;  // unit direction of each leg
  std::vector<double> yaw_rad_;         // heading on each leg, the last one carried
  std::vector<bool> has_heading_;       // some leg up to this one is horizontal
};

}  // namespace uavsim::sim
