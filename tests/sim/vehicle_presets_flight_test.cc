// Every vehicle preset flies a goto around an obstacle, a hover in a gust and a landing with
// its default gains (designed from the preset: docs/control.md "Gains from the vehicle"), in a
// laboratory room scaled for the 27 g Crazyflie (tests/sim/presets/).
#include <gtest/gtest.h>

#include <string>

#include "control/cascade_gains.h"
#include "sim/flight.h"
#include "sim/mission_geometry.h"
#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {
namespace {

constexpr double kG = 9.80665;

Scenario lab(const std::string& file, const std::string& preset,
             std::vector<Override> extra = {}) {
  extra.insert(extra.begin(), Override{"vehicle.preset", preset});
  return loadMission(std::string(UAVSIM_SOURCE_DIR) + "/tests/sim/presets/" + file, extra);
}

class PresetFlight : public ::testing::TestWithParam<std::string> {};

TEST_P(PresetFlight, GoesAroundThePillarOnTheReference) {
  const Scenario s = lab("lab_goto.yaml", GetParam());
  const FlightResult r = fly(s);
  ASSERT_TRUE(r.success) << r.failure_detail;
  EXPECT_LT(r.tracking_max_m, 0.02);
  EXPECT_LT(r.tracking_rmse_m, 0.005);
}

// Settled after the gust, the rotors turn at the closed-form hover speed sqrt(m g / 4 kf) (the
// 0.5 m/s draught's drag and inflow move it by well under 2 %).
TEST_P(PresetFlight, HoversThroughAGustAtTheHoverRotorSpeed) {
  const Scenario s = lab("lab_hover.yaml", GetParam());
  const FlightResult r = fly(s);
  ASSERT_TRUE(r.success) << r.failure_detail;
  EXPECT_LT(r.tracking_max_m, 0.02);
  const double w_h = std::sqrt(s.vehicle.mass_kg * kG / (4.0 * s.vehicle.kf_N_per_radps2));
  ASSERT_FALSE(r.log.empty());
  EXPECT_NEAR(r.log.back().rotor_speed_radps.mean(), w_h, 0.02 * w_h);
}

TEST_P(PresetFlight, LandsOnThePadAtTheDescentSpeed) {
  const Scenario s = lab("lab_landing.yaml", GetParam());
  const FlightResult r = fly(s);
  ASSERT_TRUE(r.success) << r.failure_detail;
  ASSERT_TRUE(r.landing && r.landing->touchdown_speed_mps && r.landing->position_error_m);
  EXPECT_TRUE(r.landing->on_pad);
  EXPECT_NEAR(*r.landing->touchdown_speed_mps, 0.25, 0.03);
  EXPECT_LT(*r.landing->position_error_m, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Each, PresetFlight, ::testing::ValuesIn(vehiclePresetNames()));

// The default gains are the preset's design; a field written over the preset (as a batch's
// variation of the mass is) is flown with them, not with a new design.
TEST(PresetGains, AreDesignedForThePresetNotForItsOverriddenFields) {
  const control::CascadeGains x500 = control::cascadePreset(controlConfig(vehiclePreset("x500")));
  const Scenario s = lab("lab_goto.yaml", "x500");
  EXPECT_EQ(s.controller.gains.rate.kp, x500.rate.kp);
  EXPECT_EQ(s.controller.gains.rate.output_limit, x500.rate.output_limit);
  EXPECT_NE(x500.rate.output_limit, control::cascadePreset().rate.output_limit);
  const Scenario heavier = lab("lab_goto.yaml", "x500", {{"vehicle.mass", "2.2"}});
  EXPECT_EQ(heavier.vehicle.mass_kg, 2.2);
  EXPECT_EQ(heavier.controller.gains.rate.output_limit, x500.rate.output_limit);
  const Scenario paper = lab("lab_goto.yaml", "x500", {{"controller.preset", "paper_pid"}});
  EXPECT_EQ(paper.controller.gains.rate.output_limit, x500.rate.output_limit);
  EXPECT_EQ(paper.controller.gains.position.kp, control::paperPidPreset().position.kp);
}

}  // namespace
}  // namespace uavsim::sim
