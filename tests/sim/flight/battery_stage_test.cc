#include "sim/flight/battery_stage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/flight/stage_fixture.h"

namespace uavsim::sim {
namespace {

using testing::emptyScenario;

// The electrical power of a step: the shaft power sum km w^3 through the motor and ESC
// efficiencies, plus the avionics.
double stepPower_W(const Scenario& s, const MotorModel& motors) {
  const BatteryParams& b = *s.vehicle.battery;
  double shaft_W = 0.0;
  for (int i = 0; i < 4; ++i)
    shaft_W += s.vehicle.km_Nm_per_radps2 * std::pow(motors.speed_radps()[i], 3);
  return shaft_W / (b.motor_efficiency * b.esc_efficiency) + s.vehicle.avionics_power_W;
}

TEST(BatteryStage, AStepDrawsShaftPowerThroughTheEfficienciesPlusAvionicsTimesDt) {
  const Scenario s = emptyScenario();
  ActuationStage actuation(s, 1e-3);  // at hover speed
  BatteryStage battery(s);
  ASSERT_TRUE(battery.enabled());
  EXPECT_DOUBLE_EQ(*battery.remaining_pct(), 100.0);
  const double dt_s = 1e-3;
  const double P_W = stepPower_W(s, actuation.motors());
  EXPECT_GT(P_W, 200.0);  // a 2.5 kg quadrotor's hover: some hundreds of watts
  ASSERT_TRUE(battery.draw(actuation.motors(), dt_s));
  // The energy drawn is the charge times the voltage under that load.
  const BatterySummary b = *battery.summary();
  EXPECT_NEAR(b.consumed_mah * 1e-3 * 3600.0 * b.end_voltage_v, P_W * dt_s, 1e-9 * P_W * dt_s);
  // A second, equal step draws the same charge again (within the voltage's change).
  ASSERT_TRUE(battery.draw(actuation.motors(), dt_s));
  EXPECT_NEAR(battery.summary()->consumed_mah, 2.0 * b.consumed_mah, 1e-3 * b.consumed_mah);
  EXPECT_NEAR(
      *battery.remaining_pct(),
      100.0 - 100.0 * battery.summary()->consumed_mah * 1e-3 / s.vehicle.battery->capacity_Ah,
      1e-12);
}

TEST(BatteryStage, TheTopSpeedFallsWithTheVoltageBelowNominalAndCutOffEndsTheSupply) {
  Scenario s = emptyScenario();
  s.vehicle.battery->capacity_Ah = 0.02;  // empties in a few seconds of hover
  const double dt_s = 1e-3;
  ActuationStage actuation(s, dt_s);
  BatteryStage battery(s);
  const double rated = actuation.motors().ratedMaxSpeed_radps();
  const double nominal_V = s.vehicle.battery->cells * s.vehicle.battery->nominal_cell_V;
  const double cutoff_V = s.vehicle.battery->cells * s.vehicle.battery->cutoff_cell_V;
  battery.limit(actuation);  // full: above nominal, the rated top speed
  EXPECT_DOUBLE_EQ(actuation.motors().maxSpeed_radps(), rated);

  bool below_nominal_seen = false;
  int steps = 0;
  double last_supplied_V = 0.0;
  while (steps < 100000) {
    battery.limit(actuation);
    const double V = *battery.voltage_V();
    if (V < nominal_V) {
      below_nominal_seen = true;
      ASSERT_NEAR(actuation.motors().maxSpeed_radps(), V / nominal_V * rated, 1e-9 * rated);
    } else {
      ASSERT_DOUBLE_EQ(actuation.motors().maxSpeed_radps(), rated);
    }
    ++steps;
    if (!battery.draw(actuation.motors(), dt_s)) break;
    last_supplied_V = *battery.voltage_V();
  }
  EXPECT_TRUE(below_nominal_seen);
  EXPECT_LT(steps, 100000);
  EXPECT_GE(last_supplied_V, cutoff_V);       // every step that was supplied was above the cut-off
  EXPECT_LT(*battery.voltage_V(), cutoff_V);  // and the one that was not, below
  EXPECT_FALSE(battery.draw(actuation.motors(), dt_s));  // cut off stays cut off
  // The pack gave out before it was empty, and after about its charge over the hover current.
  const double hover_current_A = stepPower_W(s, actuation.motors()) / nominal_V;
  EXPECT_GT(battery.summary()->remaining_pct, 0.0);
  EXPECT_LT(steps * dt_s, 3600.0 * s.vehicle.battery->capacity_Ah / hover_current_A * 1.2);
}

TEST(BatteryStage, WithoutABatteryTheSupplyIsUnlimitedAndTheTopSpeedRated) {
  Scenario s = emptyScenario();
  s.vehicle.battery = std::nullopt;
  ActuationStage actuation(s, 1e-3);
  BatteryStage battery(s);
  EXPECT_FALSE(battery.enabled());
  actuation.setMaxRotorSpeed_radps(0.5 * actuation.motors().ratedMaxSpeed_radps());
  battery.limit(actuation);  // leaves the speed alone
  EXPECT_DOUBLE_EQ(actuation.motors().maxSpeed_radps(),
                   0.5 * actuation.motors().ratedMaxSpeed_radps());
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(battery.draw(actuation.motors(), 1.0));
  EXPECT_FALSE(battery.summary());
  EXPECT_FALSE(battery.voltage_V());
}

}  // namespace
}  // namespace uavsim::sim
