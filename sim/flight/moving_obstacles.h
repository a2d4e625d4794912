#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "sim/clearance/obstacle_motion.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/flight_result.h"
#include "sim/physics/physics_world.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Stage "move obstacles": the dynamic obstacles of a flight and their motions. Each is a
// kinematic (non-solid) body of the physics world, added at construction. Reads d.t_s; writes
// d.obstacle_poses_W and d.obstacle_yaws_rad, which the physics world takes before its step
// (pose()).
class MovingObstacles {
 public:
  MovingObstacles(const Scenario& scenario, PhysicsWorld& physics);

  bool empty() const { return motions_.empty(); }

  // The obstacles before the first step: the poses' vectors, one per obstacle.
  void start(FlightData& d) const;
  // Every obstacle to its pose at d.t_s.
  void update(const FlightModel& /*model*/, FlightData& d) const { moveTo(d.t_s, d); }
  // The same at t_s (the end of a step, where its contacts are measured).
  void moveTo(double t_s, FlightData& d) const;
  // The physics world's bodies of the obstacles to their poses in d.
  void pose(const FlightData& d, PhysicsWorld& physics) const;

  // The obstacles' ids in the physics world, in scenario order.
  const std::vector<int>& bodyIds() const { return body_ids_; }

 private:
  std::vector<ObstacleMotion> motions_;
  std::vector<int> body_ids_;
};

// Appends each obstacle's pose in d to its path; `paths` has one per obstacle.
void recordObstacles(const FlightData& d, std::vector<ObstaclePath>& paths);

}  // namespace uavsim::sim
