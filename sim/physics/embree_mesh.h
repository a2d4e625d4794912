#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

struct RTCSceneTy;

namespace uavsim::sim {

// A triangle mesh as the range sensor casts rays at it: an Embree scene of its triangles in its
// own frame O (single precision, its BVH the cost of building), which RangeScenes instance, and
// the vertices in double precision, from which the range of a hit is computed exactly. Immutable
// once built, so one serves any number of scenes in any number of threads.
class EmbreeMesh {
 public:
  // Throws std::invalid_argument, the message starting with `owner`, for a mesh without
  // triangles, a non-finite vertex or a triangle index outside the vertices.
  EmbreeMesh(const std::vector<Eigen::Vector3d>& vertices_O,
             const std::vector<Eigen::Vector3i>& triangles, const std::string& owner);
  ~EmbreeMesh();
  EmbreeMesh(const EmbreeMesh&) = delete;
  EmbreeMesh& operator=(const EmbreeMesh&) = delete;

  int triangleCount() const { return static_cast<int>(triangles_.size()); }
  // The mesh as given, for scenes that place its triangles themselves.
  const std::vector<Eigen::Vector3d>& vertices_O() const { return vertices_O_; }
  const std::vector<Eigen::Vector3i>& triangles() const { return triangles_; }
  // The range along the ray o_O + t d_O (frame O, d_O unit) to the plane of triangle `index`,
  // in double precision; NaN when the ray runs parallel to it.
  double planeRange(int index, const Eigen::Vector3d& o_O, const Eigen::Vector3d& d_O) const;

  // Private to sim/physics: the committed Embree scene.
  RTCSceneTy* scene() const { return scene_; }

 private:
  std::shared_ptr<void> device_;  // keeps the device alive while the scene is
  RTCSceneTy* scene_ = nullptr;
  std::vector<Eigen::Vector3d> vertices_O_;
  std::vector<Eigen::Vector3i> triangles_;
};

}  // namespace uavsim::sim
