#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "sim/base/normal_stream.h"

namespace uavsim::sim {

// Dryden turbulence (MIL-F-8785C, MIL-HDBK-1797 low-altitude model) as three shaping
// filters driven by white noise, in wind axes: u along the mean wind, v across it, w up.
//   Phi_u(w) = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u w / V)^2)
//   Phi_v(w) = sigma_v^2 (L_v / (pi V)) (1 + 3 (L_v w / V)^2) / (1 + (L_v w / V)^2)^2
// and Phi_w like Phi_v with L_w, one-sided in w (rad/s), so each integrates to sigma^2.
// V is the speed at which the frozen turbulence field passes the vehicle: here the mean
// wind speed (at least 1 m/s). u is an Ornstein-Uhlenbeck process, discretised exactly;
// v and w are second-order filters (1 + sqrt3 T s)/(1 + T s)^2, T = L/V, stepped by
// semi-implicit Euler-Maruyama (the step is far below T, which is seconds).
class DrydenTurbulence {
 public:
  struct Intensity {
    Eigen::Vector3d sigma_mps;  // u, v, w
    Eigen::Vector3d length_m;   // L_u, L_v, L_w
  };

  // MIL-HDBK-1797 low altitude: sigma_w = 0.1 W20 (W20 the wind at 20 ft: 15, 30, 45 kt
  // for light, moderate, severe), sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4,
  // L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2, with h in feet, valid from 10 to
  // 1000 ft: the height is clamped to that range.
  static Intensity lowAltitude(double w20_mps, double height_m);
  static constexpr double kW20Light_mps = 15.0 * 0.514444;
  static constexpr double kW20Moderate_mps = 30.0 * 0.514444;
  static constexpr double kW20Severe_mps = 45.0 * 0.514444;

  // Throws std::invalid_argument for a non-positive dt, V, sigma or length.
  DrydenTurbulence(const Intensity& intensity, double mean_speed_mps, double dt_s,
                   std::uint64_t seed);

  // Changes sigmas and lengths (the vehicle's height changed), keeping the filter state.
  void setIntensity(const Intensity& intensity);

  // Advances one step and returns the gust velocity (u, v, w), m/s.
  const Eigen::Vector3d& step();
  const Eigen::Vector3d& velocity_mps() const { return velocity_; }
  const Intensity& intensity() const { return intensity_; }
  double passingSpeed_mps() const { return speed_mps_; }

  // The one-sided power spectral density of component `axis` at w rad/s.
  double psd(int axis, double omega_radps) const;

 private:
  Intensity intensity_;
  double speed_mps_;
  double dt_s_;
  NormalStream noise_;
  double u_decay_;  // exp(-dt / T_u)
  double u_kick_;   // sigma_u sqrt(1 - decay^2)
  Eigen::Vector2d v_state_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d w_state_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace uavsim::sim
