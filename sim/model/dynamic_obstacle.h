#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/model/world.h"

namespace uavsim::sim {

enum class DynamicObstacleShape { kSphere, kBox };

// A bird (sphere) or ground vehicle (box) moving along waypoints at a speed.
struct DynamicObstacle {
  std::string name;
  DynamicObstacleShape shape = DynamicObstacleShape::kSphere;
  double radius_m = 0.3;                             // sphere
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();  // box
  enum class Motion { kWaypoints, kRandomWalk };
  Motion motion = Motion::kWaypoints;
  // kWaypoints: the path; kRandomWalk: only the first is used, the starting point.
  std::vector<Eigen::Vector3d> waypoints_W;
  Bounds walk_region;  // kRandomWalk: each leg ends at a point drawn uniformly in this box
  double speed_mps = 1.0;
  double start_s = 0.0;  // waits at the first waypoint until then
  bool loop = false;     // kWaypoints: after the last waypoint, back to the first and on
};

}  // namespace uavsim::sim
