#include "sim/flight/reactive_stage.h"

#include <limits>

#include "sim/base/random_streams.h"
#include "sim/clearance/dynamic_clearance.h"

namespace uavsim::sim {

ReactiveStage::ReactiveStage(const Scenario& s, const ClearanceMonitor::Geometry& geometry,
                             bool has_dynamic_obstacles)
    : enabled_(s.controller.reactive && has_dynamic_obstacles),
      sensor_(s.disturbances.sensors.obstacles, streamSeed(s.sim.seed, streams::kObstacleSensor)),
      probe_(geometry, s.vehicle.collision_radius_m),
      avoidance_(layerParams(s)) {
  for (const DynamicObstacle& o : s.disturbances.dynamic_obstacles) {
    truths_.push_back({Eigen::Vector3d::Zero(), DynamicClearance::boundingRadiusOf_m(o)});
  }
}

control::ReactiveParams ReactiveStage::layerParams(const Scenario& s) {
  control::ReactiveParams p = s.controller.avoidance;
  p.vehicle_radius_m = s.vehicle.collision_radius_m;
  if (enabled_) {
    p.static_clearance = [this](const Eigen::Vector3d& p_W) {
      return probe_.query(p_W, 0.0).clearance_m.value_or(std::numeric_limits<double>::infinity());
    };
  }
  return p;
}

void ReactiveStage::sense(const FlightModel& /*model*/, const FlightData& d) {
  if (!enabled_) return;
  for (std::size_t i = 0; i < truths_.size(); ++i) {
    truths_[i].p_W = d.obstacle_poses_W[i].translation();
  }
  sensor_.update(d.t_s, d.x.p_W, d.estimate.p_W, truths_);
}

control::ReferencePoint ReactiveStage::adjust(const control::ReferencePoint& global,
                                              const FlightData& d, double dt_s) {
  if (!enabled_) return global;
  return avoidance_.adjust(global, d.estimate.p_W, d.estimate.v_W, sensor_.tracks(), dt_s);
}

}  // namespace uavsim::sim
