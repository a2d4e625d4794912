#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace uavsim::sim {

// The closest the vehicle came to one object, line, pad or the ground.
struct ObjectClearance {
  std::string name;
  std::string object_class;
  double min_m = 0.0;
  double time_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // vehicle position at the minimum
  bool known = true;                              // in the planner's prior map (WorldObject::known)
};

// Every class an ObjectClearance can have: the world's object classes, power lines, pads, the
// ground and the two kinds of moving obstacle (summary.json's clearance.min_m_by_class lists
// each, null when the world has none of it).
inline constexpr std::string_view kClearanceClasses[] = {
    "tower", "line",    "tree",   "building", "hill",
    "pad",   "generic", "ground", "bird",     "ground_vehicle"};

struct CollisionEvent {
  std::string object;
  double time_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // contact point
  double depth_m = 0.0;
};

}  // namespace uavsim::sim
