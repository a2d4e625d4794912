#include "sim/mission/mission_geometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/load_error.h"
#include "tests/sim/mission/mission_load_error.h"
#include "tests/sim/temp_files.h"

namespace uavsim::sim {
namespace mission_geometry_test {

using ::testing::HasSubstr;

using mission_load_error::loadError;

TEST(MissionGeometry, LandingApproachIsCheckedAgainstTheWorld) {
  uavsim::testing::TempDir dir_;
  dir_.write("padded.yaml", R"(world:
  name: padded
  bounds: {min: [0, 0, 0], max: [40, 40, 10]}
  ground: {height: 0.0}
  landing_pads:
    - {name: pad_a, position: [20, 20, 0.0], size: [1.2, 1.2]}
)");
  const auto with = [](const std::string& extra) {
    return "scenario:\n  name: x\n  world: padded.yaml\n  mission: {type: land, start: [5, 5, 5], "
           "pad: pad_a" +
           extra + "}\n";
  };
  const auto errorOf = [&](const std::string& yaml) {
    return loadError(dir_.write("s.yaml", yaml));
  };
  const Scenario s = loadMission(dir_.write("ok.yaml", with(", approach_height: 4")));
  EXPECT_EQ(s.mission.approach_W, Eigen::Vector3d(20, 20, 4));
  EXPECT_THAT(errorOf(with(", approach_height: 0.3")),
              HasSubstr("the approach point must be at least 0.1 m above the touchdown height"));
  EXPECT_THAT(errorOf(with(", approach_height: 12")), HasSubstr("is outside the world bounds"));
  EXPECT_THAT(errorOf(with(", descent_speed: 0")),
              HasSubstr("scenario.mission.descent_speed: expected a speed in (0, 5] m/s, got 0"));
  EXPECT_THAT(errorOf(with(", approach_height: 2, goal: [1, 1, 1]")),
              HasSubstr("only read for mission type goto"));
}

TEST(MissionGeometry, StartOrGoalInsideAnInflatedObstacleNamesIt) {
  uavsim::testing::TempDir dir;
  dir.write("w.yaml", R"(world:
  name: w
  bounds: {min: [0, 0, 0], max: [60, 60, 30]}
  objects:
    - {name: wall, class: building, box: {size: [4, 30, 25]}, position: [30, 25, 12.5]}
)");
  const auto errorOf = [&](const std::string& start, const std::string& goal) -> std::string {
    const std::string f = dir.write("s.yaml",
                                    "scenario:\n  name: s\n  world: w.yaml\n  planner: "
                                    "{safety_radius: 1.0}\n  mission: {type: goto, "
                                    "start: " +
                                        start + ", goal: " + goal + "}\n");
    return loadError(f);
  };
  EXPECT_NO_THROW(loadMission(dir.write("ok.yaml",
                                        "scenario:\n  name: s\n  world: w.yaml\n  "
                                        "mission: {type: goto, start: [5, 10, 8], "
                                        "goal: [55, 30, 8]}\n")));
  // 1.2 m from the wall's face (x = 28): inside the 1 + 0.36 m inflation.
  EXPECT_THAT(errorOf("[5, 10, 8]", "[26.8, 30, 8]"),
              HasSubstr("scenario.mission.goal: [26.8, 30, 8] is inside building 'wall' inflated "
                        "by safety_radius + vehicle radius = 1.36 m (it is 1.2 m from it)"));
  EXPECT_THAT(errorOf("[30, 20, 8]", "[55, 30, 8]"),
              HasSubstr("scenario.mission.start: [30, 20, 8] is inside building 'wall' inflated "
                        "by safety_radius + vehicle radius = 1.36 m (it is 2 m inside the object "
                        "itself)"));
}

}  // namespace mission_geometry_test
}  // namespace uavsim::sim
