#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/clearance/clearance_monitor.h"
#include "sim/clearance/dynamic_clearance.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/rate_clock.h"
#include "sim/physics/physics_world.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Stage "monitor": exact clearance to every static object (ClearanceMonitor) and every
// moving one (DynamicClearance) at clearance_hz, and the collision verdict after a step in
// which Bullet saw a contact. From d.descent_pad on, that pad and the ground leave both.
class ClearanceStage {
 public:
  // `bodies`: the physics world with every object of the flight in it, read here once for
  // which are solid; `obstacle_ids`: the moving obstacles' among them (MovingObstacles::bodyIds).
  ClearanceStage(const Scenario& scenario, const ClearanceMonitor::Geometry& geometry,
                 const PhysicsWorld& bodies, const std::vector<int>& obstacle_ids);

  // When due: reads d.n, d.t_s, d.x.p_W and d.obstacle_poses_W; writes d.clearance_m.
  void sample(const FlightModel& model, FlightData& d);

  // After a step whose d.contacts are not empty: the collisions at the vehicle position d.x.p_W
  // at the step's end t_s (d.obstacle_poses_W there), measured by FCL at that instant; empty
  // when Bullet's contact is not (yet) one. A non-solid obstacle Bullet reports up to its
  // contact tolerance early: the overlap, and so the collision, begins a step or so later. A
  // solid one (ground, pad) stops the vehicle at its surface, so touching it is the collision.
  std::vector<CollisionEvent> collisions(const FlightModel& model, const FlightData& d, double t_s);

  // Every object's minimum (those ever measured), static ones first.
  std::vector<ObjectClearance> minima() const;

 private:
  // d.descent_pad into the monitor, before its next query.
  void ignore(const FlightData& d);

  ClearanceMonitor monitor_;
  DynamicClearance moving_;
  RateClock clock_;
  bool has_ground_;
  bool ignoring_ = false;                  // the landing zone
  std::vector<std::uint8_t> solid_;        // by physics id
  std::vector<std::uint8_t> is_obstacle_;  // by physics id: a moving obstacle's body
};

}  // namespace uavsim::sim
