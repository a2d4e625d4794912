#pragma once

namespace uavsim::sim {

struct GpsParams {
  // The EKF fuses a fix at most this late (control::EkfEstimator::kMaxLatency_s keeps as much
  // of its past).
  static constexpr double kMaxLatency_s = 1.0;

  double sigma_m = 0.0;
  double rate_hz = 10.0;
  double latency_s = 0.0;  // in [0, kMaxLatency_s]
  double bias_walk_m_per_sqrt_s = 0.0;
  // Noise growing with range (a camera's depth to the ground): the fix's sigma is
  // sigma_m + sigma_per_m * max(z, 0).
  double sigma_per_m = 0.0;
  // Dropouts: a fix outside an outage starts one with this probability; the outage lasts a
  // geometric number of fixes with mean dropout_mean_fixes (>= 1), that fix included, none of
  // them delivered.
  double dropout_probability = 0.0;
  double dropout_mean_fixes = 1.0;

  // Throws InvalidValue (core/require.h) naming the field unless rate_hz > 0, sigma_m,
  // bias_walk_m_per_sqrt_s and sigma_per_m >= 0, latency_s in [0, kMaxLatency_s],
  // dropout_probability in [0, 1) (at 1 no fix would arrive: no sensor) and dropout_mean_fixes
  // >= 1, all finite (gps_sensor.cc).
  void validate() const;
};

// The position fixes of a camera-based pipeline (a downward camera's pose from the ground's
// features; docs/sensing.md "Visual feedback"): 25 Hz, 80 ms from exposure to estimate,
// 2 cm + 1 cm per metre of height, and outages (a fix starts one with probability 0.05,
// 4 frames long on average, itself included: 17 % of the frames are lost). No drift: the
// features are mapped.
inline GpsParams visualPositionFix() {
  GpsParams p;
  p.rate_hz = 25.0;
  p.latency_s = 0.08;
  p.sigma_m = 0.02;
  p.sigma_per_m = 0.01;
  p.dropout_probability = 0.05;
  p.dropout_mean_fixes = 4.0;
  return p;
}

}  // namespace uavsim::sim
