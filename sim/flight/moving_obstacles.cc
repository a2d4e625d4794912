#include "sim/flight/moving_obstacles.h"

#include <algorithm>

#include "sim/base/random_streams.h"

namespace uavsim::sim {

MovingObstacles::MovingObstacles(const Scenario& s, PhysicsWorld& physics)
    : clearance_(s.disturbances.dynamic_obstacles, s.vehicle.collision_radius_m) {
  const auto& list = s.disturbances.dynamic_obstacles;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const DynamicObstacle& o = list[i];
    motions_.emplace_back(o, s.sim.max_time_s,
                          streamSeed(s.sim.seed, std::string(streams::kObstaclePrefix) + o.name));
    const Eigen::Vector3d p0_W = motions_.back().p_W(0.0);
    const int id = o.shape == DynamicObstacleShape::kSphere
                       ? physics.addStaticSphere(o.name, "bird", o.radius_m, p0_W)
                       : physics.addStaticBox(o.name, "ground_vehicle", o.size_m,
                                              Eigen::Isometry3d(Eigen::Translation3d(p0_W)));
    physics.setSolid(id, false);  // a collision ends the run; only its depth matters
    body_ids_.push_back(id);
    poses_W_.push_back(Eigen::Isometry3d::Identity());
    yaws_rad_.push_back(0.0);
    truths_.push_back({p0_W, clearance_.boundingRadius_m(static_cast<int>(i))});
  }
}

void MovingObstacles::moveTo(double t_s, PhysicsWorld& physics) {
  for (std::size_t i = 0; i < motions_.size(); ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = motions_[i].p_W(t_s);
    yaws_rad_[i] = motions_[i].yaw_rad(t_s);
    X.linear() = Eigen::AngleAxisd(yaws_rad_[i], Eigen::Vector3d::UnitZ()).matrix();
    poses_W_[i] = X;
    truths_[i].p_W = X.translation();
    physics.setPose(body_ids_[i], X);
  }
}

void MovingObstacles::record(std::vector<ObstaclePath>& paths) const {
  for (std::size_t i = 0; i < poses_W_.size(); ++i) {
    paths[i].p_W.push_back(poses_W_[i].translation());
    paths[i].yaw_rad.push_back(yaws_rad_[i]);
  }
}

bool MovingObstacles::isBody(int physics_id) const {
  return std::find(body_ids_.begin(), body_ids_.end(), physics_id) != body_ids_.end();
}

}  // namespace uavsim::sim
