#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "sim/clearance/clearance_events.h"
#include "sim/model/dynamic_obstacle.h"

namespace uavsim::sim {

// Exact clearance (FCL, as for the static world) between the vehicle's collision sphere and
// each dynamic obstacle at its pose of the moment, with per-obstacle minima and collisions
// in the same form as ClearanceMonitor's. Classes: "bird" for a sphere, "ground_vehicle" for
// a box. Overlap gives minus the penetration depth.
class DynamicClearance {
 public:
  DynamicClearance(const std::vector<DynamicObstacle>& obstacles, double vehicle_radius_m);
  ~DynamicClearance();
  DynamicClearance(DynamicClearance&&) noexcept;
  DynamicClearance& operator=(DynamicClearance&&) noexcept;

  // X_WO[i]: obstacle i's pose now (centre, and a box's yaw). Returns the smallest clearance
  // and records minima and the first overlap of each obstacle; none without obstacles.
  std::optional<double> query(const Eigen::Vector3d& p_W,
                              const std::vector<Eigen::Isometry3d>& X_WO, double t_s);

  const std::vector<ObjectClearance>& clearances() const { return clearances_; }
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }
  // The centre-to-surface bound of obstacle i: its bounding sphere's radius.
  double boundingRadius_m(int i) const;
  // The same of an obstacle.
  static double boundingRadiusOf_m(const DynamicObstacle& obstacle);

 private:
  struct Shapes;
  std::unique_ptr<Shapes> shapes_;
  std::vector<ObjectClearance> clearances_;
  std::vector<CollisionEvent> collisions_;
  std::vector<bool> collided_;
};

}  // namespace uavsim::sim
