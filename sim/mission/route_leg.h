#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace uavsim::sim {

// One leg of a waypoints or patrol mission: to a waypoint (or home, to mission.start, at the
// end of a patrol), on the reference from departure of the previous leg to departure_s.
struct RouteLeg {
  std::optional<std::size_t> waypoint;  // into Mission::waypoints; none: home
  int lap = 1;                          // a patrol's, from 1
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();
  double tolerance_m = 0.5;
  double dwell_s = 0.0;
  double arrival_s = 0.0;               // the reference reaches the target, at rest
  double departure_s = 0.0;             // and leaves it after the dwell (or any turn to its yaw)
  std::vector<Eigen::Vector3d> path_W;  // the leg's shortcut path (shared by laps that fly it)
};

}  // namespace uavsim::sim
