#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/clearance/clearance_monitor.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/moving_obstacles.h"
#include "sim/flight/rate_clock.h"
#include "sim/physics/physics_world.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Stage "monitor": exact clearance to every static object (ClearanceMonitor) and every
// moving one at clearance_hz, and the collision verdict after a step in which Bullet saw a
// contact.
class ClearanceStage {
 public:
  ClearanceStage(const Scenario& scenario, const ClearanceMonitor::Geometry& geometry);

  // When due: reads d.n, d.t_s, d.x.p_W and the obstacles' poses; writes d.clearance_m.
  void sample(FlightData& d, MovingObstacles& moving);

  // From now on, `name` (a pad or the ground) leaves clearance and collisions.
  void ignore(const std::string& name) { monitor_.setIgnored(name); }

  // After a step whose contacts are not empty: the collisions at the vehicle position p_W and
  // time t_s, measured by FCL at that instant; empty when Bullet's contact is not (yet) one.
  // A non-solid obstacle Bullet reports up to its contact tolerance early: the overlap, and
  // so the collision, begins a step or so later. A solid one (ground, pad) stops the vehicle
  // at its surface, so touching it is the collision.
  std::vector<CollisionEvent> collisions(const Eigen::Vector3d& p_W, double t_s,
                                         PhysicsWorld& physics, MovingObstacles& moving);

  // Every object's minimum (those ever measured), static ones first.
  std::vector<ObjectClearance> minima(const MovingObstacles& moving) const;

 private:
  ClearanceMonitor monitor_;
  RateClock clock_;
};

}  // namespace uavsim::sim
