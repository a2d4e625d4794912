#include "sim/clearance/dynamic_clearance.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <cassert>
#include <cmath>
#include <limits>
#include <variant>

namespace uavsim::sim {

struct DynamicClearance::Shapes {
  fcl::detail::GJKSolver_libccdd solver;
  fcl::Sphered vehicle{1.0};
  std::vector<std::variant<fcl::Sphered, fcl::Boxd>> obstacles;
  std::vector<double> bounding_radius_m;
};

DynamicClearance::DynamicClearance(const std::vector<DynamicObstacle>& obstacles,
                                   double vehicle_radius_m)
    : shapes_(std::make_unique<Shapes>()) {
  shapes_->vehicle = fcl::Sphered(vehicle_radius_m);
  for (const DynamicObstacle& o : obstacles) {
    const bool sphere = o.shape == DynamicObstacleShape::kSphere;
    if (sphere) {
      shapes_->obstacles.emplace_back(fcl::Sphered(o.radius_m));
    } else {
      shapes_->obstacles.emplace_back(fcl::Boxd(o.size_m));
    }
    shapes_->bounding_radius_m.push_back(boundingRadiusOf_m(o));
    ObjectClearance c;
    c.name = o.name;
    c.object_class = sphere ? "bird" : "ground_vehicle";
    c.min_m = std::numeric_limits<double>::infinity();
    clearances_.push_back(c);
  }
  collided_.assign(obstacles.size(), false);
}

DynamicClearance::~DynamicClearance() = default;
DynamicClearance::DynamicClearance(DynamicClearance&&) noexcept = default;
DynamicClearance& DynamicClearance::operator=(DynamicClearance&&) noexcept = default;

double DynamicClearance::boundingRadius_m(int i) const { return shapes_->bounding_radius_m[i]; }

double DynamicClearance::boundingRadiusOf_m(const DynamicObstacle& o) {
  return o.shape == DynamicObstacleShape::kSphere ? o.radius_m : 0.5 * o.size_m.norm();
}

std::optional<double> DynamicClearance::query(const Eigen::Vector3d& p_W,
                                              const std::vector<Eigen::Isometry3d>& X_WO,
                                              double t_s) {
  assert(X_WO.size() == clearances_.size());
  std::optional<double> smallest;
  fcl::Transform3d X_WS = fcl::Transform3d::Identity();
  X_WS.translation() = p_W;
  for (std::size_t i = 0; i < clearances_.size(); ++i) {
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.linear() = X_WO[i].linear();
    X.translation() = X_WO[i].translation();
    double gap_m = std::numeric_limits<double>::infinity();
    Eigen::Vector3d p_sphere_W, p_obstacle_W;
    const bool separated = std::visit(
        [&](const auto& shape) {
          return shapes_->solver.shapeDistance(shapes_->vehicle, X_WS, shape, X, &gap_m,
                                               &p_sphere_W, &p_obstacle_W);
        },
        shapes_->obstacles[i]);
    double clearance_m = gap_m;
    Eigen::Vector3d contact_W = p_obstacle_W;
    if (!separated) {
      // FCL's distance says only "colliding" for primitives: the depth comes from contacts.
      std::vector<fcl::ContactPointd> contacts;
      std::visit(
          [&](const auto& shape) {
            return shapes_->solver.shapeIntersect(shapes_->vehicle, X_WS, shape, X, &contacts);
          },
          shapes_->obstacles[i]);
      clearance_m = 0.0;
      contact_W = p_W;
      for (const fcl::ContactPointd& c : contacts) {
        if (-c.penetration_depth < clearance_m)
          clearance_m = -c.penetration_depth, contact_W = c.pos;
      }
      if (!collided_[i]) {
        collided_[i] = true;
        collisions_.push_back({clearances_[i].name, t_s, contact_W, -clearance_m});
      }
    }
    ObjectClearance& c = clearances_[i];
    if (clearance_m < c.min_m) {
      c.min_m = clearance_m;
      c.time_s = t_s;
      c.p_W = p_W;
    }
    if (!smallest || clearance_m < *smallest) smallest = clearance_m;
  }
  return smallest;
}

}  // namespace uavsim::sim
