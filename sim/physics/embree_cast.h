#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace uavsim::sim {

// What the user geometry of a RangeScene needs of a cast besides Embree's single-precision ray:
// the ray in double precision (a ray's id is its index in dirs_W), so that its exact test sees the
// very ray the caller cast. Private to sim/physics (range_scene.cc, ray_caster.cc).
struct CastContext {
  RTCIntersectContext rtc;  // first: Embree hands &rtc back to the callbacks
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  const Eigen::Vector3d* dirs_W = nullptr;
  double length_m = 0.0;
  // Per ray: the range of the last hit a user geometry accepted (the nearest so far).
  double* user_range_m = nullptr;
  // When the scene queried holds instances with user geometry (RayCaster's moving shapes): the
  // pose X_OW of each, indexed by instance id; null otherwise.
  const Eigen::Isometry3d* X_OW_of_instance = nullptr;

  // Ray `id` in the frame of the geometry being tested.
  void rayOf(unsigned id, Eigen::Vector3d& o, Eigen::Vector3d& d) const {
    const unsigned instance = rtc.instID[0];
    if (X_OW_of_instance == nullptr || instance == RTC_INVALID_GEOMETRY_ID) {
      o = origin_W;
      d = dirs_W[id];
      return;
    }
    const Eigen::Isometry3d& X = X_OW_of_instance[instance];
    o = X * origin_W;
    d = X.linear() * dirs_W[id];
  }
};

}  // namespace uavsim::sim
