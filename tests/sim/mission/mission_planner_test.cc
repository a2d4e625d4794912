#include "sim/mission/mission_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "planning/astar.h"
#include "planning/planner_factory.h"
#include "sim/base/random_streams.h"
#include "sim/mission/mission_geometry.h"
#include "sim/mission/world_grid.h"

namespace uavsim::sim {
namespace {

WorldObject box(const std::string& name, const Eigen::Vector3d& centre,
                const Eigen::Vector3d& size) {
  return {name, ObjectClass::kBuilding, BoxShape{size},
          Eigen::Isometry3d(Eigen::Translation3d(centre))};
}

// A U of full-height walls (nothing flies over them) open toward the start, which is inside it;
// the goal lies behind its base.
Scenario uWorld(PlannerType planner) {
  Scenario s;
  s.name = "u";
  s.world.name = "u";
  s.world.bounds = {Eigen::Vector3d(4, 8, 0), Eigen::Vector3d(36, 36, 6)};
  s.world.objects = {box("base", {20, 26, 3}, {16, 1, 6}), box("arm_w", {12.5, 20, 3}, {1, 13, 6}),
                     box("arm_e", {27.5, 20, 3}, {1, 13, 6})};
  s.mission.start_W = {20, 18, 3};
  s.mission.goal_W = {20, 34, 3};
  s.planner.type = planner;
  s.planner.resolution_m = 1.0;
  s.planner.safety_radius_m = 0.5;
  return s;
}

double curveClearance(const planning::UniformCubicBspline& c, const planning::DistanceField& f) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= c.spanCount() * 100; ++i)
    m = std::min(m, f.interpolate_m(c.evaluate(i / 100.0)));
  return m;
}

TEST(MissionPlanner, ApfIsStuckInTheUAndSaysSo) {
  const MissionPlan plan = planMission(uWorld(PlannerType::kApf));
  EXPECT_EQ(plan.planner, "apf");
  EXPECT_FALSE(plan.found());
  EXPECT_EQ(plan.status, planning::PlannerStatus::kLocalMinimum);
  EXPECT_TRUE(plan.path_W.empty());
  EXPECT_THROW(plan.trajectory(), std::logic_error);
}

TEST(MissionPlanner, AntColoniesLeaveTheUWithSeededRepeatableSmoothPaths) {
  const Scenario s = uWorld(PlannerType::kApfAco);
  const WorldGrid grid =
      buildWorldGrid(s.world, 1.0, s.planner.safety_radius_m + s.vehicle.collision_radius_m);
  planning::AStar astar(grid.blocked);
  const double optimum = astar.planWorld(s.mission.start_W, s.mission.goal_W).cost_m;
  for (const PlannerType type : {PlannerType::kApfAco, PlannerType::kAco}) {
    Scenario t = s;
    t.planner.type = type;
    const MissionPlan plan = planMission(t);
    ASSERT_TRUE(plan.found()) << plan.planner;
    EXPECT_EQ(plan.planner, type == PlannerType::kApfAco ? "apf_aco" : "aco");
    ASSERT_TRUE(plan.iterations.has_value());
    EXPECT_GE(*plan.iterations, 1);
    EXPECT_EQ(plan.planner_seed, streamSeed(t.sim.seed, "planner"));
    ASSERT_FALSE(plan.best_cost_per_iteration.empty());
    // The grid path goes around an arm: at least the optimum.
    double grid_length = 0;
    for (size_t i = 1; i < plan.grid_path_W.size(); ++i)
      grid_length += (plan.grid_path_W[i] - plan.grid_path_W[i - 1]).norm();
    EXPECT_GE(grid_length, optimum - 1e-9);
    // In 3D the ants' grid paths wander between layers; shortcut and smoothed, what is flown is
    // close to the optimum.
    EXPECT_LE(grid_length, 1.5 * optimum);
    EXPECT_LE(plan.path_length_m, 1.05 * optimum);
    // The reference is the B-spline: it starts and ends exactly at the mission's ends, keeps the
    // grid path's clearance (less one cell), and its length is the one reported.
    const auto& reference = std::get<planning::BsplineTrajectory>(plan.reference);
    EXPECT_EQ(reference.sample(0).p_W, t.mission.start_W);
    EXPECT_EQ(reference.sample(reference.duration_s()).p_W, t.mission.goal_W);
    EXPECT_DOUBLE_EQ(plan.path_length_m, reference.length_m());
    EXPECT_EQ(plan.smoothed_W.front(), t.mission.start_W);
    EXPECT_EQ(plan.smoothed_W.back(), t.mission.goal_W);
    double grid_clearance = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : plan.grid_path_W)
      grid_clearance = std::min(grid_clearance, grid.distance.interpolate_m(p));
    EXPECT_GE(curveClearance(reference.curve(), grid.distance), grid_clearance - 1.0);
    if (type == PlannerType::kAco) continue;
    // Same scenario, same path; another run seed, another stream.
    const MissionPlan again = planMission(t);
    EXPECT_EQ(again.grid_path_W, plan.grid_path_W);
    EXPECT_EQ(again.best_cost_per_iteration, plan.best_cost_per_iteration);
    t.sim.seed = 2;
    EXPECT_NE(planMission(t).best_cost_per_iteration, plan.best_cost_per_iteration);
  }
}

TEST(MissionPlanner, SmoothingNoneFliesTheShortcutSegments) {
  Scenario s = uWorld(PlannerType::kAstar);
  s.trajectory.smoothing = Smoothing::kNone;
  const MissionPlan plan = planMission(s);
  ASSERT_TRUE(plan.found());
  EXPECT_TRUE(plan.smoothed_W.empty());
  EXPECT_FALSE(plan.smoothing.has_value());
  const auto& polyline = std::get<planning::PolylineTrajectory>(plan.reference);
  EXPECT_EQ(polyline.waypoints(), plan.path_W);
  double length = 0;
  for (size_t i = 1; i < plan.path_W.size(); ++i)
    length += (plan.path_W[i] - plan.path_W[i - 1]).norm();
  EXPECT_DOUBLE_EQ(plan.path_length_m, length);
  // The smoothed reference of the same plan is no longer than its polyline.
  s.trajectory.smoothing = Smoothing::kBspline;
  const MissionPlan smooth = planMission(s);
  EXPECT_LE(smooth.path_length_m, plan.path_length_m + 1e-9);
  EXPECT_EQ(smooth.path_W, plan.path_W);
}

TEST(MissionPlanner, StraightPlannerWithSmoothingIsTheMinimumTimeLine) {
  Scenario s = uWorld(PlannerType::kStraight);
  s.world.objects.clear();
  const MissionPlan plan = planMission(s);
  ASSERT_TRUE(plan.found());
  EXPECT_NEAR(plan.path_length_m, 16.0, 1e-12);
  const planning::Trajectory& t = plan.trajectory();
  EXPECT_EQ(t.sample(1e6).p_W, s.mission.goal_W);
  // Facing north (+y) means a quarter turn from the initial yaw 0 first.
  EXPECT_EQ(t.sample(0).yaw_rad, 0.0);
  EXPECT_NEAR(t.sample(t.duration_s()).yaw_rad, M_PI / 2, 1e-9);
}

// The mission planner reports what the scenario's planner, built by the factory from the
// scenario's own options, returns on the world grid's problem.
TEST(MissionPlanner, ReportsWhatThePlannerInterfaceReturns) {
  for (const PlannerType type : planning::kPlannerTypes) {
    Scenario s = uWorld(type);
    s.planner.apf_aco.ants = 8;
    const MissionPlan plan = planMission(s);
    const auto planner = planning::makePlanner(type, s.planner.astar, s.planner.apf_aco);
    SCOPED_TRACE(plan.planner);
    EXPECT_EQ(plan.planner, planner->name());
    planning::PlannerResult r;
    if (planner->needsGrid()) {
      const WorldGrid grid =
          buildWorldGrid(s.world, s.planner.resolution_m,
                         s.planner.safety_radius_m + s.vehicle.collision_radius_m);
      ASSERT_TRUE(plan.grid.has_value());
      EXPECT_EQ(*plan.grid, grid.blocked.geometry());
      r = planner->solve(planning::PlanningProblem(
          grid.blocked, s.mission.start_W, s.mission.goal_W, streamSeed(s.sim.seed, "planner")));
      EXPECT_EQ(plan.grid_path_W, r.path_W);
    } else {
      EXPECT_FALSE(plan.grid.has_value());
      r = planner->solve(
          planning::PlanningProblem::withoutGrid(s.mission.start_W, s.mission.goal_W));
      EXPECT_EQ(plan.path_W, r.path_W);
    }
    EXPECT_EQ(plan.status, r.status);
    EXPECT_EQ(plan.nodes_expanded, r.nodes_expanded);
    EXPECT_EQ(plan.iterations, r.best_iteration);
    EXPECT_EQ(plan.planner_seed, r.seed);
    EXPECT_EQ(plan.best_cost_per_iteration, r.best_cost_per_iteration);
  }
}

TEST(MissionPlanner, EndsOutsideTheGridAreStatuses) {
  Scenario s = uWorld(PlannerType::kApfAco);
  s.mission.goal_W = {20, 50, 3};
  EXPECT_EQ(planMission(s).status, planning::PlannerStatus::kGoalOutside);
  s.planner.type = PlannerType::kApf;
  s.mission.start_W = {-1, 0, 3};
  EXPECT_EQ(planMission(s).status, planning::PlannerStatus::kStartOutside);
}

// The shipped tower inspection at the default 1 m cells: the pass's pieces stop short of the
// conductors attached to the tower, and the join round each leaves a piece from a cell the grid
// cleared nearer than the piece's own; flown straight from the piece's end it passed 0.25 m under
// a conductor (the plan was refused), so the join keeps that cell's centre.
TEST(MissionPlanner, ATowersPassIsJoinedRoundItsConductorsOnACoarseGrid) {
  const CompiledMission m =
      compileMission(std::string(UAVSIM_SOURCE_DIR) + "/scenarios/tower_inspection.yaml",
                     {{"planner.resolution", "1.0"}});
  const MissionPlan plan = planMission(m.scenario, *m.world);
  EXPECT_TRUE(plan.found()) << plan.collision_detail;
  EXPECT_TRUE(plan.collision_detail.empty()) << plan.collision_detail;
}

}  // namespace
}  // namespace uavsim::sim
