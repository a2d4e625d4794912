#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "sim/physics/bullet_mesh.h"
#include "sim/physics/ray_hit.h"

namespace uavsim::sim {

// Rays against the real geometry of a world with Bullet: its collision world (its dynamic AABB
// tree over the shapes, btBvhTriangleMeshShape for meshes) answers each ray with the nearest hit
// of the ray's axis (GJK-based convex casts for the primitive shapes, so within Bullet's
// tolerance of them), and thin conductors are seen with the beam's divergence (setWireModel,
// beamWireRange) rather than by the axis alone. The range sensor casts with RayCaster (Embree);
// this one is the reference it is checked against (tests/sim/world_range_test.cc) and measured
// against (bench/range_bench.cc).
//
// Bullet types stay inside bullet_ray_caster.cc, as in PhysicsWorld.
class BulletRayCaster {
 public:
  BulletRayCaster();
  ~BulletRayCaster();
  BulletRayCaster(BulletRayCaster&&) noexcept;
  BulletRayCaster& operator=(BulletRayCaster&&) noexcept;
  BulletRayCaster(const BulletRayCaster&) = delete;
  BulletRayCaster& operator=(const BulletRayCaster&) = delete;

  // Shapes in the pose X_WO of their frame O, as PhysicsWorld's (box and cylinder centred on O,
  // the cylinder's axis z_O). `tag` is reported with the hits. Each returns a shape id for
  // setPose. All throw std::invalid_argument for non-positive sizes or a mesh without triangles.
  int addBox(const Eigen::Vector3d& size_m, const Eigen::Isometry3d& X_WO, int tag);
  int addSphere(double radius_m, const Eigen::Isometry3d& X_WO, int tag);
  int addCylinder(double radius_m, double height_m, const Eigen::Isometry3d& X_WO, int tag);
  int addTriangleMesh(const std::vector<Eigen::Vector3d>& vertices_O,
                      const std::vector<Eigen::Vector3i>& triangles, const Eigen::Isometry3d& X_WO,
                      int tag);
  // The same with a mesh already built for Bullet, shared with its other users.
  int addTriangleMesh(std::shared_ptr<const BulletMesh> mesh, const Eigen::Isometry3d& X_WO,
                      int tag);
  // A straight piece of conductor, a capsule from a_W to b_W: hit by a beam whose axis enters it
  // or whose footprint it crosses, when its diameter is at least min_return_fraction of the
  // footprint's diameter (divergence_rad * range) there.
  void addWire(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double radius_m, int tag);
  // Set before addWire: the beam's full divergence angle and the fraction (defaults 0 and 1:
  // the axis alone).
  void setWireModel(double divergence_rad, double min_return_fraction);

  // Moves shape `id` (a moving obstacle) to X_WO; seen there by the next cast.
  void setPose(int id, const Eigen::Isometry3d& X_WO);

  // One ray from origin_W along the unit direction dir_W, up to length_m.
  RayHit cast(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& dir_W, double length_m) const;
  // A scan: rays from one origin along unit directions dirs_W, all up to length_m.
  void cast(const Eigen::Vector3d& origin_W, const std::vector<Eigen::Vector3d>& dirs_W,
            double length_m, std::vector<RayHit>& hits) const;

  int shapeCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavsim::sim
