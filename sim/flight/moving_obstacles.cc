#include "sim/flight/moving_obstacles.h"

#include "sim/base/random_streams.h"

namespace uavsim::sim {

MovingObstacles::MovingObstacles(const Scenario& s, PhysicsWorld& physics) {
  for (const DynamicObstacle& o : s.disturbances.dynamic_obstacles) {
    motions_.emplace_back(o, s.sim.max_time_s,
                          streamSeed(s.sim.seed, std::string(streams::kObstaclePrefix) + o.name));
    const Eigen::Vector3d p0_W = motions_.back().p_W(0.0);
    const int id = o.shape == DynamicObstacleShape::kSphere
                       ? physics.addStaticSphere(o.name, "bird", o.radius_m, p0_W)
                       : physics.addStaticBox(o.name, "ground_vehicle", o.size_m,
                                              Eigen::Isometry3d(Eigen::Translation3d(p0_W)));
    physics.setSolid(id, false);  // a collision ends the run; only its depth matters
    body_ids_.push_back(id);
  }
}

void MovingObstacles::start(FlightData& d) const {
  d.obstacle_poses_W.assign(motions_.size(), Eigen::Isometry3d::Identity());
  d.obstacle_yaws_rad.assign(motions_.size(), 0.0);
}

void MovingObstacles::moveTo(double t_s, FlightData& d) const {
  for (std::size_t i = 0; i < motions_.size(); ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = motions_[i].p_W(t_s);
    d.obstacle_yaws_rad[i] = motions_[i].yaw_rad(t_s);
    X.linear() = Eigen::AngleAxisd(d.obstacle_yaws_rad[i], Eigen::Vector3d::UnitZ()).matrix();
    d.obstacle_poses_W[i] = X;
  }
}

void MovingObstacles::pose(const FlightData& d, PhysicsWorld& physics) const {
  for (std::size_t i = 0; i < body_ids_.size(); ++i) {
    physics.setPose(body_ids_[i], d.obstacle_poses_W[i]);
  }
}

void recordObstacles(const FlightData& d, std::vector<ObstaclePath>& paths) {
  for (std::size_t i = 0; i < d.obstacle_poses_W.size(); ++i) {
    paths[i].p_W.push_back(d.obstacle_poses_W[i].translation());
    paths[i].yaw_rad.push_back(d.obstacle_yaws_rad[i]);
  }
}

}  // namespace uavsim::sim
