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

ClearanceStage::ClearanceStage(const Scenario& s, const ClearanceMonitor::Geometry& geometry,
                               const PhysicsWorld& bodies, const std::vector<int>& obstacle_ids)
    : monitor_(geometry, s.vehicle.collision_radius_m),
      moving_(s.disturbances.dynamic_obstacles, s.vehicle.collision_radius_m),
      clock_(s.sim.physics_hz, s.sim.clearance_hz),
      has_ground_(s.world.ground_height_m.has_value()) {
  const int n = bodies.numStaticObjects();
  solid_.resize(static_cast<std::size_t>(n));
  is_obstacle_.assign(static_cast<std::size_t>(n), 0);
  for (int id = 0; id < n; ++id) {
    solid_[static_cast<std::size_t>(id)] = bodies.staticObject(id).solid ? 1 : 0;
  }
  for (const int id : obstacle_ids) is_obstacle_[static_cast<std::size_t>(id)] = 1;
}

void ClearanceStage::ignore(const FlightData& d) {
  if (ignoring_ || d.descent_pad == nullptr) return;
  // From here the pad and the ground are the goal, not hazards (the contract).
  ignoring_ = true;
  monitor_.setIgnored(d.descent_pad->name);
  if (has_ground_) monitor_.setIgnored("ground");
}

void ClearanceStage::sample(const FlightModel& /*model*/, FlightData& d) {
  ignore(d);
  if (!clock_.due(d.n)) return;
  d.clearance_m = monitor_.query(d.x.p_W, d.t_s).clearance_m;
  if (!d.obstacle_poses_W.empty()) {
    d.clearance_m = smaller(d.clearance_m, moving_.query(d.x.p_W, d.obstacle_poses_W, d.t_s));
  }
}

std::vector<CollisionEvent> ClearanceStage::collisions(const FlightModel& /*model*/,
                                                       const FlightData& d, double t_s) {
  ignore(d);
  const Eigen::Vector3d& p_W = d.x.p_W;
  monitor_.query(p_W, t_s);
  const Contact& c = d.contacts.front();
  const auto id = static_cast<std::size_t>(c.object_id);
  if (is_obstacle_[id]) moving_.query(p_W, d.obstacle_poses_W, t_s);
  std::vector<CollisionEvent> found;
  if (!monitor_.collisions().empty() || !moving_.collisions().empty()) {
    found = monitor_.collisions();
    for (const CollisionEvent& e : moving_.collisions()) found.push_back(e);
  } else if (solid_[id]) {
    found.push_back({std::string(c.object), t_s, c.p_W, std::max(0.0, c.depth_m)});
  }
  return found;
}

std::vector<ObjectClearance> ClearanceStage::minima() const {
  std::vector<ObjectClearance> all;
  for (const ObjectClearance& c : monitor_.clearances()) {
    if (std::isfinite(c.min_m)) all.push_back(c);
  }
  for (const ObjectClearance& c : moving_.clearances()) {
    if (std::isfinite(c.min_m)) all.push_back(c);
  }
  return all;
}

}  // namespace uavsim::sim
