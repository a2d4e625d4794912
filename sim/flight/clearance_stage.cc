#include "sim/flight/clearance_stage.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace uavsim::sim {
namespace {

std::optional<double> smaller(std::optional<double> a, std::optional<double> b) {
  if (!a) return b;
  if (!b) return a;
  return std::min(*a, *b);
}

}  // namespace

ClearanceStage::ClearanceStage(const Scenario& s, const ClearanceMonitor::Geometry& geometry)
    : monitor_(geometry, s.vehicle.collision_radius_m),
      clock_(s.sim.physics_hz, s.sim.clearance_hz) {}

void ClearanceStage::sample(FlightData& d, MovingObstacles& moving) {
  if (!clock_.due(d.n)) return;
  d.clearance_m = monitor_.query(d.x.p_W, d.t_s).clearance_m;
  if (!moving.empty()) {
    d.clearance_m =
        smaller(d.clearance_m, moving.clearance().query(d.x.p_W, moving.poses_W(), d.t_s));
  }
}

std::vector<CollisionEvent> ClearanceStage::collisions(const Eigen::Vector3d& p_W, double t_s,
                                                       PhysicsWorld& physics,
                                                       MovingObstacles& moving) {
  monitor_.query(p_W, t_s);
  const Contact& c = physics.contacts().front();
  if (!moving.empty() && moving.isBody(c.object_id)) {
    moving.moveTo(t_s, physics);
    moving.clearance().query(p_W, moving.poses_W(), t_s);
  }
  std::vector<CollisionEvent> found;
  if (!monitor_.collisions().empty() || !moving.clearance().collisions().empty()) {
    found = monitor_.collisions();
    for (const CollisionEvent& e : moving.clearance().collisions()) found.push_back(e);
  } else if (physics.staticObject(c.object_id).solid) {
    found.push_back({std::string(c.object), t_s, c.p_W, std::max(0.0, c.depth_m)});
  }
  return found;
}

std::vector<ObjectClearance> ClearanceStage::minima(const MovingObstacles& moving) const {
  std::vector<ObjectClearance> all;
  for (const ObjectClearance& c : monitor_.clearances()) {
    if (std::isfinite(c.min_m)) all.push_back(c);
  }
  for (const ObjectClearance& c : moving.clearance().clearances()) {
    if (std::isfinite(c.min_m)) all.push_back(c);
  }
  return all;
}

}  // namespace uavsim::sim
