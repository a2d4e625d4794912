#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

class btBvhTriangleMeshShape;

namespace uavsim::sim {

// A triangle mesh as Bullet collides with it and casts rays at it: Bullet's copy of the
// vertices (metres, frame O) and triangles, and its quantized BVH, which costs most of the
// building. Immutable once built, so one serves any number of PhysicsWorlds and RayCasters,
// in any number of threads (Bullet only reads a static mesh shape).
class BulletMesh {
 public:
  // Throws std::invalid_argument, the message starting with `owner`, for a mesh without
  // triangles, a non-finite vertex or a triangle index outside the vertices.
  BulletMesh(const std::vector<Eigen::Vector3d>& vertices_O,
             const std::vector<Eigen::Vector3i>& triangles, const std::string& owner);
  ~BulletMesh();
  BulletMesh(const BulletMesh&) = delete;
  BulletMesh& operator=(const BulletMesh&) = delete;

  // Bullet takes shapes by non-const pointer; it does not modify this one.
  btBvhTriangleMeshShape* shape() const;
  int triangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavsim::sim
