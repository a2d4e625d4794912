#include "sim/sensors/camera_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace uavsim::sim {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}  // namespace

double CameraParams::focal_px() const {
  return 0.5 * width_px / std::tan(0.5 * hfov_deg * kDegToRad);
}

double CameraParams::vfovHalfTan() const { return 0.5 * height_px / focal_px(); }

Eigen::Matrix3d opticalFromAxes() {
  Eigen::Matrix3d R_MC;                     // columns: C's axes in M
  R_MC.col(0) = -Eigen::Vector3d::UnitY();  // image right = camera's right
  R_MC.col(1) = -Eigen::Vector3d::UnitZ();  // image down
  R_MC.col(2) = Eigen::Vector3d::UnitX();   // optical axis forward
  return R_MC;
}

PointView viewPoint(const CameraParams& camera, const CameraFrame& frame, const SurfacePoint& s) {
  PointView view;
  const Eigen::Matrix3d R_CW = frame.X_WC.linear().transpose();
  const Eigen::Vector3d r_W = s.p_W - frame.X_WC.translation();
  const Eigen::Vector3d p_C = R_CW * r_W;
  const double f = camera.focal_px();
  if (p_C.z() <= 0.0) return view;
  const double x = p_C.x() / p_C.z(), y = p_C.y() / p_C.z();
  if (std::abs(x) > 0.5 * camera.width_px / f || std::abs(y) > 0.5 * camera.height_px / f) {
    return view;
  }
  view.in_frustum = true;
  view.range_m = p_C.norm();
  const Eigen::Vector3d ray_C = p_C / view.range_m;
  Eigen::Vector3d n_C = R_CW * s.dir_W;
  if (s.wire_radius_m > 0.0) {
    // A conductor's normal towards the camera: -ray without its part along the axis.
    const Eigen::Vector3d across = -ray_C + ray_C.dot(n_C) * n_C;
    n_C = across.norm() > 1e-12 ? Eigen::Vector3d(across.normalized()) : Eigen::Vector3d(-ray_C);
  }
  const double cos_incidence = std::abs(n_C.dot(ray_C));
  view.incidence_deg = std::acos(std::min(1.0, cos_incidence)) / kDegToRad;
  // The surface point under image point m = (x, y, 1) is P = m (n.p) / (n.m); one pixel moves m
  // by e_i / f, so dP/du_i = (e_i (n.m) - m (n.e_i)) (n.p) / (f (n.m)^2).
  const Eigen::Vector3d m(x, y, 1.0);
  const double nm = n_C.dot(m), np = n_C.dot(p_C);
  if (std::abs(nm) < 1e-12) {
    view.gsd_m = std::numeric_limits<double>::infinity();  // seen edge-on
  } else {
    Eigen::Matrix<double, 3, 2> J;
    for (int i = 0; i < 2; ++i) {
      J.col(i) = (Eigen::Vector3d::Unit(i) * nm - m * n_C(i)) * (np / (f * nm * nm));
    }
    const Eigen::Matrix2d JtJ = J.transpose() * J;
    const double half_trace = 0.5 * JtJ.trace();
    const double det = JtJ.determinant();
    view.gsd_m = std::sqrt(half_trace + std::sqrt(std::max(0.0, half_trace * half_trace - det)));
  }
  // The point's velocity in C (it is still, the camera moves): -R_CW (v + omega x r); its image
  // point's velocity f (pdot_xy z - p_xy zdot) / z^2.
  const Eigen::Vector3d pdot_C = -R_CW * (frame.v_W + frame.omega_W.cross(r_W));
  const double z = p_C.z();
  const Eigen::Vector2d image_speed =
      f * (pdot_C.head<2>() * z - p_C.head<2>() * pdot_C.z()) / (z * z);
  view.blur_px = image_speed.norm() * camera.exposure_s;
  return view;
}

Eigen::Vector2d footprint_m(const CameraParams& camera, double distance_m) {
  return Eigen::Vector2d(camera.width_px, camera.height_px) * distance_m / camera.focal_px();
}

}  // namespace uavsim::sim
