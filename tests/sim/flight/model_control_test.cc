// The controller's model terms on the simulator's own vehicle: the Bullet rigid body with
// motor lags, rotor aerodynamics and rotor inertia (docs/vehicle.md), physics at 1 kHz and the
// cascade at 500 Hz, the true state fed back.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <optional>
#include <vector>

#include "control/cascade_controller.h"
#include "control/cascade_gains.h"
#include "control/indi_controller.h"
#include "control/mpc_controller.h"
#include "sim/flight/control_stage.h"
#include "sim/physics/motor_model.h"
#include "sim/physics/physics_world.h"
#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {
namespace {

constexpr double kPhysicsDt = 0.001;
constexpr int kPhysicsPerControl = 2;

struct Hold {
  double final_error_m;     // at the end
  double max_late_error_m;  // over the last second
};

// Holds a point at 20 m, far above any ground, in a steady wind for duration_s.
Hold holdInWind(control::CascadeController& controller, const VehicleParams& truth,
                const Eigen::Vector3d& wind_W, double duration_s) {
  const Eigen::Vector3d p_ref(0.0, 0.0, 20.0);
  RigidState x0;
  x0.p_W = p_ref;
  PhysicsWorld world(truth, std::nullopt, x0, kPhysicsDt);
  MotorModel motors(truth, kPhysicsDt);
  motors.reset(motors.hoverSpeed_radps());
  control::ReferencePoint ref;
  ref.p_W = p_ref;
  ref.yaw_rad = 0.4;
  Hold h{0.0, 0.0};
  const int steps = static_cast<int>(std::lround(duration_s / (kPhysicsDt * kPhysicsPerControl)));
  for (int i = 0; i < steps; ++i) {
    const RigidState x = world.state();
    const control::ControlOutput u =
        controller.update({x.p_W, x.v_W, x.q_WB, x.omega_B}, ref, kPhysicsDt * kPhysicsPerControl);
    for (int j = 0; j < kPhysicsPerControl; ++j) {
      motors.step(u.rotor_thrust_N);
      world.step(motors.speed_radps(), motors.acceleration_radps2(), wind_W);
    }
    const double error = (world.state().p_W - p_ref).norm();
    if ((steps - i) * kPhysicsDt * kPhysicsPerControl <= 1.0) {
      h.max_late_error_m = std::max(h.max_late_error_m, error);
    }
    h.final_error_m = error;
  }
  return h;
}

Eigen::Vector3d windOf(double speed_mps) {
  return speed_mps * Eigen::Vector3d(std::cos(0.5), std::sin(0.5), 0.0);
}

// Feedforward alone: no position integral, no disturbance estimate, the wind told; the model is
// the truth's (controlConfig). Only P and D act, on what the model leaves.
control::CascadeGains feedforwardOnly() {
  control::CascadeGains g = control::cascadePreset();
  g.max_tilt_rad = 0.8;  // 10 m/s of wind needs 37 degrees (docs/vehicle.md), more than 0.6 rad
  g.position.ki.setZero();
  g.terms.disturbance_observer = false;
  return g;
}

TEST(ModelControlTest, DragFeedforwardAloneHoldsPositionInSteadyWind) {
  const VehicleParams truth = vehiclePreset("f450");
  for (const double speed : {1.0, 2.0, 5.0, 10.0}) {
    control::CascadeController controller(feedforwardOnly(), controlConfig(truth));
    controller.setKnownWind_W(windOf(speed));
    const Hold h = holdInWind(controller, truth, windOf(speed), 12.0);
    EXPECT_LT(h.max_late_error_m, 1e-3) << speed << " m/s";
  }
}

TEST(ModelControlTest, WithoutTheFeedforwardTheSameLoopsAreBlownOff) {
  const VehicleParams truth = vehiclePreset("f450");
  control::CascadeGains g = feedforwardOnly();
  g.terms.drag_feedforward = false;
  control::CascadeController controller(g, controlConfig(truth));
  const Hold h = holdInWind(controller, truth, windOf(5.0), 12.0);
  // 5 m/s of wind: 5.9 N of air force (docs/vehicle.md) against kp m = 11.25 N/m.
  EXPECT_GT(h.final_error_m, 0.3);
}

TEST(ModelControlTest, DisturbanceEstimateAbsorbsA30PercentDragError) {
  const VehicleParams truth = vehiclePreset("f450");
  control::VehicleConfig model = controlConfig(truth);
  model.body_drag_N_per_mps2 *= 0.7;
  model.rotor_drag_kg_per_rad *= 0.7;
  model.induced_inflow_kg_per_rad *= 0.7;
  model.translational_lift_kg_per_m *= 0.7;
  model.flapping_kgm_per_rad *= 0.7;
  control::CascadeGains g = control::cascadePreset();
  g.max_tilt_rad = 0.8;
  g.position.ki.setZero();  // the observer alone
  for (const double speed : {2.0, 5.0, 10.0}) {
    control::CascadeController controller(g, model);
    const Hold h = holdInWind(controller, truth, windOf(speed), 15.0);
    EXPECT_LT(h.max_late_error_m, 1e-3) << speed << " m/s";
    // It explains the missing drag as more wind.
    EXPECT_GT(controller.wind_W().norm(), speed) << speed << " m/s";
  }
}

// The observer closes a fast loop through the controller's actuator model: it must stay stable
// and accurate when that model, the mass and the inertia are off.
TEST(ModelControlTest, ObserverToleratesAWrongActuatorMassAndInertia) {
  const VehicleParams truth = vehiclePreset("f450");
  for (const double factor : {0.5, 2.0}) {
    control::VehicleConfig model = controlConfig(truth);
    model.motor_tau_up_s *= factor;
    model.motor_tau_down_s *= factor;
    model.mass_kg *= factor > 1.0 ? 1.1 : 0.9;
    model.inertia_diag_kgm2 *= factor > 1.0 ? 1.3 : 0.7;
    control::CascadeController controller(control::cascadePreset(), model);
    const Hold h = holdInWind(controller, truth, windOf(5.0), 12.0);
    EXPECT_LT(h.max_late_error_m, 2e-3) << "factor " << factor;
  }
}

// An aggressive reference: the lemniscate of Gerono x = A sin(w t), y = (A / 2) sin(2 w t) at
// 20 m, A = 20 m, 10 m/s at its centre (w = 10 / (A sqrt 2)), up to 5 m/s^2, in still air, with
// its jerk and snap. The vehicle starts on it at speed.
control::ReferencePoint lemniscate(double t_s) {
  constexpr double A = 20.0;
  const double w = 10.0 / (A * std::sqrt(2.0));
  const double s1 = std::sin(w * t_s), c1 = std::cos(w * t_s);
  const double s2 = std::sin(2 * w * t_s), c2 = std::cos(2 * w * t_s);
  control::ReferencePoint r;
  r.p_W = {A * s1, 0.5 * A * s2, 20.0};
  r.v_W = {A * w * c1, A * w * c2, 0.0};
  r.a_W = {-A * w * w * s1, -2 * A * w * w * s2, 0.0};
  r.j_W = {-A * std::pow(w, 3) * c1, -4 * A * std::pow(w, 3) * c2, 0.0};
  r.s_W = {A * std::pow(w, 4) * s1, 8 * A * std::pow(w, 4) * s2, 0.0};
  return r;
}

// RMS position error over the second lap of the lemniscate, the true state (and the
// specific force of the last control step) fed back to `update`.
template <typename Update>
double lemniscateRms_m(Update update, const VehicleParams& truth) {
  const double dt_s = kPhysicsDt * kPhysicsPerControl;
  const double lap_s = 2 * M_PI * 20.0 * std::sqrt(2.0) / 10.0;
  RigidState x0;
  x0.p_W = lemniscate(0.0).p_W;
  x0.v_W = lemniscate(0.0).v_W;
  PhysicsWorld world(truth, std::nullopt, x0, kPhysicsDt);
  MotorModel motors(truth, kPhysicsDt);
  motors.reset(motors.hoverSpeed_radps());
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  double sum_m2 = 0.0;
  int n = 0;
  const int steps = static_cast<int>(std::lround(2 * lap_s / dt_s));
  for (int i = 0; i < steps; ++i) {
    const RigidState x = world.state();
    const control::VehicleState s{x.p_W, x.v_W, x.q_WB, x.omega_B,
                                  x.q_WB.conjugate() * (a_W + Eigen::Vector3d(0, 0, 9.80665))};
    const control::ControlOutput u = update(s, lemniscate(i * dt_s), dt_s);
    for (int j = 0; j < kPhysicsPerControl; ++j) {
      motors.step(u.rotor_thrust_N);
      world.step(motors.speed_radps(), motors.acceleration_radps2(), Eigen::Vector3d::Zero());
    }
    a_W = (world.state().v_W - x.v_W) / dt_s;
    if (i * dt_s >= lap_s) {
      sum_m2 += (world.state().p_W - lemniscate((i + 1) * dt_s).p_W).squaredNorm();
      ++n;
    }
  }
  return std::sqrt(sum_m2 / n);
}

// As Faessler et al. (RA-L 2018) found on their vehicle, the rotor-drag-aware feedforward
// alone (no integral, no observer) at least halves the RMS error of the same loops at 10 m/s;
// the default cascade and INDI beside it. Printed for docs/control.md.
TEST(ModelControlTest, DragFeedforwardHalvesTheErrorOnAnAggressiveLemniscate) {
  const VehicleParams truth = vehiclePreset("f450");
  const auto cascadeRms = [&](const control::CascadeGains& g) {
    control::CascadeController c(g, controlConfig(truth));
    return lemniscateRms_m([&](auto&&... a) { return c.update(a...); }, truth);
  };
  control::CascadeGains no_drag = feedforwardOnly();
  no_drag.terms.drag_feedforward = false;
  const double no_drag_m = cascadeRms(no_drag);
  const double drag_ff_m = cascadeRms(feedforwardOnly());
  control::CascadeGains defaults = control::cascadePreset();
  defaults.max_tilt_rad = 0.8;
  const double default_m = cascadeRms(defaults);
  control::IndiController indi(defaults, control::IndiParams{}, controlConfig(truth));
  const double indi_m = lemniscateRms_m([&](auto&&... a) { return indi.update(a...); }, truth);
  // The MPC, its prediction with and without the drag model.
  const auto mpcRms = [&](bool drag) {
    control::CascadeGains g = defaults;
    g.terms.drag_feedforward = drag;
    control::MpcParams params;  // its bound as wide as the tilt limit's, as the cascade's
    params.max_horizontal_accel_mps2 = controlConfig(truth).gravity_mps2 * std::tan(g.max_tilt_rad);
    control::MpcController mpc(params, g, controlConfig(truth));
    std::vector<control::ReferencePoint> preview(mpc.qp().horizon() + 1);
    double t_s = 0.0;
    return lemniscateRms_m(
        [&](const control::VehicleState& s, const control::ReferencePoint&, double dt_s) {
          for (std::size_t k = 0; k < preview.size(); ++k) {
            preview[k] = lemniscate(t_s + k * mpc.qp().params().step_s);
          }
          t_s += dt_s;
          return mpc.update(s, preview, dt_s);
        },
        truth);
  };
  const double mpc_m = mpcRms(false);
  const double mpc_drag_m = mpcRms(true);
  std::cout << "lemniscate 10 m/s RMS error, m: PD + flat feedforward without drag " << no_drag_m
            << ", with the drag model " << drag_ff_m << ", default cascade " << default_m
            << ", indi " << indi_m << ", mpc without drag " << mpc_m << ", with " << mpc_drag_m
            << "\n";
  EXPECT_LT(drag_ff_m, 0.5 * no_drag_m);
  // With the model equal to the truth the observer and the trim integral have nothing to add,
  // and take nothing away.
  EXPECT_LT(default_m, 1.1 * drag_ff_m);
  EXPECT_LT(indi_m, no_drag_m);
  EXPECT_LT(mpc_drag_m, 0.5 * mpc_m);
}

}  // namespace
}  // namespace uavsim::sim
