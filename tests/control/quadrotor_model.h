#pragma once

// A small rigid-body quadcopter with first-order motors, for closed-loop tests of the
// controller without the simulator. It computes forces and torques from the rotor
// geometry itself (not from control/mixer.h), so a sign error in the mixer shows up.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include "control/cascade_controller.h"
#include "control/reference_point.h"
#include "control/vehicle_state.h"

namespace uavsim::control::test {

// The f450 of sim/vehicle_params.h.
struct QuadParams {
  double mass_kg = 2.5;
  Eigen::Vector3d inertia_diag_kgm2{0.0152, 0.0152, 0.0270};
  double gravity_mps2 = 9.80665;
  double arm_length_m = 0.225;
  double kf = 1.25e-5;  // N / (rad/s)^2
  double km = 2.0e-7;   // N m / (rad/s)^2
  double tau_up_s = 0.03;
  double tau_down_s = 0.05;
  double min_rotor_thrust_N = 0.0;
  double max_rotor_thrust_N = 15.0;
  // Quadratic body drag F_B = -c .* v_air_B |v_air| (as the simulator's), N/(m/s)^2, body
  // axes; zero leaves the controller no help.
  Eigen::Vector3d drag_N_per_mps2 = Eigen::Vector3d::Zero();
  // Rotor aerodynamics per rotor at its hub (sim/physics/rotor_aero.h); 0 by default.
  double rotor_drag = 0.0;
  double induced_inflow = 0.0;
  double translational_lift = 0.0;
  double flapping = 0.0;
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();  // steady

  // The f450's rotor aerodynamics (docs/vehicle.md) and body drag.
  QuadParams withF450Aero() const {
    QuadParams q = *this;
    q.drag_N_per_mps2 = {0.10, 0.10, 0.15};
    q.rotor_drag = 2.44e-4;
    q.induced_inflow = 4.75e-4;
    q.translational_lift = 5.47e-3;
    q.flapping = 7.3e-6;
    return q;
  }

  VehicleConfig controlConfig() const {
    VehicleConfig c;
    c.mass_kg = mass_kg;
    c.inertia_diag_kgm2 = inertia_diag_kgm2;
    c.gravity_mps2 = gravity_mps2;
    c.arm_length_m = arm_length_m;
    c.km_over_kf_m = km / kf;
    c.min_rotor_thrust_N = min_rotor_thrust_N;
    c.max_rotor_thrust_N = max_rotor_thrust_N;
    c.kf_N_per_radps2 = kf;
    c.body_drag_N_per_mps2 = drag_N_per_mps2;
    c.rotor_drag_kg_per_rad = rotor_drag;
    c.induced_inflow_kg_per_rad = induced_inflow;
    c.translational_lift_kg_per_m = translational_lift;
    c.flapping_kgm_per_rad = flapping;
    c.motor_tau_up_s = tau_up_s;
    c.motor_tau_down_s = tau_down_s;
    return c;
  }
};

class QuadrotorModel {
 public:
  explicit QuadrotorModel(const QuadParams& params) : params_(params) {}

  // Puts the vehicle at `state` with every rotor at hover speed.
  void reset(const VehicleState& state) {
    state_ = state;
    state_.f_B = state.q_WB.conjugate() * Eigen::Vector3d(0.0, 0.0, params_.gravity_mps2);
    rotor_speed_radps_.fill(std::sqrt(params_.mass_kg * params_.gravity_mps2 / 4.0 / params_.kf));
  }

  // Semi-implicit Euler step of dt_s with the commanded rotor thrusts held.
  void step(const Eigen::Vector4d& thrust_cmd_N, double dt_s) {
    const QuadParams& q = params_;
    Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque_B = Eigen::Vector3d::Zero();
    const Eigen::Matrix3d R_WB = state_.q_WB.toRotationMatrix();
    const Eigen::Vector3d v_B = R_WB.transpose() * (state_.v_W - q.wind_W);
    for (int k = 0; k < 4; ++k) {
      const double cmd_N = std::clamp(thrust_cmd_N[k], q.min_rotor_thrust_N, q.max_rotor_thrust_N);
      const double w_cmd = std::sqrt(cmd_N / q.kf);
      double& w = rotor_speed_radps_[k];
      const double tau_s = w_cmd > w ? q.tau_up_s : q.tau_down_s;
      w += (w_cmd - w) * (1.0 - std::exp(-dt_s / tau_s));
      const double thrust_N = q.kf * w * w;
      const double azimuth = std::numbers::pi / 4.0 + k * std::numbers::pi / 2.0;
      const Eigen::Vector3d r_B(q.arm_length_m * std::cos(azimuth),
                                q.arm_length_m * std::sin(azimuth), 0.0);
      const Eigen::Vector3d f_B(0.0, 0.0, thrust_N);
      const double spin = (k % 2 == 0) ? 1.0 : -1.0;  // +1 counter-clockwise from above
      force_B += f_B;
      torque_B += r_B.cross(f_B) + Eigen::Vector3d(0.0, 0.0, -spin * q.km * w * w);
      // Each hub in its own air: H-force, inflow and lift at the hub, flapping about it.
      const Eigen::Vector3d v = v_B + state_.omega_B.cross(r_B);
      const Eigen::Vector3d aero_B(
          -q.rotor_drag * w * v.x(), -q.rotor_drag * w * v.y(),
          -q.induced_inflow * w * v.z() + q.translational_lift * (v.x() * v.x() + v.y() * v.y()));
      force_B += aero_B;
      torque_B += r_B.cross(aero_B) + q.flapping * w * Eigen::Vector3d(v.y(), -v.x(), 0.0);
    }
    const Eigen::Vector3d drag_B = -q.drag_N_per_mps2.cwiseProduct(v_B) * v_B.norm();
    const Eigen::Vector3d a_W =
        (R_WB * (force_B + drag_B)) / q.mass_kg - Eigen::Vector3d(0.0, 0.0, q.gravity_mps2);
    // What an accelerometer reads over the step, as the simulator's truth estimate gives it.
    state_.f_B = (force_B + drag_B) / q.mass_kg;
    state_.v_W += a_W * dt_s;
    state_.p_W += state_.v_W * dt_s;
    const Eigen::Vector3d& J = q.inertia_diag_kgm2;
    const Eigen::Vector3d& w = state_.omega_B;
    const Eigen::Vector3d alpha_B = (torque_B - w.cross(J.cwiseProduct(w))).cwiseQuotient(J);
    state_.omega_B += alpha_B * dt_s;
    const Eigen::Vector3d rotation = state_.omega_B * dt_s;
    const double angle = rotation.norm();
    if (angle > 0.0) {
      state_.q_WB = (state_.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation / angle)))
                        .normalized();
    }
  }

  const VehicleState& state() const { return state_; }
  const QuadParams& params() const { return params_; }

 private:
  QuadParams params_;
  VehicleState state_;
  std::array<double, 4> rotor_speed_radps_{};
};

// Flies `controller` on `model` for duration_s: physics at 1 kHz, control at 500 Hz
// with the rotor commands held in between, as in the simulator. `observe` sees the
// time and state at the end of every control period, and that period's commands.
inline void fly(
    CascadeController& controller, QuadrotorModel& model,
    const std::function<ReferencePoint(double)>& reference, double duration_s,
    const std::function<void(double, const VehicleState&, const ControlOutput&)>& observe) {
  constexpr double kPhysicsDt = 0.001;
  constexpr int kPhysicsPerControl = 2;
  const int steps = static_cast<int>(std::lround(duration_s / (kPhysicsDt * kPhysicsPerControl)));
  for (int i = 0; i < steps; ++i) {
    const double t = i * kPhysicsDt * kPhysicsPerControl;
    const ReferencePoint ref = reference(t);
    const ControlOutput out =
        controller.update(model.state(), ref, kPhysicsDt * kPhysicsPerControl);
    for (int j = 0; j < kPhysicsPerControl; ++j) model.step(out.rotor_thrust_N, kPhysicsDt);
    observe(t + kPhysicsDt * kPhysicsPerControl, model.state(), out);
  }
}

}  // namespace uavsim::control::test
