#include "sim/physics/endurance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "sim/physics/battery.h"
#include "sim/physics/motor_model.h"
#include "sim/physics/physics_world.h"
#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {
namespace {

TEST(EnduranceTest, LevelFlightAtRestIsHover) {
  const VehicleParams v = vehiclePreset("f450");
  const LevelFlight f = levelFlight(v, 0.0);
  MotorModel motors(v, 1e-3);
  EXPECT_NEAR(f.pitch_rad, 0.0, 1e-12);
  EXPECT_NEAR(f.rotor_speed_radps, motors.hoverSpeed_radps(), 1e-9);
  EXPECT_NEAR(f.shaft_power_W, 274.7, 0.1);  // docs/vehicle.md, 4 km w_h^3
  // Through the motor (0.80) and the ESC (0.95), plus 15 W of avionics.
  EXPECT_NEAR(f.electrical_power_W, f.shaft_power_W / (0.80 * 0.95) + 15.0, 1e-9);
}

// The trim the physics holds: flying along +x_W at u through still air is the vehicle at rest in
// a wind of -u along x_W; at the trim's pitch and rotor speed the body does not accelerate.
TEST(EnduranceTest, LevelFlightIsATrimOfThePhysics) {
  for (const AeroModel model : {AeroModel::kFull, AeroModel::kBodyDragOnly}) {
    VehicleParams v = vehiclePreset("f450");
    v.aero.model = model;
    for (const double u : {1.0, 3.0, 6.0}) {
      const LevelFlight f = levelFlight(v, u);
      EXPECT_GT(f.pitch_rad, 0.0) << u;  // thrust leaning forward, along +x_W
      RigidState s;
      s.p_W = {0, 0, 50};
      s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(f.pitch_rad, Eigen::Vector3d::UnitY()));
      constexpr double kDt = 1e-3;
      PhysicsWorld world(v, std::nullopt, s, kDt);
      world.step(Eigen::Vector4d::Constant(f.rotor_speed_radps), Eigen::Vector3d(-u, 0, 0));
      EXPECT_LT(world.state().v_W.norm() / kDt, 1e-6) << "u = " << u;
      // Faster needs more power than hovering (drag), the more so the faster.
      EXPECT_GT(f.shaft_power_W, levelFlight(v, u - 1.0).shaft_power_W - 1e-9) << u;
    }
  }
}

TEST(EnduranceTest, EnduranceIsWhatTheBatteryDeliversToItsCutOff) {
  const VehicleParams v = vehiclePreset("f450");
  const double power_W = levelFlight(v, 0.0).electrical_power_W;
  const Endurance e = enduranceAt(*v.battery, power_W);
  // docs/vehicle.md: the hovering pack cuts off after 643.6 s, 67.3 Wh, 89.5 % of its charge.
  EXPECT_NEAR(e.time_s, 643.6, 0.2);
  EXPECT_NEAR(e.energy_Wh, power_W * e.time_s / 3600.0, 1e-9);
  EXPECT_NEAR(e.energy_Wh, 67.3, 0.1);
  EXPECT_NEAR(chargeLeftAfter(*v.battery, power_W, e.time_s - 1.0), 1.0 - 0.895, 0.005);
  EXPECT_EQ(chargeLeftAfter(*v.battery, power_W, e.time_s + 1.0), 0.0);
  EXPECT_DOUBLE_EQ(chargeLeftAfter(*v.battery, power_W, 0.0), 1.0);
  // Twice the power: far less than half the time (the voltage sags more under the current).
  EXPECT_LT(enduranceAt(*v.battery, 2.0 * power_W).time_s, 0.5 * e.time_s);
}

}  // namespace
}  // namespace uavsim::sim
