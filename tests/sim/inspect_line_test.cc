// The inspect_line mission: the pass beside a power line, computed at load and flown.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/flight.h"
#include "sim/mission_geometry.h"
#include "sim/mission_planner.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"
#include "tests/sim/temp_files.h"

namespace uavsim::sim {
namespace {

using ::testing::HasSubstr;

// Two conductors 4 m apart (y = 23 and 27) from x = 10 to 40 at 15 m, sagging 1 m, and a
// post at the west end standing in the pass.
constexpr const char* kWorld = R"(world:
  name: lined
  bounds: {min: [0, 0, 0], max: [50, 50, 30]}
  ground: {height: 0}
  objects:
    - {name: post, class: tower, box: {size: [2, 2, 20]}, position: [10, 19, 10]}
  power_lines:
    - {name: line_a, from: [10, 25, 15], to: [40, 25, 15], sag: 1.0, radius: 0.015,
       conductors: 2, spacing: 4.0}
)";

class InspectLine : public ::testing::Test {
 protected:
  Scenario load(const std::string& mission) {
    dir_.write("w.yaml", kWorld);
    return loadMission(dir_.write("s.yaml",
                                  "scenario:\n  name: inspect\n  world: w.yaml\n"
                                  "  mission: {type: inspect_line, line: line_a, " +
                                      mission +
                                      "}\n  planner: {type: astar, resolution: 0.5, "
                                      "safety_radius: 0.5}\n  sim: {max_time: 90}\n"));
  }
  std::string errorOf(const std::string& mission) {
    try {
      load(mission);
    } catch (const LoadError& e) {
      return e.what();
    }
    return "no error";
  }
  testing::TempDir dir_;
};

TEST_F(InspectLine, ThePassRunsBesideTheOuterConductorOnTheStartsSideFromTheNearerEnd) {
  // Start south-east of the line: the pass is on the south side (y < 23), east to west.
  const Scenario s = load("start: [45, 5, 10], standoff: 4, height_offset: 1.5");
  const std::vector<Eigen::Vector3d>& track = s.mission.track_W;
  ASSERT_GE(track.size(), 20u);
  EXPECT_GT(track.front().x(), track.back().x());
  for (const Eigen::Vector3d& p : track) {
    EXPECT_NEAR(p.y(), 23.0 - 4.0, 1e-9);  // 4 m beyond the conductor at y = 23
    // 1.5 m above the conductor's catenary: 15 m at the towers, 14 m at mid-span.
    const double f = (p.x() - 10.0) / 30.0;
    EXPECT_GT(p.z(), 15.0 + 1.5 - 1.0 - 1e-6);
    EXPECT_LT(p.z(), 15.0 + 1.5 + 1e-6);
    EXPECT_NEAR(p.z(), 15.0 + 1.5 - 4.0 * f * (1.0 - f), 0.05) << p.x();  // near-parabolic
  }
  // The post at x = 10 (edge at x = 11, y 18..20) blocks the west end: the pass stops where
  // the vehicle would be safety_radius + radius = 0.86 m from it.
  EXPECT_GE(track.back().x(), 11.0 + 0.86);
  EXPECT_LT(track.back().x(), 11.0 + 0.86 + 1.1);  // the last station before it (about 1 m)
  EXPECT_EQ(s.mission.goal_W, track.back());
  EXPECT_EQ(missionGoal(s), track.front());
  // The east end is clear: the pass starts at the line's end.
  EXPECT_NEAR(track.front().x(), 40.0, 1e-9);
}

TEST_F(InspectLine, FliesThePassAtTheStandoff) {
  Scenario s = load("start: [45, 40, 10], standoff: 3, height_offset: 0");
  const FlightResult r = fly(s);
  ASSERT_TRUE(r.success) << r.failure_detail;
  EXPECT_LT((r.log.back().p_W - s.mission.track_W.back()).norm(), s.success.goal_tolerance_m);
  for (const ObjectClearance& c : r.clearance_per_object) {
    // North side: 3 m beyond the conductor at y = 27, at its height.
    if (c.name == "line_a") {
      EXPECT_NEAR(c.min_m, 3.0 - 0.36 - 0.015, 0.15);
    }
  }
}

TEST_F(InspectLine, APassThatCannotBeFlownIsRejectedAtLoad) {
  // Within the inflated line itself.
  EXPECT_THAT(errorOf("start: [45, 5, 10], standoff: 0.3, height_offset: 0"),
              HasSubstr("no clear inspection pass beside line 'line_a'"));
  // Out of the world: 30 m beside a line at y = 23 is y = -7.
  EXPECT_THAT(errorOf("start: [45, 5, 10], standoff: 30, height_offset: 0"),
              HasSubstr("no clear inspection pass"));
}

}  // namespace
}  // namespace uavsim::sim
