#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "sim/clearance/dynamic_clearance.h"
#include "sim/clearance/obstacle_motion.h"
#include "sim/flight/flight_result.h"
#include "sim/physics/physics_world.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/obstacle_sensor.h"

namespace uavsim::sim {

// Stage "move obstacles": the dynamic obstacles of a flight, their motions, their kinematic
// (non-solid) bodies in Bullet and their exact clearance. Reads the time; writes the
// obstacles' poses here and in the PhysicsWorld.
class MovingObstacles {
 public:
  MovingObstacles(const Scenario& scenario, PhysicsWorld& physics);

  bool empty() const { return motions_.empty(); }

  // Every obstacle to its pose at t, in Bullet too.
  void moveTo(double t_s, PhysicsWorld& physics);

  // Appends each obstacle's pose (its last moveTo) to its path; `paths` has one per obstacle.
  void record(std::vector<ObstaclePath>& paths) const;

  bool isBody(int physics_id) const;
  const std::vector<Eigen::Isometry3d>& poses_W() const { return poses_W_; }
  const std::vector<TrackedTruth>& truths() const { return truths_; }  // for the sensor
  DynamicClearance& clearance() { return clearance_; }
  const DynamicClearance& clearance() const { return clearance_; }

 private:
  std::vector<ObstacleMotion> motions_;
  std::vector<int> body_ids_;  // in the PhysicsWorld
  std::vector<Eigen::Isometry3d> poses_W_;
  std::vector<double> yaws_rad_;  // the poses' headings
  std::vector<TrackedTruth> truths_;
  DynamicClearance clearance_;
};

}  // namespace uavsim::sim
