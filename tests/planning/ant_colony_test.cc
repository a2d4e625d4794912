#include "planning/ant_colony.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "planning/astar.h"
#include "planning/grid_moves.h"
#include "tests/planning/u_obstacle.h"
#include "tests/refusal_cases.h"

namespace uavsim::planning {
namespace ant_colony_test {

using u_obstacle::uShape;
const Eigen::Vector3i kStart = u_obstacle::kUStart;
const Eigen::Vector3i kGoal = u_obstacle::kUGoal;

// Each step is a legal move of the graph and no cell repeats.
void expectValidPath(const OccupancyGrid& grid, const std::vector<Eigen::Vector3i>& path,
                     const Eigen::Vector3i& start, const Eigen::Vector3i& goal) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), start);
  EXPECT_EQ(path.back(), goal);
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3i d = path[i] - path[i - 1];
    int move = -1;
    for (int m = 0; m < kMoveCount; ++m)
      if (gridMoves()[m].offset == d) move = m;
    ASSERT_GE(move, 0) << "step " << i << " is not a neighbour move";
    ASSERT_TRUE((legalMoves(grid, path[i - 1]) >> move) & 1u) << "illegal step " << i;
    for (size_t j = 0; j < i; ++j) ASSERT_NE(path[j], path[i]) << "cell revisited";
  }
}

double pathLength(const std::vector<Eigen::Vector3i>& path, double res) {
  double l = 0;
  for (size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).cast<double>().norm() * res;
  return l;
}

TEST(AntColony, FindsNearOptimalPathsAroundTheUShapedObstacle) {
  const OccupancyGrid grid = uShape();
  AStar astar(grid);
  const double optimum = astar.plan(kStart, kGoal).cost_m;
  const AntColony colony(grid);  // the paper's defaults
  int within = 0;
  for (uint64_t seed = 1; seed <= 100; ++seed) {
    const AntColonyResult r = colony.plan(kStart, kGoal, seed);
    if (!r.found()) continue;
    if (seed <= 3) expectValidPath(grid, r.path, kStart, kGoal);
    EXPECT_NEAR(r.length_m, pathLength(r.path, 1.0), 1e-9);
    if (r.length_m <= 1.10 * optimum) ++within;
  }
  EXPECT_GE(within, 95);
}

TEST(AntColony, SameSeedSamePathBitForBit) {
  const OccupancyGrid grid = uShape();
  const AntColony colony(grid);
  const AntColonyResult a = colony.plan(kStart, kGoal, 7);
  const AntColonyResult b = colony.plan(kStart, kGoal, 7);
  ASSERT_TRUE(a.found());
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.best_cost_per_iteration, b.best_cost_per_iteration);
  EXPECT_EQ(a.best_iteration, b.best_iteration);
  // The seed is used: another one takes another course.
  EXPECT_NE(colony.plan(kStart, kGoal, 8).best_cost_per_iteration, a.best_cost_per_iteration);
}

TEST(AntColony, StopsAfterStallIterationsAndReportsTheIterationOfTheBest) {
  const OccupancyGrid grid = uShape();
  AntColonyOptions o;
  o.iterations = 200;
  o.stall_iterations = 5;
  const AntColony colony(grid, o);
  const AntColonyResult r = colony.plan(kStart, kGoal, 3);
  ASSERT_TRUE(r.found());
  ASSERT_EQ(r.best_cost_per_iteration.size(), static_cast<size_t>(r.iterations));
  EXPECT_EQ(r.iterations, r.best_iteration + 5);
  EXPECT_EQ(r.best_cost_per_iteration.back(), r.cost);
  // The best so far never rises, and it reached its final value in best_iteration.
  for (size_t i = 1; i < r.best_cost_per_iteration.size(); ++i)
    EXPECT_LE(r.best_cost_per_iteration[i], r.best_cost_per_iteration[i - 1]);
  EXPECT_EQ(r.best_cost_per_iteration[r.best_iteration - 1], r.cost);
  if (r.best_iteration > 1) {
    EXPECT_GT(r.best_cost_per_iteration[r.best_iteration - 2], r.cost);
  }
  // Cost = L + omega / C, C the smallest distance of a path cell to an obstacle cell.
  double clearance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& c : r.path)
    clearance = std::min(clearance, colony.field().distance().distance_m(c));
  EXPECT_EQ(r.clearance_m, clearance);
  EXPECT_DOUBLE_EQ(r.cost, r.length_m + 1.0 / clearance);
}

TEST(AntColony, InTheOpenTheBestIsAShortestPath) {
  const OccupancyGrid grid(GridGeometry(Eigen::Vector3d::Zero(), 0.5, {12, 12, 12}));
  const AntColony colony(grid);
  const Eigen::Vector3i start(1, 2, 1), goal(10, 7, 4);
  const AntColonyResult r = colony.plan(start, goal, 1);
  ASSERT_TRUE(r.found());
  expectValidPath(grid, r.path, start, goal);
  EXPECT_NEAR(r.length_m, 0.5 * octileDistance_cells(start, goal), 1e-9);
}

TEST(AntColony, StatusesForBadEndsAndUnreachableGoals) {
  OccupancyGrid grid = uShape();
  const AntColony colony(grid);
  EXPECT_EQ(colony.plan({-1, 0, 0}, kGoal, 1).status, PlannerStatus::kStartOutside);
  EXPECT_EQ(colony.plan(kStart, {0, 22, 0}, 1).status, PlannerStatus::kGoalOutside);
  EXPECT_EQ(colony.plan({5, 10, 0}, kGoal, 1).status, PlannerStatus::kStartBlocked);
  EXPECT_EQ(colony.plan(kStart, {10, 13, 0}, 1).status, PlannerStatus::kGoalBlocked);
  const AntColonyResult same = colony.plan(kStart, kStart, 1);
  ASSERT_TRUE(same.found());
  EXPECT_EQ(same.path.size(), 1u);
  EXPECT_EQ(same.length_m, 0.0);
  // Close the U: no ant can leave, every ant dead-ends back to the start.
  for (int x = 5; x <= 16; ++x) grid.setOccupied({x, 8, 0});
  AntColonyOptions o;
  o.iterations = 3;
  const AntColonyResult none = AntColony(grid, o).plan(kStart, kGoal, 1);
  EXPECT_EQ(none.status, PlannerStatus::kNoPath);
  EXPECT_EQ(none.iterations, 3);
  EXPECT_EQ(none.ants_arrived, 0);
}

TEST(AntColony, RejectsBadOptions) {
  const OccupancyGrid grid = uShape();
  const auto with = [&](auto change) {
    AntColonyOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(AntColony(grid, with([](auto& o) { o.ants = 0; })), std::invalid_argument);
  EXPECT_THROW(AntColony(grid, with([](auto& o) { o.rho = 0.0; })), std::invalid_argument);
  EXPECT_THROW(AntColony(grid, with([](auto& o) { o.rho = 1.5; })), std::invalid_argument);
  EXPECT_THROW(AntColony(grid, with([](auto& o) { o.q = -1.0; })), std::invalid_argument);
  EXPECT_THROW(AntColony(grid, with([](auto& o) { o.beta = std::nan(""); })),
               std::invalid_argument);
  EXPECT_THROW(AntColony(grid, with([](auto& o) { o.field.repulsion_radius_m = 0.0; })),
               std::invalid_argument);
  // The ants of an iteration are a cost: at most kMaxAnts, refused by name.
  using uavsim::testing::validating;
  const uavsim::testing::RefusalCase ants[] = {
      {validating(AntColonyOptions{}, [](auto& o) { o.ants = 0; }), "ants"},
      {validating(AntColonyOptions{}, [](auto& o) { o.ants = AntColonyOptions::kMaxAnts + 1; }),
       "ants"},
      {validating(AntColonyOptions{}, [](auto& o) { o.ants = AntColonyOptions::kMaxAnts; }), ""},
  };
  uavsim::testing::expectRefusals(ants);
}

}  // namespace ant_colony_test
}  // namespace uavsim::planning
