#pragma once

#include <Eigen/Core>
#include <functional>

namespace uavsim::control {

struct ReactiveParams {
  double safety_radius_m = 2.0;  // surface to surface
  double horizon_s = 2.0;        // how far ahead closest approaches are predicted
  double max_offset_m = 4.0;     // of the summed desired offset
  double max_speed_mps = 4.0;    // of the applied offset
  double max_accel_mps2 = 6.0;   // of the applied offset
  double vehicle_radius_m = 0.36;
  // false: dodge in the horizontal plane only, keeping the altitude the global path chose
  // (between conductors, above a roof). A horizontal dodge has to fight the relative
  // motion of a crossing obstacle; one across both motions does not.
  bool vertical_dodge = true;
  // Optional: the clearance (m, surface to surface) of the vehicle at a point to the static
  // world, which the layer does not otherwise see. With it, a new dodge takes, of the
  // directions across the relative motion, the one that stays clearest of it.
  std::function<double(const Eigen::Vector3d& p_W)> static_clearance;

  // Throws InvalidValue naming the field unless the radii are finite and >= 0 (a safety radius
  // of 0 dodges contact only) and the horizon, offset, speed and acceleration > 0: a horizon of
  // 0 sees only obstacles already past their closest approach and an offset of 0 never dodges
  // (controller.reactive: false is the layer off).
  void validate() const;
};

}  // namespace uavsim::control
