// Waypoints and patrol missions, the return home at the reserve and mission.initial: planned leg
// by leg, flown as one reference, and judged leg by leg.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/clearance/clearance_monitor.h"
#include "sim/flight/flight.h"
#include "sim/flight/route_stage.h"
#include "sim/mission/mission_geometry.h"
#include "sim/mission/mission_planner.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/patrol_laps.h"
#include "sim/scenario/scenario.h"
#include "tests/sim/temp_files.h"

namespace uavsim::sim {
namespace route_test {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(UAVSIM_SOURCE_DIR) + "/scenarios/";

// Whether the vehicle's sphere on the straight segment from a to b meets an object.
bool straightCollides(const CompiledMission& m, const Eigen::Vector3d& a_W,
                      const Eigen::Vector3d& b_W) {
  ClearanceMonitor monitor(m.world->clearance(), m.scenario.vehicle.collision_radius_m);
  monitor.setIgnored("ground");
  for (int k = 0; k <= 1000; ++k) {
    const ClearanceMonitor::Sample c = monitor.query(a_W + (b_W - a_W) * (k / 1000.0), 0.0);
    if (c.clearance_m && *c.clearance_m < 0.0) return true;
  }
  return false;
}

TEST(Waypoints, EveryWaypointOfTheShippedMissionIsReachedAroundTheWallsWithItsDwell) {
  const CompiledMission m = compileMission(kScenarios + "waypoints_walled_yard.yaml");
  const Scenario& s = m.scenario;
  ASSERT_EQ(s.mission.type, MissionType::kWaypoints);
  const MissionPlan plan = planMission(s, *m.world);
  ASSERT_TRUE(plan.found());
  ASSERT_EQ(plan.legs.size(), 3u);
  // The second waypoint to the third: straight through the pen's walls; the plan goes round.
  EXPECT_TRUE(straightCollides(m, s.mission.waypoints[1].p_W, s.mission.waypoints[2].p_W));
  EXPECT_GT(plan.legs[2].path_W.size(), 2u);

  const FlightResult r = fly(s, m.world);
  ASSERT_TRUE(r.success) << r.failure_detail;
  ASSERT_NE(r.minClearance(), nullptr);
  EXPECT_GT(r.minClearance()->min_m, s.success.min_clearance_m);
  ASSERT_TRUE(r.route);
  ASSERT_EQ(r.route->legs.size(), 3u);
  EXPECT_EQ(r.route->legs_done, 3);
  for (std::size_t k = 0; k < 3; ++k) {
    const Waypoint& w = s.mission.waypoints[k];
    const LegResult& leg = r.route->legs[k];
    EXPECT_TRUE(leg.reached) << k;
    ASSERT_TRUE(leg.closest_m);
    EXPECT_LE(*leg.closest_m, w.tolerance_m) << k;
    // Dwell, from the log: the time within tolerance while the leg is flown is at least the
    // dwell asked for (to a logged row's period).
    const double from_s = k == 0 ? 0.0 : plan.legs[k - 1].departure_s;
    const double to_s = k + 1 < 3 ? plan.legs[k].departure_s : r.sim_time_s;
    const double row_s = 1.0 / s.sim.log_hz;
    double within_s = 0.0;
    for (const LogRow& row : r.log) {
      if (row.t_s >= from_s && row.t_s < to_s && (row.p_W - w.p_W).norm() <= w.tolerance_m) {
        within_s += row_s;
      }
    }
    EXPECT_GE(within_s + row_s, w.dwell_s) << k;
    EXPECT_GE(leg.dwell_done_s + 1e-9, w.dwell_s) << k;
    EXPECT_NEAR(leg.dwell_done_s, within_s, 2 * row_s) << k;
  }
  // The first waypoint's yaw is held at the end of its dwell.
  const double yaw_at_s = plan.legs[0].departure_s - 0.2;
  for (const LogRow& row : r.log) {
    if (std::abs(row.t_s - yaw_at_s) < 0.5 / s.sim.log_hz) {
      EXPECT_NEAR(row.rpy_rad.z(), M_PI / 2, 0.02);
    }
  }
  // The second leg is flown at its waypoint's speed limit.
  double top_mps = 0.0;
  for (const LogRow& row : r.log) {
    if (row.t_s > plan.legs[0].departure_s && row.t_s < plan.legs[1].arrival_s) {
      top_mps = std::max(top_mps, row.v_W.norm());
    }
  }
  EXPECT_LT(top_mps, 1.5 * 1.05);
  EXPECT_GT(top_mps, 1.5 * 0.8);
}

// A small yard for the waypoints flown through: a block between the start and the first
// waypoint, then four turns of 45 degrees, a waypoint on a straight line (the leg to it at
// 1.5 m/s), a dwell and a last one. `pass_dwell_s`: the dwell at the waypoints without one (0:
// flown through; a millisecond: each a stop, as every waypoint was before).
std::string throughMission(const testing::TempDir& dir, const std::string& pass_dwell_s) {
  dir.write(
      "yard.yaml",
      "world:\n  name: yard\n  bounds: {min: [0, 0, 0], max: [40, 40, 10]}\n"
      "  ground: {height: 0}\n  objects:\n"
      "    - {name: block, class: building, box: {size: [6, 6, 8]}, position: [20, 10, 4]}\n");
  const std::string d = "dwell_s: " + pass_dwell_s;
  return dir.write("through.yaml",
                   "scenario:\n  name: through\n  world: yard.yaml\n  mission:\n"
                   "    type: waypoints\n    start: [3, 10, 2]\n    waypoints:\n"
                   "      - {p: [32, 10, 2], " +
                       d +
                       "}\n"
                       "      - {p: [37, 15, 2], " +
                       d +
                       "}\n"
                       "      - {p: [37, 25, 2], " +
                       d +
                       "}\n"
                       "      - {p: [32, 30, 2], " +
                       d +
                       "}\n"
                       "      - {p: [20, 30, 2], speed_mps: 1.5, " +
                       d +
                       "}\n"
                       "      - {p: [8, 30, 2], dwell_s: 2}\n"
                       "      - {p: [8, 22, 2]}\n"
                       "  planner: {type: astar, resolution: 0.5, safety_radius: 0.6}\n"
                       "  trajectory: {max_speed: 2.5, max_accel: 2.0}\n"
                       "  sim: {max_time: 120, seed: 1}\n"
                       "  success: {goal_tolerance: 0.5, min_clearance: 0.3}\n");
}

// Distance from p_W to the yard's block (an axis-aligned box), m.
double blockDistance_m(const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d lo(17, 7, 0), hi(23, 13, 8);
  return (p_W - p_W.cwiseMax(lo).cwiseMin(hi)).norm();
}

TEST(Waypoints, AWaypointWithoutADwellIsFlownThroughAtSpeedWithinItsTolerance) {
  const testing::TempDir dir;
  const CompiledMission m = compileMission(throughMission(dir, "0"));
  const Scenario& s = m.scenario;
  const MissionPlan plan = planMission(s, *m.world);
  ASSERT_TRUE(plan.found()) << plan.collision_detail;
  ASSERT_EQ(plan.legs.size(), 7u);
  // The first leg goes round the block (the straight line runs through it).
  EXPECT_TRUE(straightCollides(m, s.mission.start_W, s.mission.waypoints[0].p_W));
  EXPECT_GT(plan.legs[0].path_W.size(), 2u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_TRUE(plan.legs[k].through_speed_mps) << k << ": " << plan.legs[k].stop;
    EXPECT_TRUE(plan.legs[k].stop.empty()) << k;
  }
  EXPECT_FALSE(plan.legs[5].through_speed_mps);  // the dwell
  EXPECT_FALSE(plan.legs[6].through_speed_mps);  // the last

  // Against the same legs each flown rest to rest (a millisecond's dwell at each): faster.
  const testing::TempDir stop_dir;
  const CompiledMission stopping = compileMission(throughMission(stop_dir, "0.001"));
  const MissionPlan stops = planMission(stopping.scenario, *stopping.world);
  ASSERT_TRUE(stops.found());
  EXPECT_LT(plan.trajectory().duration_s(), stops.trajectory().duration_s() - 2.0);

  // The reference keeps the planner's clearance from the block: the vehicle's centre at least
  // the inflation (safety radius plus the vehicle's) from it, less half a cell of the grid's
  // voxels, and no nearer than the legs flown rest to rest, less the smoother's quarter cell.
  const auto nearest_m = [](const planning::Trajectory& t) {
    double d_m = 1e300;
    for (double at_s = 0.0; at_s <= t.duration_s(); at_s += 0.01) {
      d_m = std::min(d_m, blockDistance_m(t.sample(at_s).p_W));
    }
    return d_m;
  };
  const double joined_m = nearest_m(plan.trajectory());

  EXPECT_GE(joined_m, planningInflation_m(s) - 0.5 * s.planner.resolution_m);
  EXPECT_GE(joined_m, nearest_m(stops.trajectory()) - 0.25 * s.planner.resolution_m);

  const FlightResult r = fly(s, m.world);
  ASSERT_TRUE(r.success) << r.failure_detail;
  ASSERT_TRUE(r.route);
  EXPECT_EQ(r.route->legs_done, 7);
  ASSERT_NE(r.minClearance(), nullptr);
  EXPECT_GT(r.minClearance()->min_m, s.success.min_clearance_m);
  const FlightResult r_stops = fly(stopping.scenario, stopping.world);
  ASSERT_TRUE(r_stops.success) << r_stops.failure_detail;
  EXPECT_LT(r.sim_time_s, r_stops.sim_time_s - 2.0);
  for (std::size_t k = 0; k < 7; ++k) {
    const Waypoint& w = s.mission.waypoints[k];
    const LegResult& leg = r.route->legs[k];
    ASSERT_TRUE(leg.closest_m) << k;
    EXPECT_LE(*leg.closest_m, w.tolerance_m) << k;
    // The flown speed where the vehicle comes nearest the waypoint.
    const double from_s = k == 0 ? 0.0 : plan.legs[k - 1].departure_s;
    const double to_s = k + 1 < 7 ? plan.legs[k].departure_s : r.sim_time_s;
    const LogRow* nearest = nullptr;
    for (const LogRow& row : r.log) {
      if (row.t_s < from_s || row.t_s > to_s) continue;
      if (!nearest || (row.p_W - w.p_W).norm() < (nearest->p_W - w.p_W).norm()) nearest = &row;
    }
    ASSERT_NE(nearest, nullptr) << k;
    const double asked_mps = w.speed_mps.value_or(s.trajectory.max_speed_mps);
    if (k < 5) {
      // Passed, not stopped: at the reference's speed there, the corners at a good share of
      // the speed asked (their curves within 0.8 of the tolerance), the waypoint on a straight
      // line at the speed asked.
      EXPECT_NEAR(nearest->v_W.norm(), *plan.legs[k].through_speed_mps, 0.05) << k;
      EXPECT_GT(nearest->v_W.norm(), (k == 4 ? 0.97 : 0.5) * asked_mps) << k;
      if (k >= 1 && k <= 3) {
        // A 45 degree corner rounded by the smoother's 3 m (within 0.8 of the tolerance: no
        // tighter): the curve passes 3 x 2 sin(pi / 8) / 6 from it.
        EXPECT_NEAR(*leg.closest_m, std::sin(M_PI / 8), 0.003) << k;
      }
      if (k == 4) {
        // On the straight line at 1.5 m/s: through the tolerance's diameter.
        EXPECT_LT(*leg.closest_m, 0.01);
        EXPECT_NEAR(leg.dwell_done_s, 2 * w.tolerance_m / 1.5, 0.01);
      }
    } else if (k == 5) {
      EXPECT_LT(nearest->v_W.norm(), 0.05);
      EXPECT_GE(leg.dwell_done_s + 1e-9, w.dwell_s);
    }
  }
}

TEST(Patrol, ThePatrolEndedByTheReserveReturnsHome) {
  const CompiledMission m = compileMission(kScenarios + "patrol_walled_yard.yaml");
  const Scenario& s = m.scenario;
  ASSERT_TRUE(s.mission.until_reserve);
  const FlightResult r = fly(s, m.world);
  ASSERT_TRUE(r.success) << r.failure_detail;
  ASSERT_TRUE(r.route);
  const RouteSummary& route = *r.route;
  EXPECT_TRUE(route.returned_home);
  ASSERT_TRUE(route.return_charge_pct);
  // Turned at the first control step at or below the reserve.
  EXPECT_LE(*route.return_charge_pct, 30.0);
  EXPECT_GT(*route.return_charge_pct, 29.9);
  ASSERT_TRUE(r.battery);
  EXPECT_LT(r.battery->remaining_pct, *route.return_charge_pct);
  // More than a lap, every leg before the interrupted one reached, none after it flown.
  EXPECT_GE(route.legs_done, 4);
  bool after = false;
  for (const LegResult& leg : route.legs) {
    if (after) {
      EXPECT_FALSE(leg.started) << leg.index;
    }
    if (leg.interrupted) after = true;
    if (leg.started && !leg.interrupted) {
      EXPECT_TRUE(leg.reached) << leg.index;
    }
  }
  EXPECT_TRUE(after);
  ASSERT_TRUE(route.home_closest_m);
  EXPECT_LE(*route.home_closest_m, s.success.goal_tolerance_m);
  EXPECT_LT((r.log.back().p_W - s.mission.start_W).norm(), s.success.goal_tolerance_m);
  ASSERT_NE(r.minClearance(), nullptr);
  EXPECT_GT(r.minClearance()->min_m, s.success.min_clearance_m);
}

TEST(Patrol, RepeatFliesTheLapsThenHome) {
  const CompiledMission m =
      compileMission(kScenarios + "patrol_walled_yard.yaml",
                     {{"mission.repeat", "2"}, {"mission.return_home_pct", "1"}});
  const FlightResult r = fly(m.scenario, m.world);
  ASSERT_TRUE(r.success) << r.failure_detail;
  ASSERT_TRUE(r.route);
  ASSERT_EQ(r.route->legs.size(), 7u);  // two laps of three, then home
  EXPECT_FALSE(r.route->returned_home);
  EXPECT_EQ(r.route->legs_done, 7);
  EXPECT_FALSE(r.route->legs.back().waypoint);
  EXPECT_EQ(r.route->legs[4].lap, 2);
  EXPECT_EQ(r.route->legs[4].waypoint, std::optional<std::size_t>(1));
}

// A lap after the first lasts at least its chords less the tolerances at top speed, plus its
// dwells: two waypoints 30 m apart (tolerance 0.5 m) at 3 m/s and a 1 s dwell each make
// 2 x (29 / 3 + 1) s; a 30 s flight and a top-speed stop of 3/2 + 2/5 s reach into lap
// 2 + floor(31.9 / 21.33) = 3, and one lap more is planned.
TEST(Patrol, TheLapsPlannedAreThoseThatCanBeginWithinTheFlight) {
  Mission m;
  m.type = MissionType::kPatrol;
  m.repeat = 10000;
  m.waypoints = {{{0, 0, 5}, std::nullopt, std::nullopt, 1.0, 0.5},
                 {{30, 0, 5}, std::nullopt, std::nullopt, 1.0, 0.5}};
  const TrajectoryParams t;  // 3 m/s, 2 m/s^2, 5 m/s^3
  EXPECT_EQ(patrolLapsToPlan(m, t, 30.0), 4);
  EXPECT_EQ(patrolLapsToPlan(m, t, 15.0), 3);  // 2 + floor(16.9 / 21.33) + 1
  m.repeat = 2;
  EXPECT_EQ(patrolLapsToPlan(m, t, 30.0), 2);
  // Waypoints within each other's tolerance and no dwell: a lap can take no time; every lap.
  m.repeat = 50;
  m.waypoints = {{{0, 0, 5}, std::nullopt, std::nullopt, 0.0, 0.5},
                 {{0.5, 0, 5}, std::nullopt, std::nullopt, 0.0, 0.5}};
  EXPECT_EQ(patrolLapsToPlan(m, t, 30.0), 50);
}

// The laps past the time limit change nothing flown: the reference of 12 laps in a minute is,
// over that minute, the one of all 12 planned in a longer flight, to the bit.
TEST(Patrol, LapsPastTheTimeLimitAreNotPlannedAndWhatIsFlownIsTheSame) {
  const auto plan = [](const std::string& max_time) {
    const CompiledMission m =
        compileMission(kScenarios + "patrol_walled_yard.yaml",
                       {{"mission.repeat", "12"}, {"sim.max_time", max_time}});
    return std::make_pair(m.scenario, planMission(m.scenario, *m.world));
  };
  const auto [whole_s, whole] = plan("3000");
  const auto [short_s, cut] = plan("60");
  ASSERT_TRUE(whole.found());
  ASSERT_TRUE(cut.found());
  const int laps = patrolLapsToPlan(short_s.mission, short_s.trajectory, 60.0);
  EXPECT_LT(laps, 12);
  EXPECT_EQ(whole.legs.size(), 12u * 3u + 1u);
  EXPECT_EQ(cut.legs.size(), static_cast<std::size_t>(laps) * 3u + 1u);
  EXPECT_GT(cut.legs[static_cast<std::size_t>(laps - 1) * 3u].arrival_s, 60.0);
  for (double t_s = 0.0; t_s <= 60.0; t_s += 0.01) {
    ASSERT_EQ(whole.trajectory().sample(t_s).p_W, cut.trajectory().sample(t_s).p_W) << t_s;
  }
}

// A patrol until the reserve whose waypoints are all flown through: its laps are far faster than
// their legs planned one by one (16 waypoints 4.1 m apart round the walled pen, each leg alone a
// stop and a start), and the reference still lasts past sim.max_time, so only the reserve or the
// time limit ends the patrol.
TEST(Patrol, AFlownThroughPatrolUntilTheReserveOutlastsTheFlight) {
  uavsim::testing::TempDir dir;
  std::string waypoints;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * M_PI * k / 16.0;
    waypoints += "      - {p: [" + std::to_string(20.0 + 10.5 * std::cos(a)) + ", " +
                 std::to_string(20.0 + 10.5 * std::sin(a)) + ", 10]}\n";
  }
  const std::string file = dir.write("patrol.yaml", R"(scenario:
  name: patrol_through
  world: )" + kScenarios + R"(../worlds/walled_yard.yaml
  vehicle: {preset: f450, battery: {capacity_mah: 1500}}
  mission:
    type: patrol
    start: [6, 6, 2]
    repeat: until_reserve
    waypoints:
)" + waypoints + R"(  planner: {type: astar, resolution: 0.5, safety_radius: 0.6}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  sim: {max_time: 200, seed: 1}
)");
  const CompiledMission m = compileMission(file);
  const MissionPlan plan = planMission(m.scenario, *m.world);
  ASSERT_TRUE(plan.found());
  // Counted from the legs planned one by one (a lap of 67 s or more against the 34 s flown),
  // the reference ended at 197.5 s.
  EXPECT_GT(plan.trajectory().duration_s(), 200.0);
}

TEST(ReturnHome, AGotoTurnsHomeAtTheGivenCharge) {
  // A long goto with a small pack: at 95 % the vehicle turns back to the start.
  const CompiledMission m =
      compileMission(kScenarios + "goto_straight.yaml",
                     {{"mission.return_home_pct", "97"}, {"vehicle.battery.capacity_mah", "1500"}});
  const FlightResult r = fly(m.scenario, m.world);
  ASSERT_TRUE(r.success) << r.failure_detail;
  ASSERT_TRUE(r.route);
  EXPECT_TRUE(r.route->returned_home);
  EXPECT_LT((r.log.back().p_W - m.scenario.mission.start_W).norm(),
            m.scenario.success.goal_tolerance_m);
}

TEST(InitialState, TheFlightStartsInTheGivenStateAndTheControllerBringsItBack) {
  const Eigen::Vector3d v0_W(1.5, -0.5, 0.3);
  const CompiledMission m =
      compileMission(kScenarios + "hover.yaml", {{"mission.initial.velocity.0", "1.5"},
                                                 {"mission.initial.velocity.1", "-0.5"},
                                                 {"mission.initial.velocity.2", "0.3"},
                                                 {"mission.initial.rpy_deg.0", "5"},
                                                 {"mission.initial.rpy_deg.1", "-3"},
                                                 {"mission.initial.rpy_deg.2", "30"},
                                                 {"mission.initial.rates.0", "20"},
                                                 {"success.goal_tolerance", "0.05"},
                                                 {"success.settle_time", "3"}});
  const Scenario& s = m.scenario;
  {
    const MissionPlan plan = planMission(s, *m.world);
    Flight flight(s, plan.trajectory(), planningSummary(plan), m.world);
    EXPECT_EQ(flight.data().x.v_W, v0_W);
    EXPECT_EQ(flight.data().estimate.v_W, v0_W);
    EXPECT_NEAR(flight.data().x.omega_B.x(), 20.0 * M_PI / 180.0, 1e-15);
  }
  const FlightResult r = fly(s, m.world);
  ASSERT_TRUE(r.success) << r.failure_detail;
  ASSERT_FALSE(r.log.empty());
  const LogRow& first = r.log.front();
  EXPECT_EQ(first.t_s, 0.0);
  EXPECT_EQ(first.v_W, v0_W);
  EXPECT_NEAR(first.rpy_rad.x(), 5.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(first.rpy_rad.y(), -3.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(first.rpy_rad.z(), 30.0 * M_PI / 180.0, 1e-12);
  // The vehicle coasts away from the start before the controller stops it, brings it back and
  // the speed decays to nothing.
  double farthest_m = 0.0;
  for (const LogRow& row : r.log)
    farthest_m = std::max(farthest_m, (row.p_W - s.mission.start_W).norm());
  EXPECT_GT(farthest_m, 0.1);
  double late_speed_mps = 0.0;
  for (const LogRow& row : r.log) {
    if (row.t_s > 8.0) late_speed_mps = std::max(late_speed_mps, row.v_W.norm());
  }
  EXPECT_LT(late_speed_mps, 0.05 * v0_W.norm());
  // The yaw is held where it started (the reference starts at the initial yaw).
  EXPECT_NEAR(r.log.back().rpy_rad.z(), 30.0 * M_PI / 180.0, 0.01);
}

class RouteErrors : public ::testing::Test {
 protected:
  std::string errorOf(const std::string& mission) {
    dir_.write(
        "w.yaml",
        "world:\n  name: w\n  bounds: {min: [0, 0, 0], max: [40, 40, 15]}\n"
        "  ground: {height: 0}\n  objects:\n"
        "    - {name: block, class: building, box: {size: [4, 4, 10]}, position: [20, 20, 5]}\n");
    try {
      loadMission(
          dir_.write("s.yaml", "scenario:\n  name: r\n  world: w.yaml\n  mission:\n" + mission));
    } catch (const LoadError& e) {
      return e.what();
    }
    return "no error";
  }
  uavsim::testing::TempDir dir_;
};

TEST_F(RouteErrors, BadWaypointsAreRefusedWithFileLineAndKey) {
  const std::string head = "    type: waypoints\n    start: [5, 5, 2]\n";
  EXPECT_THAT(errorOf(head + "    waypoints: []\n"), HasSubstr("at least one waypoint"));
  EXPECT_THAT(errorOf(head), HasSubstr("missing required key 'waypoints'"));
  EXPECT_THAT(
      errorOf(head + "    waypoints:\n      - {p: [1, 2]}\n"),
      HasSubstr("s.yaml:8:13: error: scenario.mission.waypoints.0.p: expected a sequence of 3"));
  EXPECT_THAT(
      errorOf(head + "    waypoints:\n      - {p: [30, 30, 2]}\n      - {p: [50, 30, 2]}\n"),
      HasSubstr("outside the world bounds"));
  EXPECT_THAT(
      errorOf(head + "    waypoints:\n      - {p: [30, 30, 2]}\n      - {p: [20, 20, 2]}\n"),
      HasSubstr("inside building 'block'"));
  const std::string inside =
      errorOf(head + "    waypoints:\n      - {p: [30, 30, 2]}\n      - {p: [20, 20, 2]}\n");
  EXPECT_THAT(inside, HasSubstr("s.yaml:9:13: error: scenario.mission.waypoints.1.p: "));
  EXPECT_THAT(errorOf(head + "    waypoints:\n      - {p: [30, 30, 2], dwell_s: -1}\n"),
              HasSubstr("dwell_s"));
  EXPECT_THAT(errorOf(head + "    waypoints:\n      - {p: [30, 30, 2], speed: 1}\n"),
              HasSubstr("speed"));
  EXPECT_THAT(errorOf(head + "    repeat: 2\n    waypoints:\n      - {p: [30, 30, 2]}\n"),
              HasSubstr("only read for mission type patrol"));
  EXPECT_THAT(errorOf("    type: goto\n    start: [5, 5, 2]\n    goal: [30, 30, 2]\n"
                      "    waypoints:\n      - {p: [30, 30, 2]}\n"),
              HasSubstr("only read for mission types waypoints and patrol"));
  std::string many = head + "    waypoints:\n";
  for (int k = 0; k < 1001; ++k) many += "      - {p: [30, 30, 2]}\n";
  EXPECT_THAT(errorOf(many), HasSubstr("at most 1000"));
  EXPECT_THAT(errorOf("    type: patrol\n    start: [5, 5, 2]\n    repeat: until_reserve\n"
                      "    waypoints:\n      - {p: [30, 30, 2]}\n"),
              HasSubstr("no error"));
  EXPECT_THAT(errorOf("    type: patrol\n    start: [5, 5, 2]\n    repeat: 0\n"
                      "    waypoints:\n      - {p: [30, 30, 2]}\n"),
              HasSubstr("mission.repeat"));
  // Laps that take no time (every waypoint at one point) cannot be bounded by the flight's: 11
  // waypoints x 10,000 laps is more legs than a reference holds, refused before any is planned.
  std::string still = "    type: patrol\n    start: [5, 5, 2]\n    repeat: 10000\n    waypoints:\n";
  for (int k = 0; k < 11; ++k) still += "      - {p: [30, 30, 2]}\n";
  EXPECT_THAT(errorOf(still),
              HasSubstr("s.yaml:7:13: error: scenario.mission.repeat: waypoints x "
                        "the laps that can begin within sim.max_time is 110001 legs"));
}

TEST_F(RouteErrors, UntilReserveAndReturnHomeNeedABattery) {
  dir_.write("w.yaml", "world:\n  name: w\n  bounds: {min: [0, 0, 0], max: [40, 40, 15]}\n");
  const auto error = [&](const std::string& mission) {
    try {
      loadMission(dir_.write("s.yaml",
                             "scenario:\n  name: r\n  world: w.yaml\n"
                             "  vehicle: {battery: none}\n  mission:\n" +
                                 mission));
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("    type: patrol\n    start: [5, 5, 2]\n    repeat: until_reserve\n"
                    "    waypoints:\n      - {p: [30, 30, 2]}\n"),
              HasSubstr("needs a battery"));
  EXPECT_THAT(error("    type: goto\n    start: [5, 5, 2]\n    goal: [30, 30, 2]\n"
                    "    return_home_pct: 20\n"),
              HasSubstr("needs a battery"));
}

}  // namespace route_test
}  // namespace uavsim::sim
