#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/sensors/camera_options.h"

namespace uavsim::sim {

// What one frame of the camera (its options: camera_options.h) sees of a point of a target.

// A point of a target's surface: on a face with its normal, or on a conductor's axis with the
// axis' direction (its normal is the axis' perpendicular towards the camera).
struct SurfacePoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d dir_W = Eigen::Vector3d::UnitZ();  // face: unit normal; conductor: unit axis
  double wire_radius_m = 0.0;                        // > 0: a conductor of this radius
};

// The camera at one frame: its pose (frame C: x right, y down, z along the optical axis) and
// its motion over the exposure, in the world frame.
struct CameraFrame {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();      // velocity of the camera's centre
  Eigen::Vector3d omega_W = Eigen::Vector3d::Zero();  // angular velocity of C
};

// The optical frame C from the camera's axes M (x forward, y left, z up): R_MC.
Eigen::Matrix3d opticalFromAxes();

// How one frame sees one point, before occlusion (the caller's ray cast).
struct PointView {
  bool in_frustum = false;  // in front of the camera and inside the image
  double range_m = 0.0;
  double incidence_deg = 0.0;  // between the ray and the surface's normal (either side)
  // The larger side of one pixel's footprint on the surface (the larger singular value of the
  // image-to-surface Jacobian over one pixel): range / focal_px on a surface facing the camera,
  // range / (focal_px cos incidence) on the optical axis.
  double gsd_m = 0.0;
  double blur_px = 0.0;  // the point's image speed x exposure
};
PointView viewPoint(const CameraParams& camera, const CameraFrame& frame, const SurfacePoint& s);

// Whether `view` (in the frustum and unoccluded) meets the criteria but for its blur.
inline bool resolves(const PointView& view, const InspectionCriteria& c) {
  return view.gsd_m * 1000.0 <= c.gsd_mm && view.incidence_deg <= c.max_incidence_deg;
}

// The footprint of the image on a plane facing the camera at distance d: [W, H] x d / focal_px.
Eigen::Vector2d footprint_m(const CameraParams& camera, double distance_m);

}  // namespace uavsim::sim
