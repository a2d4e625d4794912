#include "sim/sampling/sampling_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "planning/planner_factory.h"
#include "sim/sampling/exact_motion.h"
#include "tests/sim/sampling/u_trap.h"

namespace uavsim::sim {
namespace {

using planning::PlannerType;
using testing::UTrap;

constexpr auto kSamplingTypes = [] {
  std::array<PlannerType, std::size(kSamplingPlanners)> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = kSamplingPlanners[i].type;
  return out;
}();

planning::PlannerResult solveU(
    PlannerType type, std::int64_t iterations, std::uint64_t seed,
    const planning::PlannerTermination& stop = planning::PlannerTermination(),
    double time_limit_s = 60.0) {
  static const UTrap u;
  static const ClearanceMonitor::Geometry geometry(u.world);
  SamplingOptions options;
  options.iterations = iterations;
  options.time_limit_s = time_limit_s;  // by default the budget ends every search first
  const auto planner =
      makeSamplingPlanner(type, options, geometry, u.world.bounds, UTrap::kInflation_m);
  return planner->solve(planning::PlanningProblem::withoutGrid(u.start_W, u.goal_W, seed), stop);
}

TEST(SamplingPlanner, AnExpiredConditionStopsEveryPlannerAndANeverExpiringOneChangesNothing) {
  const auto expired = planning::PlannerTermination::at(planning::PlannerTermination::Clock::now());
  const auto in_an_hour = planning::PlannerTermination::after(std::chrono::hours(1));
  for (const PlannerType type : kSamplingTypes) {
    SCOPED_TRACE(std::string(plannerInfo(type).name));
    const planning::PlannerResult stopped = solveU(type, 300, 7, expired);
    EXPECT_EQ(stopped.status, planning::PlannerStatus::kStopped);
    EXPECT_TRUE(stopped.path_W.empty());
    const planning::PlannerResult plain = solveU(type, 300, 7);
    const planning::PlannerResult late = solveU(type, 300, 7, in_an_hour);
    EXPECT_EQ(late.status, plain.status);
    EXPECT_EQ(late.path_W, plain.path_W);
    EXPECT_EQ(late.iterations, plain.iterations);
  }
}

// A flag set by another thread ends a search that has neither an iteration budget nor a time
// limit within the test's time: with the best path found by then, or stopped without one.
TEST(SamplingPlanner, AFlagEndsASearchWithoutABudget) {
  std::atomic<bool> flag{false};
  std::thread setter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    flag = true;
  });
  const planning::PlannerResult r =
      solveU(PlannerType::kRrtStar, 0, 7, planning::PlannerTermination::when(flag), 3600.0);
  setter.join();
  EXPECT_TRUE(r.status == planning::PlannerStatus::kFound ||
              r.status == planning::PlannerStatus::kStopped)
      << toString(r.status);
  EXPECT_GT(*r.iterations, 0);
}

// Every point of the path, densely resampled, is clear of the walls by the inflation, checked
// with a monitor of its own (exhaustive: no bounds of the planner's checker involved).
double pathClearance_m(const std::vector<Eigen::Vector3d>& path_W) {
  static const UTrap u;
  ClearanceMonitor monitor(u.world, UTrap::kInflation_m, ClearanceMonitor::Mode::kExhaustive);
  double min_m = 1e9;
  for (std::size_t i = 1; i < path_W.size(); ++i) {
    const int n = static_cast<int>(std::ceil((path_W[i] - path_W[i - 1]).norm() / 0.01));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector3d p_W = path_W[i - 1] + (path_W[i] - path_W[i - 1]) * k / n;
      min_m = std::min(min_m, *monitor.query(p_W, 0.0).clearance_m);
    }
  }
  return min_m;
}

TEST(UTrapGeometry, OptimumIsTheTautStringRoundTheNorthArm) {
  // Tangents 6.325 and 5.745 m, 1 + 9 m along the arm, 3.826 rad of arcs of 1 m.
  EXPECT_NEAR(UTrap::optimalLength_m(), 25.895, 0.005);
}

TEST(SamplingPlanner, EveryPlannerEscapesTheUTrap) {
  for (const PlannerType type : kSamplingTypes) {
    const planning::PlannerResult r = solveU(type, 1500, 7);
    SCOPED_TRACE(std::to_string(static_cast<int>(type)));
    ASSERT_TRUE(r.found());
    EXPECT_EQ((r.path_W.front() - UTrap().start_W).norm(), 0.0);
    EXPECT_EQ((r.path_W.back() - UTrap().goal_W).norm(), 0.0);
    // No path through the walls: never shorter than the optimum, clear everywhere (to the
    // advancement's step where it grazes a wall).
    EXPECT_GE(r.length_m, UTrap::optimalLength_m() - 1e-3);
    EXPECT_GE(pathClearance_m(r.path_W), -1e-3);
    EXPECT_GT(*r.nodes_expanded, 1);
    ASSERT_TRUE(r.first_solution_ms.has_value());
    EXPECT_LE(*r.first_solution_ms, r.time_ms);
    ASSERT_FALSE(r.cost_progress.empty());
    EXPECT_NEAR(r.cost_progress.back().cost_m, r.cost_m, 1e-6 * r.cost_m);
  }
}

TEST(SamplingPlanner, RrtStarAndBitStarConvergeToWithinFivePercentOfTheOptimum) {
  const double optimum_m = UTrap::optimalLength_m();
  for (const auto& [type, iterations] :
       {std::pair{PlannerType::kRrtStar, 6000}, std::pair{PlannerType::kBitStar, 40000}}) {
    const planning::PlannerResult r = solveU(type, iterations, 3);
    SCOPED_TRACE(std::to_string(static_cast<int>(type)));
    ASSERT_TRUE(r.found());
    EXPECT_LE(r.length_m, 1.05 * optimum_m);
    // The measured figures docs/planning.md quotes.
    const auto within = std::find_if(r.cost_progress.begin(), r.cost_progress.end(),
                                     [&](const auto& c) { return c.cost_m <= 1.05 * optimum_m; });
    std::cout << (type == PlannerType::kRrtStar ? "rrt_star" : "bit_star") << ": " << r.length_m
              << " m, " << 100.0 * (r.length_m / optimum_m - 1.0) << "% above the optimum "
              << optimum_m << " m after " << *r.iterations << " iterations, " << r.time_ms
              << " ms; first path " << *r.first_solution_ms << " ms, within 5% from "
              << (within == r.cost_progress.end() ? -1.0 : within->time_ms) << " ms\n";
    // The cost only improves.
    for (std::size_t i = 1; i < r.cost_progress.size(); ++i) {
      EXPECT_LE(r.cost_progress[i].cost_m, r.cost_progress[i - 1].cost_m);
      EXPECT_GE(r.cost_progress[i].time_ms, r.cost_progress[i - 1].time_ms);
    }
  }
}

TEST(SamplingPlanner, SameSeedSamePathAlsoAfterOtherPlansAndOnOtherThreads) {
  for (const PlannerType type : kSamplingTypes) {
    SCOPED_TRACE(std::to_string(static_cast<int>(type)));
    // A BIT* iteration is one edge of its queue, far less than an RRT* sample.
    const int budget = type == PlannerType::kBitStar ? 4000 : 400;
    const planning::PlannerResult a = solveU(type, budget, 11);
    solveU(type, 300, 5);  // advances OMPL's process-wide seed sequence
    planning::PlannerResult b, c;
    std::thread t1([&] { b = solveU(type, budget, 11); });
    std::thread t2([&] { c = solveU(type, budget, 12); });
    t1.join();
    t2.join();
    ASSERT_TRUE(a.found());
    EXPECT_EQ(a.path_W, b.path_W);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.nodes_expanded, b.nodes_expanded);
    EXPECT_NE(a.path_W, c.path_W);
  }
}

TEST(SamplingPlanner, BlockedEndsAreStatusesNotPaths) {
  const UTrap u;
  const ClearanceMonitor::Geometry geometry(u.world);
  const auto planner =
      makeSamplingPlanner(PlannerType::kRrtStar, {}, geometry, u.world.bounds, UTrap::kInflation_m);
  const Eigen::Vector3d in_wall_W(10.5, 5, 1);
  EXPECT_EQ(planner->solve(planning::PlanningProblem::withoutGrid(in_wall_W, u.goal_W)).status,
            planning::PlannerStatus::kStartBlocked);
  EXPECT_EQ(planner->solve(planning::PlanningProblem::withoutGrid(u.start_W, in_wall_W)).status,
            planning::PlannerStatus::kGoalBlocked);
  EXPECT_THROW(makeSamplingPlanner(PlannerType::kAstar, {}, geometry, u.world.bounds, 1.0),
               std::invalid_argument);
  EXPECT_THROW(planning::makePlanner(PlannerType::kRrtStar), std::invalid_argument);
}

TEST(SamplingPlanner, AStartAtTheGoalIsTheTrivialPathWithoutASearch) {
  const UTrap u;
  const ClearanceMonitor::Geometry geometry(u.world);
  for (const SamplingObjective objective :
       {SamplingObjective::kLength, SamplingObjective::kLengthClearance}) {
    SamplingOptions options;
    options.objective = objective;
    for (const PlannerType type : kSamplingTypes) {
      SCOPED_TRACE(std::to_string(static_cast<int>(type)));
      const auto planner =
          makeSamplingPlanner(type, options, geometry, u.world.bounds, UTrap::kInflation_m);
      // RRT* and Informed RRT* used to search their whole budget and report no path.
      const planning::PlannerResult r =
          planner->solve(planning::PlanningProblem::withoutGrid(u.start_W, u.start_W, 3));
      ASSERT_TRUE(r.found());
      EXPECT_EQ(r.path_W, (std::vector<Eigen::Vector3d>{u.start_W, u.start_W}));
      EXPECT_EQ(r.length_m, 0.0);
      EXPECT_EQ(r.cost_m, 0.0);
      EXPECT_EQ(r.nodes_expanded, 0);
      EXPECT_EQ(r.iterations, 0);
      ASSERT_TRUE(r.first_solution_ms.has_value());
      ASSERT_EQ(r.cost_progress.size(), 1u);
      EXPECT_EQ(r.cost_progress[0].cost_m, 0.0);
      // A blocked start stays a status.
      const Eigen::Vector3d in_wall_W(10.5, 5, 1);
      EXPECT_EQ(planner->solve(planning::PlanningProblem::withoutGrid(in_wall_W, in_wall_W)).status,
                planning::PlannerStatus::kStartBlocked);
    }
  }
}

// Six walls sealing the goal in, in a world 1e6 m wide: each random query moves the checker's
// monitor far, and its odometer soon passes the 1e7 m where its bounds used to round past their
// slack, pass motions through the walls and give every planner but PRM* a path into the box.
TEST(SamplingPlanner, NoPlannerFindsAPathIntoASealedBoxOfAWideWorld) {
  World world;
  world.name = "sealed_box";
  world.bounds = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1e6)};
  const auto wall = [](const std::string& name, const Eigen::Vector3d& centre,
                       const Eigen::Vector3d& size) {
    return WorldObject{name, ObjectClass::kBuilding, BoxShape{size},
                       Eigen::Isometry3d(Eigen::Translation3d(centre))};
  };
  world.objects = {
      wall("wx0", {14.5, 20, 20}, {1, 12, 12}), wall("wx1", {25.5, 20, 20}, {1, 12, 12}),
      wall("wy0", {20, 14.5, 20}, {12, 1, 12}), wall("wy1", {20, 25.5, 20}, {12, 1, 12}),
      wall("wz0", {20, 20, 14.5}, {12, 12, 1}), wall("wz1", {20, 20, 25.5}, {12, 12, 1})};
  const ClearanceMonitor::Geometry geometry(world);
  const double inflation_m = 0.86;
  SamplingOptions options;
  options.iterations = 1000;
  options.time_limit_s = 60.0;
  for (const PlannerType type : kSamplingTypes) {
    SCOPED_TRACE(std::to_string(static_cast<int>(type)));
    const auto planner = makeSamplingPlanner(type, options, geometry, world.bounds, inflation_m);
    const planning::PlannerResult r =
        planner->solve(planning::PlanningProblem::withoutGrid({5, 5, 5}, {20, 20, 20}, 1));
    EXPECT_EQ(planning::toString(r.status), "no_path") << r.path_W.size() << " points";
    EXPECT_TRUE(r.path_W.empty());
  }
}

TEST(ExactMotionChecker, AnswersDoNotDependOnHowFarItWasQueriedBefore) {
  const UTrap u;
  const ClearanceMonitor::Geometry geometry(u.world);
  const ExactMotionChecker checker(geometry, UTrap::kInflation_m, u.world.bounds, 0.05);
  ClearanceMonitor exact(geometry, UTrap::kInflation_m, ClearanceMonitor::Mode::kExhaustive);
  for (int k = 0; k < 40; ++k) {
    // Far jumps, as a planner's random samples make in a wide world, grow the odometer.
    checker.clearance_m({k % 2 == 0 ? 5e10 : -5e10, 5, 1});
    checker.clearance_m({k % 2 == 0 ? 5e10 : -5e10, 5, 1});
    // A point queried twice (a state check, then a motion's first step from it).
    const Eigen::Vector3d p_W(7.0 + 0.05 * k, 5.0 + 0.01 * k, 1);
    const double exact_m = *exact.query(p_W, 0.0).clearance_m;
    EXPECT_NEAR(checker.clearance_m(p_W), exact_m, 1e-9) << k;
    EXPECT_NEAR(checker.clearance_m(p_W), exact_m, 1e-9) << k;
    EXPECT_FALSE(checker.isMotionValid(p_W, u.goal_W)) << k;  // through the east wall
  }
}

TEST(ExactMotionChecker, StepsByTheClearanceAndNeverThroughAWall) {
  const UTrap u;
  const ClearanceMonitor::Geometry geometry(u.world);
  const ExactMotionChecker checker(geometry, UTrap::kInflation_m, u.world.bounds, 0.05);
  // Through the east wall: blocked, and the last valid point is where the sphere meets it.
  double fraction = -1.0;
  EXPECT_FALSE(checker.isMotionValid(u.start_W, u.goal_W, &fraction));
  const double x_m = u.start_W.x() + fraction * (u.goal_W.x() - u.start_W.x());
  EXPECT_LE(x_m, 10.0 - UTrap::kInflation_m + 1e-9);
  EXPECT_GT(x_m, 10.0 - UTrap::kInflation_m - 0.05);
  // Along the U's axis out of its mouth: clear; grazing the inflated wall exactly: clear.
  EXPECT_TRUE(checker.isMotionValid(u.start_W, {-1, 5, 1}));
  EXPECT_TRUE(checker.isMotionValid({3, 8, 1}, {9, 8, 1}));
  EXPECT_FALSE(checker.isMotionValid({3, 8.01, 1}, {9, 8.01, 1}));
  // Out of bounds is invalid.
  EXPECT_FALSE(checker.isMotionValid(u.start_W, {7, 5, 2.5}));
  // The shortcut keeps the ends and only removes corners a valid motion skips.
  const std::vector<Eigen::Vector3d> detour = {u.start_W, {4, 5, 1}, {-1, 5, 1}, {-1, 12, 1}};
  const std::vector<Eigen::Vector3d> shortcut = shortcutPath(checker, detour);
  ASSERT_EQ(shortcut.size(), 3u);
  EXPECT_EQ(shortcut[1], detour[2]);
}

}  // namespace
}  // namespace uavsim::sim
