#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "sim/physics/range_scene.h"
#include "sim/physics/ray_hit.h"

namespace uavsim::sim {

// Rays against the real geometry of a world (the range sensor's beams) with Embree: the fixed
// geometry in RangeScenes shared with other casters (a batch's world, built once), and shapes of
// this caster's own that move (moving obstacles: instances of their RangeScene, moved by setPose
// and seen there by the next cast). A scan is cast in packets of 16 rays (rtcIntersect16); each
// ray gets the nearest hit over all the scenes, its range exact in double precision
// (RangeScene::resolve).
//
// One caster is used by one thread at a time (a cast after setPose rebuilds the moving shapes'
// BVH); the scenes it shares may be cast at from any number of casters at once.
class RayCaster {
 public:
  explicit RayCaster(std::vector<std::shared_ptr<const RangeScene>> scenes = {});
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // A moving shape: `shape` (in its own frame O; boxes, spheres, cylinders or conductors, not
  // meshes) placed at X_WO. Returns its id for setPose. Throws std::invalid_argument for a null
  // or meshed shape.
  int addMoving(std::shared_ptr<const RangeScene> shape, const Eigen::Isometry3d& X_WO);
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
