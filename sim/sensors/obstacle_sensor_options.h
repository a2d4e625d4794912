#pragma once

namespace uavsim::sim {

// A range-limited obstacle sensor (a stand-in for radar or a depth camera's tracker): each
// dynamic obstacle within range_m of the vehicle is reported at rate_hz, its position
// relative to the vehicle with noise sigma_m on each axis.
struct ObstacleSensorParams {
  double range_m = 15.0;
  double sigma_m = 0.05;
  double rate_hz = 20.0;

  // Throws InvalidValue (core/require.h) naming the field unless range_m and rate_hz > 0 (a
  // range of 0 sees nothing) and sigma_m >= 0, all finite (obstacle_sensor.cc).
  void validate() const;
};

}  // namespace uavsim::sim
