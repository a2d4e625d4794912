#include "control/reactive_avoidance.h"
#include "core/require.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace uavsim::control {
namespace reactive_avoidance_test {

constexpr double kDt = 0.002;  // 500 Hz control

ReferencePoint along_x(double t_s, double speed_mps) {
  ReferencePoint r;
  r.p_W = {speed_mps * t_s, 0.0, 10.0};
  r.v_W = {speed_mps, 0.0, 0.0};
  return r;
}

// Flies a point vehicle that follows the adjusted reference exactly (p = ref.p,
// v = ref.v) along x at 2 m/s past one obstacle moving at constant velocity.
struct Flight {
  double min_surface_m = std::numeric_limits<double>::infinity();
  double max_offset_m = 0.0;
  double max_speed_mps = 0.0;
  double max_accel_mps2 = 0.0;
  Eigen::Vector3d peak_offset_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d final_offset_W = Eigen::Vector3d::Constant(1.0);
  bool final_active = true;
  bool ever_active = false;
};

Flight fly(const ReactiveParams& params, const SensedObstacle& obstacle_at_0, bool avoid,
           double t_end_s) {
  ReactiveAvoidance layer(params);
  Flight run;
  ReferencePoint ref = along_x(0.0, 2.0);
  Eigen::Vector3d previous_offset = Eigen::Vector3d::Zero(), previous_rate = previous_offset;
  const int steps = static_cast<int>(std::lround(t_end_s / kDt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kDt;
    SensedObstacle obstacle = obstacle_at_0;
    obstacle.p_W += obstacle.v_W * t;
    const std::vector<SensedObstacle> sensed = {obstacle};
    const ReferencePoint global = along_x(t, 2.0);
    if (avoid)
      ref = layer.adjust(global, ref.p_W, ref.v_W, sensed, kDt);
    else
      ref = global;
    const double surface =
        (ref.p_W - obstacle.p_W).norm() - obstacle.radius_m - params.vehicle_radius_m;
    run.min_surface_m = std::min(run.min_surface_m, surface);
    const Eigen::Vector3d offset = ref.p_W - global.p_W;
    // The reference's rate and acceleration are the offset's finite differences.
    const Eigen::Vector3d rate = (offset - previous_offset) / kDt;
    EXPECT_NEAR((rate - (ref.v_W - global.v_W)).norm(), 0.0, 1e-6) << t;
    const Eigen::Vector3d accel = (rate - previous_rate) / kDt;
    EXPECT_NEAR((accel - (ref.a_W - global.a_W)).norm(), 0.0, 1e-3) << t;
    if (offset.norm() > run.max_offset_m) {
      run.max_offset_m = offset.norm();
      run.peak_offset_W = offset;
    }
    run.max_speed_mps = std::max(run.max_speed_mps, rate.norm());
    run.max_accel_mps2 = std::max(run.max_accel_mps2, accel.norm());
    run.ever_active = run.ever_active || layer.active();
    previous_offset = offset;
    previous_rate = rate;
  }
  run.final_offset_W = layer.offset_W();
  run.final_active = layer.active();
  return run;
}

TEST(ReactiveAvoidance, NoObstacleLeavesTheReferenceUnchangedExactly) {
  ReactiveAvoidance layer({});
  ReferencePoint global;
  global.p_W = {1.25, -3.5, 7.0};
  global.v_W = {0.3, 0.1, -0.2};
  global.a_W = {0.01, 0.0, 0.5};
  global.yaw_rad = 0.7;
  global.yaw_rate_radps = -0.1;
  for (int k = 0; k < 100; ++k) {
    const ReferencePoint out = layer.adjust(global, global.p_W, global.v_W, {}, kDt);
    ASSERT_EQ(out.p_W, global.p_W);
    ASSERT_EQ(out.v_W, global.v_W);
    ASSERT_EQ(out.a_W, global.a_W);
    ASSERT_EQ(out.yaw_rad, global.yaw_rad);
    ASSERT_EQ(out.yaw_rate_radps, global.yaw_rate_radps);
  }
  EXPECT_FALSE(layer.active());
  EXPECT_EQ(layer.offset_W(), Eigen::Vector3d::Zero());
}

TEST(ReactiveAvoidance, ObstacleMovingAwayGivesNoOffset) {
  // 6 m ahead and outrunning the vehicle (5 m/s against 2 m/s): closest approach is now,
  // 6 - 0.5 - 0.36 = 5.14 m, beyond safety plus margin (2.5 m).
  const Flight run = fly({}, {0, {6, 0, 10}, {5, 0, 0}, 0.5}, true, 5.0);
  EXPECT_FALSE(run.ever_active);
  EXPECT_EQ(run.max_offset_m, 0.0);
}

TEST(ReactiveAvoidance, ThreatensOnlyInsideSafetyRadiusPlusMargin) {
  // An obstacle crossing the path along -y at 3 m/s, h above it, over x = 10 when the
  // vehicle is there (t = 5 s): the closest approach is then, at centre distance h.
  const ReactiveParams params;  // safety 2, margin 0.5, radii 0.5 + 0.36
  const double trigger_centre_m = 2.0 + 0.5 + 0.5 + 0.36;
  for (double h : {trigger_centre_m + 0.1, trigger_centre_m - 0.1}) {
    const Flight run = fly(params, {0, {10, 15, 10 + h}, {0, -3, 0}, 0.5}, true, 10.0);
    if (h > trigger_centre_m) {
      EXPECT_FALSE(run.ever_active) << h;
    } else {
      EXPECT_TRUE(run.ever_active) << h;
      // The dodge lands the closest approach on safety + margin: 0.1 m, away from it.
      EXPECT_NEAR(run.peak_offset_W.norm(), 0.1, 0.01);
      EXPECT_LT(run.peak_offset_W.z(), -0.09);  // the obstacle is above: push down
    }
  }
}

TEST(ReactiveAvoidance, HeadOnThreatPushesAwayWithinTheLimitsAndDecays) {
  // Closing at 5 m/s, 0.3 m to the side (-y): the offset goes +y to a centre distance of
  // 3.36 m at closest approach, so 3.06 m; then back to 0 once it has passed.
  ReactiveParams params;
  const Flight run = fly(params, {0, {20, -0.3, 10}, {-3, 0, 0}, 0.5}, true, 12.0);
  EXPECT_TRUE(run.ever_active);
  EXPECT_GT(run.peak_offset_W.y(), 0.0);
  EXPECT_NEAR(run.peak_offset_W.norm(), 3.36 - 0.3, 0.02);
  EXPECT_LE(run.max_offset_m, params.max_offset_m);
  EXPECT_LE(run.max_speed_mps, params.max_speed_mps + 1e-9);
  EXPECT_LE(run.max_accel_mps2, params.max_accel_mps2 + 1e-6);
  EXPECT_GT(run.max_speed_mps, 0.5 * params.max_speed_mps);  // it did have to hurry
  EXPECT_GT(run.min_surface_m, params.safety_radius_m - 0.05);
  EXPECT_EQ(run.final_offset_W, Eigen::Vector3d::Zero());
  EXPECT_FALSE(run.final_active);
}

TEST(ReactiveAvoidance, ASafetyRadiusOfZeroDodgesContactOnly) {
  // The head-on threat with no safety radius (and so no margin): the offset takes the closest
  // approach to the two radii, 0.5 + 0.36 = 0.86 m between centres, so 0.56 m; surfaces meet at
  // most within the tracking of the applied offset.
  ReactiveParams params;
  params.safety_radius_m = 0.0;
  EXPECT_NO_THROW(params.validate());
  const Flight run = fly(params, {0, {20, -0.3, 10}, {-3, 0, 0}, 0.5}, true, 12.0);
  EXPECT_TRUE(run.ever_active);
  EXPECT_NEAR(run.peak_offset_W.norm(), 0.86 - 0.3, 0.02);
  EXPECT_GT(run.min_surface_m, -0.05);
  params.safety_radius_m = -1e-3;
  try {
    params.validate();
    FAIL() << "a negative safety radius passed";
  } catch (const InvalidValue& e) {
    EXPECT_EQ(e.name(), "safety_radius_m");
  }
}

TEST(ReactiveAvoidance, AHorizonAndAnOffsetOfZeroAreRefusedByName) {
  // A horizon of 0 would see only obstacles already past their closest approach, an offset of 0
  // would never dodge: both are refused as the loader's keys are, the smallest positive passes.
  for (const auto& [field, value] : {std::pair{&ReactiveParams::horizon_s, "horizon_s"},
                                     std::pair{&ReactiveParams::max_offset_m, "max_offset_m"}}) {
    ReactiveParams params;
    params.*field = std::numeric_limits<double>::denorm_min();
    EXPECT_NO_THROW(params.validate()) << value;
    params.*field = 0.0;
    try {
      ReactiveAvoidance{params};
      FAIL() << value << " of 0 passed";
    } catch (const InvalidValue& e) {
      EXPECT_EQ(e.name(), value);
      EXPECT_EQ(e.expected(), "a finite number > 0");
    }
  }
}

TEST(ReactiveAvoidance, DesiredOffsetIsClampedToMaxOffset) {
  // A still obstacle 4.12 m away, with a 6 m safety radius: it needs 8.36 - 4.12 = 4.24 m,
  // the target is clamped to 4 m and the applied offset settles there without passing it.
  ReactiveParams params;
  params.safety_radius_m = 6.0;  // margin 1.5
  ReactiveAvoidance layer(params);
  const ReferencePoint global = along_x(0.0, 0.0);  // hovering
  const std::vector<SensedObstacle> obstacles = {{0, {4, -1, 10}, {0, 0, 0}, 0.5}};
  ReferencePoint ref = global;
  double max_norm = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ref = layer.adjust(global, ref.p_W, ref.v_W, obstacles, kDt);
    max_norm = std::max(max_norm, layer.offset_W().norm());
  }
  EXPECT_DOUBLE_EQ(layer.desired_offset_W().norm(), params.max_offset_m);
  EXPECT_NEAR(layer.offset_W().norm(), params.max_offset_m, 1e-9);
  // Joining the braking curve between two steps can lag it by one step: a dt^2 at most.
  EXPECT_LE(max_norm, params.max_offset_m + params.max_accel_mps2 * kDt * kDt);
  // Away from the obstacle: from (4, -1) towards the vehicle at the origin.
  EXPECT_NEAR(layer.offset_W().normalized().dot(Eigen::Vector3d(-4, 1, 0).normalized()), 1.0, 1e-9);
}

TEST(ReactiveAvoidance, CrossingObstacleTimedToHitIsAvoided) {
  // The vehicle at 2 m/s along x reaches x = 20 at t = 10 s; a 0.5 m sphere crossing at
  // 3 m/s along y is there at the same time.
  ReactiveParams params;
  const SensedObstacle crossing = {0, {20, -30, 10}, {0, 3, 0}, 0.5};
  const Flight blind = fly(params, crossing, false, 16.0);
  EXPECT_LT(blind.min_surface_m, -0.8);  // centres meet: -0.86 m
  const Flight avoided = fly(params, crossing, true, 16.0);
  EXPECT_GT(avoided.min_surface_m, params.safety_radius_m / 2);
  EXPECT_GT(avoided.min_surface_m, params.safety_radius_m - 0.05);
  EXPECT_LE(avoided.max_speed_mps, params.max_speed_mps + 1e-9);
  EXPECT_LE(avoided.max_accel_mps2, params.max_accel_mps2 + 1e-6);
  EXPECT_FALSE(avoided.final_active);
}

TEST(ReactiveAvoidance, RejectsInvalidParametersAndTimeSteps) {
  ReactiveParams bad;
  bad.max_speed_mps = 0.0;
  EXPECT_THROW(ReactiveAvoidance{bad}, std::invalid_argument);
  bad = {};
  bad.safety_radius_m = -1.0;
  EXPECT_THROW(ReactiveAvoidance{bad}, std::invalid_argument);
  ReactiveAvoidance layer({});
  EXPECT_THROW(layer.adjust({}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {}, 0.0),
               std::invalid_argument);
}

}  // namespace reactive_avoidance_test
}  // namespace uavsim::control

namespace uavsim::control {
namespace reactive_avoidance_test {

// The crossing of CrossingObstacleTimedToHitIsAvoided: a 0.5 m sphere along +y at 3 m/s,
// over (10, 0, 10) when the vehicle is (t = 5 s). Exactly on a collision course.
SensedObstacle crossing() { return {0, {10, -15, 10}, {0, 3, 0}, 0.5}; }

TEST(ReactiveAvoidance, AHorizontalOnlyDodgeStaysLevelAndPassesBehindTheObstacle) {
  ReactiveParams params;
  params.vertical_dodge = false;
  const Flight run = fly(params, crossing(), true, 10.0);
  EXPECT_EQ(run.peak_offset_W.z(), 0.0);
  // Behind: against the obstacle's motion (-y), never into its way.
  EXPECT_LT(run.peak_offset_W.y(), -0.5);
  EXPECT_GT(run.min_surface_m, 0.5 * params.safety_radius_m);
}

TEST(ReactiveAvoidance, KnowingTheStaticWorldANewDodgeTakesTheClearestSide) {
  // A ceiling 2 m above the path: the clearance of a vehicle centre at z to it. Without the
  // callback this collision course is dodged level (see the test above).
  ReactiveParams params;
  const double ceiling_z = 12.0;
  params.static_clearance = [&](const Eigen::Vector3d& p_W) {
    return ceiling_z - p_W.z() - params.vehicle_radius_m;
  };
  // Level or down both cost the same offset; down gains clearance from the ceiling.
  const Flight up_blocked = fly(params, crossing(), true, 10.0);
  EXPECT_LT(up_blocked.peak_offset_W.z(), -0.5);
  EXPECT_GT(up_blocked.min_surface_m, 0.5 * params.safety_radius_m);
  // A floor 2 m below instead: up.
  const double floor_z = 8.0;
  params.static_clearance = [&](const Eigen::Vector3d& p_W) {
    return p_W.z() - floor_z - params.vehicle_radius_m;
  };
  const Flight down_blocked = fly(params, crossing(), true, 10.0);
  EXPECT_GT(down_blocked.peak_offset_W.z(), 0.5);
  EXPECT_GT(down_blocked.min_surface_m, 0.5 * params.safety_radius_m);
}

}  // namespace reactive_avoidance_test
}  // namespace uavsim::control
