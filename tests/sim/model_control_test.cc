// The controller's model terms on the simulator's own vehicle: the Bullet rigid body with
// motor lags, rotor aerodynamics and rotor inertia (docs/vehicle.md), physics at 1 kHz and the
// cascade at 500 Hz, the true state fed back.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "control/cascade_controller.h"
#include "control/cascade_gains.h"
#include "sim/control_stage.h"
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
// and accurate when that model, the mass and the inertia are off. (What is left after 12 s is
// the position integral's slow tail from the wind's onset: about 1 mm.)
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

}  // namespace
}  // namespace uavsim::sim
