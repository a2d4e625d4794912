#include "planning/movingai.h"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "planning/astar.h"
#include "planning/brick_grid.h"
#include "planning/jump_point_search.h"

namespace uavsim::planning {
namespace {

const std::string kData = std::string(UAVSIM_SHARED_DIR) + "/external/movingai3d/";

// Expects parsing `text` to fail on `line` with a message containing `words`.
template <typename Parse>
void expectParseError(Parse parse, const std::string& text, int line, const std::string& words) {
  try {
    parse(text, "test.3dmap");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const MovingAiParseError& e) {
    EXPECT_EQ(e.file(), "test.3dmap");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("test.3dmap:" + std::to_string(line) + ": error: ", 0),
              0u)
        << e.what();
  }
}

TEST(ParseMovingAiTest, ReadsAMap) {
  const OccupancyGrid grid =
      parseMovingAiMap("voxel 4 3 2\n0 0 0\r\n\n3 2 1\n  1 1 0  \n", "inline");
  EXPECT_EQ(grid.size(), Eigen::Vector3i(4, 3, 2));
  EXPECT_EQ(grid.resolution_m(), 1.0);
  EXPECT_EQ(grid.geometry().origin_W(), Eigen::Vector3d::Zero());
  EXPECT_EQ(grid.occupiedCount(), 3);
  EXPECT_TRUE(grid.occupied({3, 2, 1}));
  EXPECT_TRUE(grid.occupied({1, 1, 0}));
}

TEST(ParseMovingAiTest, MapErrorsNameTheLineAndWhatIsExpected) {
  const auto parse = [](const std::string& t, const std::string& f) { parseMovingAiMap(t, f); };
  expectParseError(parse, "", 0, "voxel X Y Z");
  expectParseError(parse, "\n\nvoxels 4 3 2\n", 3, "voxel X Y Z");
  expectParseError(parse, "voxel 4 3\n", 1, "voxel X Y Z");
  expectParseError(parse, "voxel 4 0 2\n", 1, "at least 1");
  expectParseError(parse, "voxel 4 x 2\n", 1, "integer");
  expectParseError(parse, "voxel 4 3 2\n0 0 0\n1 1\n", 3, "got 2 fields");
  expectParseError(parse, "voxel 4 3 2\n0 0 0\n1 1 1.5\n", 3, "'1.5'");
  expectParseError(parse, "voxel 4 3 2\n0 3 0\n", 2, "outside the map");
  expectParseError(parse, "voxel 4 3 2\n-1 0 0\n", 2, "outside the map");
  expectParseError(parse, "voxel 99999 99999 99999\n", 1, "too large");
}

TEST(ParseMovingAiTest, ReadsAScenario) {
  const MovingAiScenario s = parseMovingAiScenario(
      "version 1\nComplex.3dmap\n1 2 3 4 5 6 7.5 1.01\n\n9 8 7 6 5 4 3.25 1.1\n", "inline");
  EXPECT_EQ(s.map_name, "Complex.3dmap");
  ASSERT_EQ(s.problems.size(), 2u);
  EXPECT_EQ(s.problems[0].start, Eigen::Vector3i(1, 2, 3));
  EXPECT_EQ(s.problems[0].goal, Eigen::Vector3i(4, 5, 6));
  EXPECT_EQ(s.problems[0].optimal_cost, 7.5);
  EXPECT_EQ(s.problems[0].heuristic_ratio, 1.01);
  EXPECT_EQ(s.problems[1].line, 5);
}

TEST(ParseMovingAiTest, ScenarioErrorsNameTheLineAndWhatIsExpected) {
  const auto parse = [](const std::string& t, const std::string& f) {
    parseMovingAiScenario(t, f);
  };
  expectParseError(parse, "", 0, "version 1");
  expectParseError(parse, "version 2\nm.3dmap\n", 1, "unsupported scenario version");
  expectParseError(parse, "1 2 3 4 5 6 7 8\n", 1, "version 1");
  expectParseError(parse, "version 1\n", 1, "map's file name");
  expectParseError(parse, "version 1\nm.3dmap\n1 2 3 4 5 6 7\n", 3, "8 fields");
  expectParseError(parse, "version 1\nm.3dmap\n1 2 3 4 5 6 seven 1\n", 3, "optimal cost");
  expectParseError(parse, "version 1\nm.3dmap\n1 2 3 4 5 6 7 1\n1 2 -3 4 5 6 7 1\n", 4, ">= 0");
  expectParseError(parse, "version 1\nm.3dmap\n1 2 3 4 5 6 -7 1\n", 3, "optimal cost");
}

TEST(ParseMovingAiTest, MissingFileIsARuntimeError) {
  EXPECT_THROW(loadMovingAiMap(kData + "no_such.3dmap"), std::runtime_error);
  EXPECT_THROW(loadMovingAiScenario(kData + "no_such.3dmap.3dscen"), std::runtime_error);
}

// The published benchmark (Brewer and Sturtevant 2018): optimal costs for 26-connected moves
// of 1, sqrt 2 and sqrt 3 without corner cutting. Suites named MovingAi* so CI can choose.
template <typename Plan>
void expectOptimalWith(const std::string& map, const std::vector<size_t>& indices,
                       const MovingAiScenario& scenario, const Plan& plan) {
  int solved = 0;
  double worst = 0;
  for (size_t i : indices) {
    const MovingAiProblem& p = scenario.problems[i];
    const AStarResult r = plan(p);
    ASSERT_EQ(r.status, PlannerStatus::kFound) << map << " line " << p.line;
    const double error = std::abs(r.cost_m - p.optimal_cost);
    EXPECT_LE(error, 1e-4) << map << " line " << p.line << ": cost " << r.cost_m << ", published "
                           << p.optimal_cost;
    worst = std::max(worst, error);
    ++solved;
  }
  EXPECT_EQ(solved, static_cast<int>(indices.size()));
  ::testing::Test::RecordProperty("max_abs_cost_error", std::to_string(worst));
}

// Both searches, A* and jump point search (or jump point search only).
void expectOptimal(const std::string& map, const std::vector<size_t>& indices,
                   const MovingAiScenario& scenario, bool astar_too = true) {
  const OccupancyGrid grid = loadMovingAiMap(kData + map);
  if (astar_too) {
    AStar astar(grid);
    expectOptimalWith(map, indices, scenario,
                      [&](const MovingAiProblem& p) { return astar.plan(p.start, p.goal); });
  }
  const BrickGrid bricks(grid);
  JumpPointSearch jps(bricks);
  expectOptimalWith(map, indices, scenario,
                    [&](const MovingAiProblem& p) { return jps.plan(p.start, p.goal); });
}

std::vector<size_t> seededSample(size_t problems, size_t count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<bool> taken(problems, false);
  std::vector<size_t> sample;
  while (sample.size() < count) {
    const size_t i = rng() % problems;
    if (!taken[i]) {
      taken[i] = true;
      sample.push_back(i);
    }
  }
  return sample;
}

TEST(MovingAiBenchmarkTest, SimpleAllProblemsOptimal) {
  const MovingAiScenario scenario = loadMovingAiScenario(kData + "Simple.3dmap.3dscen");
  ASSERT_EQ(scenario.problems.size(), 10000u);
  std::vector<size_t> all(scenario.problems.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  expectOptimal("Simple.3dmap", all, scenario);
}

TEST(MovingAiBenchmarkTest, ComplexSeededSampleOptimal) {
  const MovingAiScenario scenario = loadMovingAiScenario(kData + "Complex.3dmap.3dscen");
  ASSERT_EQ(scenario.problems.size(), 10000u);
  // 1000 distinct problems drawn with a fixed seed (the benchmark's sample too).
  expectOptimal("Complex.3dmap", seededSample(scenario.problems.size(), 1000, 20240611), scenario);
}

// A map of 6.7e7 cells, mostly open: jump point search only (A* on it is in the benchmark).
TEST(MovingAiBenchmarkTest, Bc1SeededSampleOptimalWithJumpPointSearch) {
  const MovingAiScenario scenario = loadMovingAiScenario(kData + "BC1.3dmap.3dscen");
  ASSERT_EQ(scenario.problems.size(), 10000u);
  expectOptimal("BC1.3dmap", seededSample(scenario.problems.size(), 100, 7), scenario, false);
}

}  // namespace
}  // namespace uavsim::planning
