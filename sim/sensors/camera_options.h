#pragma once

#include <Eigen/Core>

namespace uavsim::sim {

// A pinhole camera payload (vehicle.payload.camera, docs/inspection.md). The default is a 20 MP
// inspection zoom camera on a 3-axis gimbal, after the zoom camera of DJI's Zenmuse H20: 5184 x
// 3888 pixels on a 1/1.7-inch sensor, its 6.83-119.94 mm lens (31.7-556.2 mm equivalent: the
// maker's figures) at 2x, 13.66 mm. The sensor is 7.458 mm wide (the 35 mm frame's diagonal over
// the crop factor 31.7 / 6.83, at 4:3), so hfov = 2 atan(7.458 / (2 13.66)) = 30.54 deg: 3 mm GSD
// out to 28.5 m, the far phase of a line passed at 5 to 10 m. The rate, exposure and gimbal are
// chosen.
enum class CameraMount { kGimbal, kFixed };
// kMission: kConductors on an inspect_line mission, kNearestUnseen on inspect_tower, else
// kNearestTarget (docs/inspection.md). kNearestUnseen: the nearest target sample no frame has seen
// yet (the nearest when all were), so that a pattern flown past a target turns the camera to what
// is still missing.
enum class GimbalPointing { kMission, kConductors, kNearestTarget, kAlongTrack, kNearestUnseen };

struct GimbalParams {
  // The optical axis' pitch in the world, stabilised: positive tilts it down (z-y-x about the
  // camera's left axis, as rpy_deg and the range sensor's mount); 90 looks straight down.
  Eigen::Vector2d pitch_limits_deg{-30.0, 90.0};
  double rate_limit_dps = 90.0;  // of yaw and pitch each
  GimbalPointing point_at = GimbalPointing::kMission;
};

struct CameraParams {
  int width_px = 5184;
  int height_px = 3888;
  double hfov_deg = 30.54;
  double rate_hz = 2.0;         // frames per second
  double exposure_s = 0.00025;  // of one frame (1/4000 s): what motion blur integrates over
  CameraMount mount = CameraMount::kGimbal;
  // The camera's axes (x along the optical axis, y left, z up) in the body frame, z-y-x: a fixed
  // mount's orientation; a gimbal starts there and its pitch holds there under along_track.
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
  GimbalParams gimbal;

  // The focal length in pixels: (W / 2) / tan(hfov / 2).
  double focal_px() const;
  double vfovHalfTan() const;  // tan of half the vertical field of view, (H / 2) / focal_px
};

// When a frame's view of a point counts (scenario `inspection`; the defaults are chosen): its
// GSD resolves a broken strand or a cracked insulator's edge, and it is not seen too obliquely
// or smeared.
struct InspectionCriteria {
  double gsd_mm = 3.0;
  double max_incidence_deg = 60.0;
  double max_blur_px = 1.0;
};

}  // namespace uavsim::sim
