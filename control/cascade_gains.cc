#include "control/cascade_gains.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/require.h"

namespace uavsim::control {
namespace {

// Gains and limits are >= 0 on every axis; 0 switches the term off (an integral limit of 0: no
// integral, as the cascade's attitude loop has).
void validateLoop(const LoopGains& loop, const std::string& name) {
  for (const auto& [values, field] :
       {std::pair{&loop.kp, ".kp"}, std::pair{&loop.ki, ".ki"}, std::pair{&loop.kd, ".kd"},
        std::pair{&loop.integral_limit, ".integral_limit"},
        std::pair{&loop.output_limit, ".output_limit"}}) {
    for (int i = 0; i < 3; ++i) {
      requireNonNegative((*values)[i], "cascade gains",
                         name + field + "[" + std::to_string(i) + "]");
    }
  }
  requireCutoff_hz(loop.derivative_cutoff_hz, "cascade gains", name + ".derivative_cutoff_hz");
}

// The angular accelerations the rotors can add about roll/pitch and yaw at hover thrust.
Eigen::Vector2d hoverAuthority_radps2(const VehicleConfig& v) {
  const double hover_N = v.hoverThrust_N() / 4.0;
  const double margin_N = std::min(hover_N - v.min_rotor_thrust_N, v.max_rotor_thrust_N - hover_N);
  const double d_m = v.arm_length_m / std::numbers::sqrt2;
  const Eigen::Vector3d& J = v.inertia_diag_kgm2;
  return {4.0 * d_m * margin_N / std::max(J.x(), J.y()), 4.0 * v.km_over_kf_m * margin_N / J.z()};
}

double designLag_s(const VehicleConfig& v) {
  constexpr double kFastestLag_s = 0.02;  // the derivative filter at a quarter of 250 Hz
  return std::max(0.5 * (v.motor_tau_up_s + v.motor_tau_down_s), kFastestLag_s);
}

}  // namespace

GainDesign gainDesign(const VehicleConfig& vehicle) {
  const VehicleConfig f450;
  const Eigen::Vector2d reference = hoverAuthority_radps2(f450);
  const Eigen::Vector2d authority = hoverAuthority_radps2(vehicle);
  return {designLag_s(f450) / designLag_s(vehicle), authority[0] / reference[0],
          authority[1] / reference[1]};
}

PidGains axisGains(const LoopGains& loop, int axis) {
  assert(axis >= 0 && axis < 3);
  return PidGains{loop.kp[axis],           loop.ki[axis],
                  loop.kd[axis],           loop.integral_limit[axis],
                  loop.output_limit[axis], loop.derivative_cutoff_hz};
}

void validate(const CascadeGains& gains) {
  validateLoop(gains.position, "position");
  validateLoop(gains.attitude, "attitude");
  validateLoop(gains.rate, "rate");
  if (gains.final_descent) validateLoop(*gains.final_descent, "final_descent");
  gains.terms.observer.validate();
  // Any tilt short of horizontal leaves the thrust a vertical part; whether it holds the weight is
  // the thrust budget's question, not the limit's. At pi/2, g tan(tilt) is unbounded.
  requireInRange(gains.max_tilt_rad, 0.0, std::numbers::pi / 2.0, "cascade gains", "max_tilt_rad",
                 Ends::kOpen);
}

CascadeGains cascadePreset(const VehicleConfig& vehicle) {
  // docs/control.md explains every value; the tuning was done on the f450 in
  // tests/control/quadrotor_model.h (500 Hz control, 1 kHz physics, motor lag), and
  // gainDesign() carries it to `vehicle` (1 for the f450: every product below is exact).
  const GainDesign design = gainDesign(vehicle);
  const double s = design.time_scale;
  const double outer = std::min(1.0, s);
  const Eigen::Vector3d acceleration_scale{design.roll_pitch_authority, design.roll_pitch_authority,
                                           design.yaw_authority};
  const Eigen::Vector3d rate_scale = acceleration_scale.cwiseSqrt();
  CascadeGains g;
  // Position: critically damped-ish PD (s^2 + 4.5 s + 4.5). Wind and drag are the drag
  // model's and the disturbance observer's, so no integral by default: beside a PD this stiff
  // any ki adds a pole near -ki / kp, whose slow tail (45 s at ki 0.1) is all that a large step
  // leaves of what the integral took up on the way. A scenario's ki keeps within the tilt and
  // thrust budget the observer leaves (budget_anti_windup).
  g.position.kp = {4.5, 4.5, 4.5};
  g.position.ki = {0.0, 0.0, 0.0};
  g.position.kd = {4.5, 4.5, 4.5};
  g.position.integral_limit = {1e9, 1e9, 1e9};
  g.position.output_limit = {6.0, 6.0, 6.0};
  g.position.kp *= outer * outer;
  g.position.kd *= outer;

  // Attitude: proportional, bandwidth about 10 rad/s roll/pitch, 4 rad/s yaw (yaw
  // authority is drag torque, a tenth of the roll/pitch one).
  g.attitude.kp = {10.0, 10.0, 4.0};
  g.attitude.ki = {0.0, 0.0, 0.0};
  g.attitude.kd = {0.0, 0.0, 0.0};
  g.attitude.integral_limit = {0.0, 0.0, 0.0};
  g.attitude.output_limit = {5.0, 5.0, 2.0};
  g.attitude.kp *= outer;
  g.attitude.output_limit = g.attitude.output_limit.cwiseProduct(rate_scale);

  // Rate: fast against the 30-50 ms motor lag; the D term on the filtered gyro adds the
  // damping the lag takes away.
  g.rate.kp = {60.0, 60.0, 12.0};
  g.rate.ki = {2.0, 2.0, 1.0};
  g.rate.kd = {0.8, 0.8, 0.0};
  g.rate.integral_limit = {10.0, 10.0, 2.0};
  g.rate.output_limit = {200.0, 200.0, 10.0};
  g.rate.derivative_cutoff_hz = 30.0;
  g.rate.kp *= s;
  g.rate.ki *= s * s;
  g.rate.derivative_cutoff_hz *= s;
  g.rate.integral_limit = g.rate.integral_limit.cwiseProduct(acceleration_scale);
  g.rate.output_limit = g.rate.output_limit.cwiseProduct(acceleration_scale);

  g.max_tilt_rad = 0.6;

  // A landing's final descent: stiffer, stiffest along z, where thrust acts without the
  // attitude loop in between (docs/control.md "Precision landing").
  LoopGains descent = g.position;
  descent.kp = Eigen::Vector3d{16.0, 16.0, 30.0} * (outer * outer);
  descent.kd = Eigen::Vector3d{8.0, 8.0, 12.0} * outer;
  g.final_descent = descent;
  return g;
}

CascadeGains paperPidPreset(const VehicleConfig& vehicle) {
  CascadeGains g = cascadePreset(vehicle);
  // The study's PID: no model of the vehicle beyond its mass, the integral limit a constant.
  g.terms = ModelTerms{false, false, false, false, {}};
  g.position.integral_limit = {1.0, 1.0, 1.0};
  g.final_descent.reset();
  g.position.kp = {1.5, 1.5, 2.0};
  g.position.ki = {0.1, 0.1, 0.2};
  g.position.kd = {0.5, 0.5, 0.7};
  g.attitude.kp[2] = 0.8;
  g.attitude.ki[2] = 0.05;
  g.attitude.kd[2] = 0.3;
  g.attitude.integral_limit[2] = 0.5;  // the cascade has no attitude integral; give it room
  return g;
}

CascadeGains gainsPreset(const std::string& name, const VehicleConfig& vehicle) {
  if (name == "cascade") return cascadePreset(vehicle);
  if (name == "paper_pid") return paperPidPreset(vehicle);
  throw std::invalid_argument("unknown controller preset '" + name +
                              "' (expected: cascade, paper_pid)");
}

}  // namespace uavsim::control
