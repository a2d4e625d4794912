#include "sim/physics/battery.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/require.h"
#include "sim/physics/motor_model.h"
#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {
namespace {

// Tremblay's equation written out, for a pack of the given parameters, at charge drawn q (Ah).
double tremblay_V(const Battery& b, double q_Ah, double i_A) {
  const double Q = b.params().capacity_Ah;
  return b.E0_V() - b.params().internal_resistance_ohm * i_A -
         b.K_V_per_Ah() * Q / (Q - q_Ah) * q_Ah + b.A_V() * std::exp(-b.B_per_Ah() * q_Ah);
}

TEST(BatteryTest, TheFitPassesThroughTheFullAndNominalPointsAtTheRatedCurrent) {
  const BatteryParams p;
  const Battery b(p);
  const double i = p.rated_current_A;
  EXPECT_NEAR(tremblay_V(b, 0.0, i), p.cells * p.full_cell_V, 1e-12);
  EXPECT_NEAR(tremblay_V(b, p.nominal_capacity_fraction * p.capacity_Ah, i),
              p.cells * p.nominal_cell_V, 1e-12);
  // The exponential zone ends where exp(-B Q_exp) = exp(-3): within 5 % of A of E_exp.
  EXPECT_NEAR(tremblay_V(b, p.exp_capacity_fraction * p.capacity_Ah, i), p.cells * p.exp_cell_V,
              0.06 * b.A_V());
  EXPECT_GT(b.K_V_per_Ah(), 0.0);
}

TEST(BatteryTest, VoltageUnderAConstantCurrentFollowsTheModelsEquation) {
  Battery b(BatteryParams{});
  const double i = 20.0;  // 4 C
  const double dt = 0.01;
  double q = 0.0;
  for (int n = 0; n < 200000 && !b.cutOff(); ++n) {
    b.drawCurrent(i, dt);
    // The voltage of a step is the one at the charge drawn before it.
    ASSERT_NEAR(b.lastVoltage_V(), tremblay_V(b, q, i), 1e-9) << n;
    q += i * dt / 3600.0;
    ASSERT_NEAR(b.chargeDrawn_Ah(), q, 1e-9);
  }
  // Cut off at 3.3 V per cell under load, before the rated charge is gone.
  EXPECT_TRUE(b.cutOff());
  EXPECT_LT(b.lastVoltage_V(), b.cutoffVoltage_V());
  EXPECT_GT(b.remainingFraction(), 0.0);
  EXPECT_LT(b.remainingFraction(), 0.15);
}

TEST(BatteryTest, ConstantPowerDrawsTheCurrentThatSolvesPEqualsVI) {
  Battery b(BatteryParams{});
  b.drawPower(300.0, 1.0);
  EXPECT_NEAR(b.lastVoltage_V() * b.lastCurrent_A(), 300.0, 1e-9);
  // More power than the pack can give at any current: cut off.
  Battery weak(BatteryParams{});
  EXPECT_FALSE(weak.drawPower(1e6, 0.001));
  EXPECT_TRUE(weak.cutOff());
}

// A hover: four rotors at hover speed need km w_h^3 each of shaft power, drawn through the
// motor and ESC efficiencies, plus the avionics. The pack delivers until its voltage under
// load reaches the cut-off; the energy it delivered, P t, is the rated energy Q x V_nominal
// less what the cut-off leaves unused and the internal losses: between 80 and 100 % here.
TEST(BatteryTest, HoverEnduranceAgainstTheEnergyInThePack) {
  const VehicleParams v = vehiclePreset("f450");
  ASSERT_TRUE(v.battery);
  MotorModel motors(v, 1e-3);
  motors.reset(motors.hoverSpeed_radps());
  Battery b(*v.battery);
  const double shaft_W = motors.mechanicalPower_W();
  EXPECT_NEAR(shaft_W, 274.7, 0.1);  // docs/vehicle.md
  const double electric_W = b.electricalPower_W(shaft_W) + v.avionics_power_W;
  EXPECT_NEAR(electric_W, shaft_W / (0.80 * 0.95) + 15.0, 1e-9);
  const double dt = 0.1;
  double t = 0.0;
  while (b.drawPower(electric_W, dt)) t += dt;
  const double rated_Wh = v.battery->capacity_Ah * b.nominalVoltage_V();
  const double delivered_Wh = electric_W * t / 3600.0;
  // docs/vehicle.md quotes these (tools/doc_numbers.py reads them).
  Battery first(*v.battery);
  first.drawPower(electric_W, dt);
  std::printf(
      "hover endurance: shaft %.1f W, from the pack %.1f W with the avionics, %.1f A at first; cut "
      "off after %.1f s, %.2f Ah drawn (%.1f %% of the charge), %.1f Wh delivered of the rated "
      "%.1f Wh\n",
      shaft_W, electric_W, first.lastCurrent_A(), t, b.chargeDrawn_Ah(),
      100.0 * b.chargeDrawn_Ah() / v.battery->capacity_Ah, delivered_Wh, rated_Wh);
  EXPECT_GT(delivered_Wh, 0.85 * rated_Wh);
  EXPECT_LT(delivered_Wh, rated_Wh);
  // About 10 minutes.
  EXPECT_GT(t, 9.0 * 60.0);
  EXPECT_LT(t, 12.0 * 60.0);
  // Shaft energy over the hover is the efficiency's share of the motors' electrical energy.
  EXPECT_NEAR(shaft_W * t, 0.80 * 0.95 * (electric_W - v.avionics_power_W) * t, 1e-6 * shaft_W * t);
}

TEST(BatteryTest, RejectsParametersOutOfOrder) {
  BatteryParams p;
  p.nominal_cell_V = 4.0;  // above exp_cell_V
  try {
    Battery{p};
    ADD_FAILURE() << "a nominal voltage above the exponential zone's taken";
  } catch (const InvalidValue& e) {
    EXPECT_EQ(e.name(), "exp_cell_V");
    EXPECT_EQ(e.expected(), "a finite number > nominal_cell_V (4)");
  }
  p = BatteryParams{};
  p.motor_efficiency = 0.0;
  EXPECT_THROW(Battery{p}, std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
