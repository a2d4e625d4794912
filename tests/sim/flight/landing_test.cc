// The land mission end to end: approach point, final descent, touchdown on the pad by
// Bullet contact, motors off, the landing block and its failures.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "planning/trajectory.h"
#include "sim/flight/flight.h"
#include "sim/mission/mission_planner.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"
#include "tests/sim/landing_fixture.h"

namespace uavsim::sim {
namespace {

TEST_F(Landing, TouchesDownOnThePadAtTheDescentSpeedAndRestsThere) {
  const Scenario s = load(", approach_height: 3.0, descent_speed: 0.25");
  EXPECT_EQ(s.mission.approach_W, Eigen::Vector3d(15, 15, 4.0));
  const FlightResult r = fly(s);
  ASSERT_TRUE(r.success) << r.failure_detail;
  ASSERT_TRUE(r.landing && r.landing->touchdown_time_s);
  EXPECT_EQ(r.landing->pad, "pad_a");
  EXPECT_TRUE(r.landing->on_pad);
  // At contact the vehicle still descends at the commanded speed (the reference goes on
  // below the pad), and Bullet stops it at the surface.
  EXPECT_NEAR(*r.landing->touchdown_speed_mps, 0.25, 0.03);
  EXPECT_LT(*r.landing->position_error_m, 0.05);
  EXPECT_TRUE(r.collisions.empty());
  // Motors off for a second after touchdown: resting on the pad's top, collision sphere on it.
  EXPECT_NEAR(r.sim_time_s, *r.landing->touchdown_time_s + 1.0, 2e-3);
  const LogRow& last = r.log.back();
  EXPECT_NEAR(last.p_W.z(), 1.0 + s.vehicle.collision_radius_m, 0.01);
  EXPECT_LT(last.v_W.norm(), 0.05);
  EXPECT_LT(last.thrust_N.sum(), 0.1 * s.vehicle.mass_kg * 9.80665);
  for (const LogRow& row : r.log) {
    ASSERT_GT(row.p_W.z(), 1.0 + s.vehicle.collision_radius_m - 0.02) << "through the pad";
  }
  // The final RMSE covers the last 2 s before touchdown: small on a calm field. Horizontally
  // the position integrator still unwinds the rotor drag it carried on the approach
  // (4 k_d w_h / m = 0.27 m/s^2 per m/s, a / kp = 0.06 m per m/s of approach speed).
  ASSERT_TRUE(r.final_horizontal_rmse_m && r.final_vertical_rmse_m);
  EXPECT_LT(*r.final_horizontal_rmse_m, 0.04);
  EXPECT_LT(*r.final_vertical_rmse_m, 0.02);
  // The pad and the ground left clearance at the descent: their minima stay from before it.
  for (const ObjectClearance& c : r.clearance_per_object) {
    if (c.name == "pad_a" || c.name == "ground") {
      EXPECT_GT(c.min_m, 2.0) << c.name;
    }
  }
}

TEST_F(Landing, AnOverhangLowersTheApproachPointBelowIt) {
  // Roof underside at 5.9 m: inflated by safety 0.5 + radius 0.36 it blocks the column above
  // 5.04 m, and a grid of 0.5 m cells needs another 0.5 (0.5 + sqrt 3) m for its goal cell.
  const Scenario s = load(", approach_height: 6.0", "", 6.0);
  const double highest_m = 5.9 - 0.86 - 0.5 * (0.5 + std::sqrt(3.0));
  EXPECT_NEAR(s.mission.approach_W.z(), highest_m, 0.021);
  EXPECT_LE(s.mission.approach_W.z(), highest_m);
  EXPECT_DOUBLE_EQ(s.mission.approach_W.x(), 15.0);
  EXPECT_EQ(missionGoal(s), s.mission.approach_W);
  const FlightResult r = fly(s);
  EXPECT_TRUE(r.success) << r.failure_detail;
}

TEST_F(Landing, APadWithNoRoomAboveItIsRejectedAtLoad) {
  // Roof underside 1.9 m: a vehicle resting on the pad (centre 1.36 m) is 0.18 m from it.
  try {
    load("", "", 2.0);
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("pad 'pad_a' cannot be landed on"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("roof"), std::string::npos) << e.what();
  }
}

TEST_F(Landing, TooFastATouchdownIsALandingFailure) {
  const Scenario s = load(", descent_speed: 1.0", "  success: {max_touchdown_speed: 0.5}\n");
  const FlightResult r = fly(s);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, Failure::kLanding);
  ASSERT_TRUE(r.landing->touchdown_speed_mps);
  EXPECT_GT(*r.landing->touchdown_speed_mps, 0.5);
  EXPECT_NE(r.failure_detail.find("max_touchdown_speed"), std::string::npos);
}

// The approach handed in ends 2 m beside the pad: the descent meets the ground.
class EndsAt final : public planning::Trajectory {
 public:
  explicit EndsAt(const Eigen::Vector3d& p_W) { sample_.p_W = p_W; }
  planning::TrajectorySample sample(double) const override { return sample_; }
  double duration_s() const override { return 0.0; }
  double length_m() const override { return 0.0; }

 private:
  planning::TrajectorySample sample_;
};

TEST_F(Landing, TouchingDownOffThePadIsALandingFailure) {
  Scenario s = load("", "", 12.0, "pad_g");
  s.mission.start_W = {27, 25, 3};
  const FlightResult r = flyReference(s, EndsAt({27, 25, 3}), PlanningSummary{});
  EXPECT_EQ(r.failure, Failure::kLanding) << r.failure_detail;
  EXPECT_FALSE(r.landing->on_pad);
  EXPECT_NEAR(*r.landing->position_error_m, 2.0, 0.05);
  EXPECT_NE(r.failure_detail.find("off pad 'pad_g'"), std::string::npos);
}

TEST_F(Landing, NeverTouchingDownIsATimeout) {
  const Scenario s = load("", "", 12.0);
  Scenario short_run = s;
  short_run.sim.max_time_s = 5.0;
  const FlightResult r = fly(short_run);
  EXPECT_EQ(r.failure, Failure::kTimeout);
  ASSERT_TRUE(r.landing);
  EXPECT_FALSE(r.landing->touchdown_time_s);
}

}  // namespace
}  // namespace uavsim::sim
