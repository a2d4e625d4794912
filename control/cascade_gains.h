#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "control/disturbance_observer.h"
#include "control/pid.h"

namespace uavsim::control {

// Gains and limits of one loop of the cascade, per axis (x, y, z for position;
// roll, pitch, yaw for attitude and rate).
struct LoopGains {
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();
  Eigen::Vector3d ki = Eigen::Vector3d::Zero();
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();
  // Anti-windup: the integral term (ki * integral) is clamped to +-integral_limit.
  Eigen::Vector3d integral_limit = Eigen::Vector3d::Constant(1e9);
  // The loop's output (PID sum) is clamped to +-output_limit.
  Eigen::Vector3d output_limit = Eigen::Vector3d::Constant(1e9);
  // Cut-off of the first-order filter on the derivative term, Hz.
  double derivative_cutoff_hz = 50.0;
};

// The whole cascade: position -> attitude -> angular rate -> mixer.
// Units: position loop output is an acceleration (m/s^2); attitude loop output is a
// body rate (rad/s); rate loop output is an angular acceleration (rad/s^2), which the
// controller multiplies by the inertia to obtain a moment.
//
// How each loop takes its derivative (see CascadeController): position and attitude
// use measured rates (D = kd (v_ref - v), kd (omega_ff - omega)), so their
// derivative_cutoff_hz is unused; the rate loop differentiates the gyro through the
// filter.
// Which terms of the controller's vehicle model the cascade uses (docs/control.md "The
// model's terms"). cascadePreset() uses all of them; paperPidPreset() none, as the study's PID.
struct ModelTerms {
  // The drag model at the reference's velocity relative to the estimated air, in the thrust,
  // the attitude and the moment (flatness with rotor drag).
  bool drag_feedforward = true;
  // Body rates and angular acceleration from the reference's jerk and snap; without it, only
  // the yaw rate.
  bool rate_feedforward = true;
  // The external force and the air, estimated (DisturbanceObserver), replace most of the
  // position integral: the force is subtracted from the thrust, the air feeds the drag model.
  bool disturbance_observer = true;
  // The position integral keeps within what the tilt and thrust leave beside the disturbance
  // estimate, and holds while the thrust vector is limited; without it, +-integral_limit only.
  bool budget_anti_windup = true;
  DisturbanceObserverParams observer;
};

struct CascadeGains {
  LoopGains position;
  LoopGains attitude;
  LoopGains rate;
  double max_tilt_rad = 0.6;  // limit on the commanded tilt of the thrust vector
  ModelTerms terms;
  // The position loop in a landing's final descent (CascadeController::setFinalDescent), a
  // precision-landing schedule of the preset's gains; none keeps `position` throughout.
  std::optional<LoopGains> final_descent;
};

// The scalar PID gains of one axis (0, 1, 2) of a loop.
PidGains axisGains(const LoopGains& loop, int axis);

// Throws std::invalid_argument naming the offending field (e.g. "attitude.kp[2]")
// unless every gain and limit is finite and >= 0, every cut-off is > 0 and
// 0 < max_tilt_rad < pi/2.
void validate(const CascadeGains& gains);

// Tuned for the f450 at 500 Hz (docs/control.md gives every value and why).
CascadeGains cascadePreset();

// Table 2 of "Obstacle Avoidance Path Control for UAV Drones in Transmission Line
// Inspection" as the position loop (x, y: 1.5 / 0.1 / 0.5; z: 2.0 / 0.2 / 0.7) and the
// yaw angle loop (0.8 / 0.05 / 0.3); everything else as cascadePreset().
CascadeGains paperPidPreset();

// "cascade" or "paper_pid"; throws std::invalid_argument for any other name.
CascadeGains gainsPreset(const std::string& name);

}  // namespace uavsim::control
