#pragma once

#include <Eigen/Core>

#include "control/aero_model.h"
#include "control/thrust_attitude.h"
#include "control/vehicle_config.h"

namespace uavsim::control {

// The rotor thrust vector of a wanted force, with the attitude it sets and the modelled air
// wrench at that attitude.
struct RotorThrust {
  Eigen::Vector3d thrust_W_N = Eigen::Vector3d::Zero();  // t, after the limits
  Eigen::Matrix3d R_WD = Eigen::Matrix3d::Identity();    // attitudeFromThrust(t, heading)
  AeroWrench aero;       // the model's wrench at R_WD, v_air and |t|, axes of D
  bool limited = false;  // limitThrust changed the last iterate
};

// The rotor thrust vector t whose attitude R_WD = attitudeFromThrust(t, heading) makes the
// rotors and the modelled air force together give force_W_N (world ENU, N):
//   t + R_WD F_aero(R_WD^T v_air_W, w(|t|)) = force_W_N,   w(T) = sqrt(T / (4 kf))
// (the flatness of Faessler, Franchi and Scaramuzza, RA-L 2018, with the whole drag model of
// aero_model.h in place of their linear rotor drag). The air force depends on the attitude
// only through the anisotropy of the drag and on |t| through the rotor speed, so the
// fixed-point iteration t <- g(t) = limit(force - R(t) F_aero) contracts (by about 0.3 per
// iterate at 10 m/s); Anderson's acceleration of depth 1 speeds it up. It starts from
// limit(force - aero_guess_W_N) (a controller gives the last step's air force) and stops when
// g moves t by less than 1e-9 of m g, after at most 12 evaluations of g. Every iterate is
// limited as limitThrust does, so the attitude is always defined. With every aerodynamic
// coefficient 0 it is limitThrust(force_W_N) exactly.
RotorThrust solveRotorThrust(const VehicleConfig& vehicle, const Eigen::Vector3d& force_W_N,
                             const Eigen::Vector3d& v_air_W, const Heading& heading,
                             const TiltLimit& tilt, double min_vertical_N, double max_norm_N,
                             const Eigen::Vector3d& aero_guess_W_N = Eigen::Vector3d::Zero());

// Body rates and angular acceleration of a desired attitude, in its own axes D.
struct FlatRates {
  Eigen::Vector3d omega_D = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_D = Eigen::Vector3d::Zero();
};

// The rates of R_WD(t) = attitudeFromThrust(t(t), psi(t)) for a thrust vector t (z > 0) with
// time derivatives thrust_dot_W, thrust_ddot_W and a yaw turning at a constant yaw_rate_radps:
//   z_D' = (I - z z^T) t' / |t|,   omega_x = -y_D . z_D',   omega_y = x_D . z_D',
//   omega_z = (psi' x_C . x_D + omega_y y_C . z_D) / |y_C x z_D|   (Faessler et al., eq. 33),
// and their derivatives for alpha_D (docs/control.md gives the second derivative of z_D).
FlatRates flatRates(const Eigen::Matrix3d& R_WD, const Eigen::Vector3d& thrust_W,
                    const Eigen::Vector3d& thrust_dot_W, const Eigen::Vector3d& thrust_ddot_W,
                    const Heading& heading, double yaw_rate_radps);

}  // namespace uavsim::control
