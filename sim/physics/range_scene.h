#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <vector>

#include "sim/physics/embree_mesh.h"
#include "sim/physics/ray_hit.h"

struct RTCSceneTy;

namespace uavsim::sim {

// How a range sensor's beam sees a thin conductor (beamWireRange): its full divergence angle
// and the share of its footprint a conductor must cover to return it. The defaults, no
// divergence, see a conductor with the beam's axis alone.
struct WireModel {
  double divergence_rad = 0.0;
  double min_return_fraction = 1.0;
  bool operator==(const WireModel&) const = default;
};

// Fixed geometry that rays are cast at with Embree (RayCaster): built once (RangeSceneBuilder)
// and immutable after, so one scene serves every flight of a batch and every thread at once.
// Embree finds the nearest surface along each ray in single precision; the range reported is
// then computed again in double precision from the exact shape that was hit:
// - boxes are triangles (12 each), their range the exact box's;
// - spheres, cylinders and conductors are Embree user geometry tested exactly (ray_shapes.h);
//   conductors with the beam model of the scene's WireModel;
// - meshes are triangles (or instances of their shared EmbreeMesh), their range that of the hit
//   triangle's plane.
class RangeScene {
 public:
  ~RangeScene();
  RangeScene(const RangeScene&) = delete;
  RangeScene& operator=(const RangeScene&) = delete;

  const WireModel& wireModel() const;
  int shapeCount() const;
  bool hasMeshes() const;

  // Private to sim/physics (RayCaster): the committed Embree scene, and the hit Embree reported
  // (geometry, primitive and instance ids, single-precision range t_embree_m) resolved to the
  // exact range along the ray o + t d (scene frame, d unit, up to length_m; +inf beyond) and the
  // shape's tag. user_range_m: what the shape's user geometry computed for this ray, if it is one.
  RTCSceneTy* scene() const;
  RayHit resolve(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double length_m,
                 unsigned geom_id, unsigned prim_id, unsigned inst_id, double t_embree_m,
                 double user_range_m) const;

  struct Impl;

 private:
  friend class RangeSceneBuilder;
  explicit RangeScene(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The shapes of a RangeScene, in the pose X_WO of their frame O (box and cylinder centred on O,
// the cylinder's axis z_O, as PhysicsWorld's). `tag` is reported with the hits. All throw
// std::invalid_argument for non-positive sizes or a non-finite pose.
class RangeSceneBuilder {
 public:
  // Meshes go into the scene as triangles of its own until it holds max_flat_triangles, then as
  // instances of their EmbreeMesh (a ray through an instance costs more; the instances share the
  // mesh's BVH).
  static constexpr std::size_t kMaxFlatTriangles = std::size_t{1} << 20;
  explicit RangeSceneBuilder(const WireModel& wires = {},
                             std::size_t max_flat_triangles = kMaxFlatTriangles);
  ~RangeSceneBuilder();
  RangeSceneBuilder(const RangeSceneBuilder&) = delete;
  RangeSceneBuilder& operator=(const RangeSceneBuilder&) = delete;

  void addBox(const Eigen::Vector3d& size_m, const Eigen::Isometry3d& X_WO, int tag);
  void addSphere(double radius_m, const Eigen::Isometry3d& X_WO, int tag);
  void addCylinder(double radius_m, double height_m, const Eigen::Isometry3d& X_WO, int tag);
  // A mesh shared with its other users (one BVH however often it is placed).
  void addTriangleMesh(std::shared_ptr<const EmbreeMesh> mesh, const Eigen::Isometry3d& X_WO,
                       int tag);
  void addTriangleMesh(const std::vector<Eigen::Vector3d>& vertices_O,
                       const std::vector<Eigen::Vector3i>& triangles, const Eigen::Isometry3d& X_WO,
                       int tag);
  // A straight piece of conductor, the capsule from a_W to b_W, seen with the wire model.
  void addWire(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double radius_m, int tag);

  // Builds the scene's BVH; the builder is empty afterwards. Throws std::runtime_error when
  // Embree fails (out of memory).
  std::shared_ptr<const RangeScene> build();

 private:
  std::unique_ptr<RangeScene::Impl> impl_;
};

}  // namespace uavsim::sim
