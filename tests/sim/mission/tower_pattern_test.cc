#include "sim/mission/tower_pattern.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/mission/mission_geometry.h"
#include "sim/mission/mission_planner.h"
#include "sim/scenario/load_error.h"
#include "tests/sim/mission/mission_load_error.h"
#include "tests/sim/temp_files.h"

namespace uavsim::sim {
namespace tower_pattern_test {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

// A 2 x 2 x 20 m box tower standing at (30, 30), with a conductor attached 15 m up (where
// the helix passes east of it at a standoff of 6 m with the default camera).
constexpr char kWorld[] = R"(world:
  name: yard
  bounds: {min: [0, 0, 0], max: [60, 60, 40]}
  ground: {height: 0.0}
  objects:
    - {name: mast, class: tower, box: {size: [2, 2, 20]}, position: [30, 30, 10]}
    - {name: shed, class: building, box: {size: [4, 4, 4]}, position: [5, 5, 2]}
  power_lines:
    - {name: feed, from: [31, 30, 15], to: [59, 30, 15], sag: 0.0, radius: 0.015}
)";

std::string scenario(const std::string& mission, const std::string& camera = "{}") {
  return "scenario:\n  name: t\n  world: w.yaml\n  vehicle: {payload: {camera: " + camera +
         "}}\n  mission: " + mission + "\n  sim: {max_time: 3000}\n";
}

using mission_load_error::loadError;

// Horizontal distance from the box tower's section [29, 31]^2.
double fromMast_m(const Eigen::Vector3d& p_W) {
  const double dx = std::max(0.0, std::abs(p_W.x() - 30.0) - 1.0);
  const double dy = std::max(0.0, std::abs(p_W.y() - 30.0) - 1.0);
  return std::hypot(dx, dy);
}

// The levels are a footprint's height apart when the gimbal aims at what is unseen (the default
// on inspect_tower), half of it when the camera looks where it is told.
TEST(TowerPattern, LevelsAreAFootprintApartAndOrbitsKeepTheStandoff) {
  testing::TempDir dir;
  dir.write("w.yaml", kWorld);
  struct Case {
    double hfov_deg;
    std::string pointing;
    double spacing_of_height;
  };
  for (const Case& c :
       {Case{73.74, "", 1.0}, Case{30.0, "gimbal: {point_at: nearest_unseen}", 1.0},
        Case{30.0, "gimbal: {point_at: nearest_target}", 0.5}, Case{73.74, "mount: fixed", 0.5}}) {
    const double hfov_deg = c.hfov_deg;
    const std::string camera = "{resolution: [5472, 3648], hfov_deg: " + std::to_string(hfov_deg) +
                               (c.pointing.empty() ? "" : ", " + c.pointing) + "}";
    SCOPED_TRACE(camera);
    const Scenario s = loadScenario(dir.write(
        "s.yaml",
        scenario("{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: 6}", camera)));
    const WorldObject& mast = s.world.objects.front();
    const TowerPattern p =
        planTowerPattern(mast, 6.0, *s.camera, 2.0, s.mission.start_W, 0.0, 60.0);
    // The footprint's height on a facing surface at 6 m: H x 6 / f, f = (W / 2) / tan(hfov / 2).
    const double f_px = 2736.0 / std::tan(0.5 * hfov_deg * M_PI / 180.0);
    EXPECT_NEAR(p.footprint_m.y(), 3648.0 * 6.0 / f_px, 1e-9);
    EXPECT_NEAR(p.level_spacing_m, c.spacing_of_height * 3648.0 * 6.0 / f_px, 1e-9);
    ASSERT_GE(p.levels_z_m.size(), 2u);
    for (std::size_t k = 1; k < p.levels_z_m.size(); ++k) {
      EXPECT_NEAR(p.levels_z_m[k] - p.levels_z_m[k - 1], p.level_spacing_m, 1e-9);
    }
    // From half a spacing above the foot to the first level from which the top faces, 6 m in,
    // are within 60 deg of their normal: 6 / tan 60 deg above the top.
    const double view_z = 20.0 + 6.0 / std::sqrt(3.0);
    EXPECT_NEAR(topViewHeight_m(6.0, 60.0), view_z - 20.0, 1e-12);
    EXPECT_NEAR(p.levels_z_m.front(), 0.5 * p.level_spacing_m, 1e-9);
    EXPECT_GT(p.levels_z_m.back(), view_z);
    EXPECT_LE(p.levels_z_m.back() - p.level_spacing_m, view_z);
    // Every point of the helix is the standoff from the section.
    double nearest_m = 1e9, farthest_m = 0.0;
    for (const Eigen::Vector3d& q : p.path_W) {
      nearest_m = std::min(nearest_m, fromMast_m(q));
      farthest_m = std::max(farthest_m, fromMast_m(q));
    }
    EXPECT_NEAR(nearest_m, 6.0, 1e-6);
    EXPECT_NEAR(farthest_m, 6.0, 1e-6);
    const double perimeter_m = 8.0 + 2.0 * M_PI * 6.0;
    // A helix's turns climb a spacing each in a perimeter's length; the last turn is level.
    const double turn_m = std::hypot(perimeter_m, p.level_spacing_m);
    EXPECT_NEAR(p.length_m, (p.levels_z_m.size() - 1) * turn_m + perimeter_m,
                0.02 * p.length_m);  // chords of at most 1 m on the corner arcs
    // The speed: the frames of an orbit half a footprint's width apart at most.
    EXPECT_NEAR(p.speed_mps, std::min(2.0, 0.5 * 5472.0 * 6.0 / f_px * 2.0), 1e-9);
    // Orbits start on the start's side (west of the mast).
    EXPECT_LT(p.path_W.front().x(), 30.0 - 6.0);
    EXPECT_NEAR(p.path_W.front().y(), 30.0, 1.0);
  }
}

// Without the key the standoff is the one from which a face 2 d in from the orbit is resolved at
// gsd_mm seen at max_incidence_deg: range 2 d / sin i, GSD range / (f cos i); at least twice the
// planner's inflation. Given, it is what the file says.
TEST(TowerPattern, WithoutAStandoffOneFollowsFromTheCameraAndTheCriteria) {
  testing::TempDir dir;
  dir.write("w.yaml", kWorld);
  const std::string mission = "{type: inspect_tower, start: [10, 30, 3], tower: mast}";
  // The default camera: 5184 px across 30.54 deg.
  const double f_px = 2592.0 / std::tan(0.5 * 30.54 * M_PI / 180.0);
  const Scenario s = loadMission(dir.write("s.yaml", scenario(mission)));
  EXPECT_NEAR(s.mission.standoff_m, 3e-3 * f_px * std::sin(2.0 * M_PI / 3.0) / 4.0, 1e-9);
  EXPECT_NEAR(s.mission.standoff_m, 6.166, 1e-3);
  // At 6 mm and 45 deg: 6e-3 f / 4.
  const Scenario coarse = loadMission(dir.write(
      "coarse.yaml", scenario(mission) + "  inspection: {gsd_mm: 6, max_incidence_deg: 45}\n"));
  EXPECT_NEAR(coarse.mission.standoff_m, 6e-3 * f_px / 4.0, 1e-9);
  // A VGA camera would resolve 3 mm only within 0.2 m: twice the inflation instead.
  const Scenario vga = loadMission(
      dir.write("vga.yaml", scenario(mission, "{resolution: [640, 480], hfov_deg: 90}")));
  EXPECT_NEAR(vga.mission.standoff_m, 2.0 * planningInflation_m(vga), 1e-9);
  const Scenario given = loadMission(
      dir.write("given.yaml",
                scenario("{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: 6.5}")));
  EXPECT_EQ(given.mission.standoff_m, 6.5);
}

TEST(TowerPattern, TheMissionFliesRoundTheConductorAndBackToStart) {
  testing::TempDir dir;
  dir.write("w.yaml", kWorld);
  const Scenario s = loadMission(dir.write(
      "s.yaml", scenario("{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: 6}")));
  const Mission& m = s.mission;
  EXPECT_EQ(m.goal_W, m.start_W);
  EXPECT_TRUE(m.returns);
  // The feed at 15 m leaves the mast eastwards: the orbits near that height are cut there.
  EXPECT_GT(m.track_pieces.size(), 1u);
  const double inflation_m = planningInflation_m(s);
  for (const Eigen::Vector3d& p_W : m.track_W) {
    EXPECT_GE(fromMast_m(p_W), 6.0 - 1e-6);
    const bool east = p_W.x() > 31.0 && std::abs(p_W.y() - 30.0) < 1.0;
    if (east) {
      EXPECT_GT(std::abs(p_W.z() - 15), inflation_m);
    }
  }
  ASSERT_TRUE(m.pattern_speed_mps);
  EXPECT_LE(*m.pattern_speed_mps, s.trajectory.max_speed_mps);
}

TEST(TowerPattern, BadTowersAndStandoffsAreLocatedErrors) {
  testing::TempDir dir;
  dir.write("w.yaml", kWorld);
  dir.write("bare.yaml", R"(world:
  name: bare
  bounds: {min: [0, 0, 0], max: [60, 60, 40]}
  objects:
    - {name: shed, class: building, box: {size: [4, 4, 4]}, position: [5, 5, 2]}
)");
  const auto errorOf = [&](const std::string& mission, const std::string& world = "w.yaml") {
    std::string yaml = scenario(mission);
    yaml.replace(yaml.find("w.yaml"), 6, world);
    return loadError(dir.write("s.yaml", yaml));
  };
  EXPECT_THAT(errorOf("{type: inspect_tower, start: [10, 30, 3], tower: mst}"),
              MatchesRegex(".*s\\.yaml:5:[0-9]+: error: scenario\\.mission\\.tower: world 'yard' "
                           ".* has no tower named 'mst' \\(its towers: mast\\).*"));
  // The shed is not a tower.
  EXPECT_THAT(errorOf("{type: inspect_tower, start: [10, 30, 3], tower: shed}", "bare.yaml"),
              HasSubstr("has no tower named 'shed' (it has no object of class tower)"));
  EXPECT_THAT(errorOf("{type: inspect_tower, start: [10, 30, 3]}"),
              HasSubstr("scenario.mission: missing required key 'tower'"));
  EXPECT_THAT(errorOf("{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: 0}"),
              HasSubstr("scenario.mission.standoff: expected"));
  EXPECT_THAT(
      errorOf("{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: 1.2}"),
      MatchesRegex(".*s\\.yaml:5:[0-9]+: error: scenario\\.mission\\.standoff: a standoff "
                   "of 1\\.2 m would fly within safety_radius \\+ vehicle radius = 1\\.36 m "
                   "of tower 'mast'; expected more than 1\\.36 m.*"));
  // Beyond the bounds all round: nothing clear is left.
  EXPECT_THAT(errorOf("{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: 50}"),
              HasSubstr("scenario.mission.standoff: no clear orbit round tower 'mast'"));
  EXPECT_THAT(errorOf("{type: goto, start: [10, 30, 3], goal: [10, 40, 3], tower: mast}"),
              HasSubstr("scenario.mission.tower: only read for mission type inspect_tower"));
  EXPECT_THAT(errorOf("{type: goto, start: [10, 30, 3], goal: [10, 40, 3], standoff: 3}"),
              HasSubstr("only read for mission types inspect_line and inspect_tower"));
}

TEST(TowerPattern, APatternLongerThanMaxTimeIsRefused) {
  testing::TempDir dir;
  dir.write("w.yaml", kWorld);
  std::string yaml = scenario("{type: inspect_tower, start: [10, 30, 3], tower: mast}");
  yaml.replace(yaml.find("max_time: 3000"), 14, "max_time: 60");
  EXPECT_THAT(loadError(dir.write("s.yaml", yaml)),
              HasSubstr("more than sim.max_time = 60 s: raise sim.max_time, or the standoff"));
}

// The time the load checks is the time the reference takes: the pattern's pieces, flown as their
// own curves, are flown at the pattern's speed (the corner smoother's reference crawled round
// them), and the estimate falls short of the planned reference only by the legs' detours.
TEST(TowerPattern, ThePatternIsFlownAtItsSpeedInTheTimeTheLoadEstimates) {
  testing::TempDir dir;
  dir.write("w.yaml", kWorld);
  // The planner's default 1 m cells leave the pattern's first point no free cell to start from.
  // At 2 m/s (at 3 m/s the run-up's 4.3 m chord meets the 6 m orbit at a corner that holds the
  // pieces to 1.8 m/s: docs/inspection.md).
  const std::string mission =
      "{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: 6}\n"
      "  planner: {type: astar, resolution: 0.5}\n  trajectory: {max_speed: 2.0}";
  const Scenario s = loadMission(dir.write("s.yaml", scenario(mission)));
  const MissionPlan plan = planMission(s);
  ASSERT_TRUE(plan.found());
  const planning::Trajectory& reference = plan.trajectory();
  ASSERT_TRUE(s.mission.pattern_speed_mps);
  const double speed_mps = std::min(s.trajectory.max_speed_mps, *s.mission.pattern_speed_mps);
  // Of the time spent within 0.5 m of the standoff (on the pattern), at least 80 % at 0.95 of
  // its speed or more: the run-ups and stops of its pieces are the rest.
  int on_pattern = 0, at_speed = 0;
  for (double t = 0.0; t < reference.duration_s(); t += 0.1) {
    const planning::TrajectorySample r = reference.sample(t);
    if (std::abs(fromMast_m(r.p_W) - 6.0) > 0.5) continue;
    ++on_pattern;
    if (r.v_W.norm() >= 0.95 * speed_mps) ++at_speed;
  }
  ASSERT_GT(on_pattern, 0);
  EXPECT_GE(at_speed, 0.8 * on_pattern) << at_speed << " of " << on_pattern;
  // The estimate, from the refusal at a max_time of 1 s.
  std::string yaml = scenario(mission);
  yaml.replace(yaml.find("max_time: 3000"), 14, "max_time: 1");
  const std::string error = loadError(dir.write("short.yaml", yaml));
  const std::size_t at = error.find("takes about ");
  ASSERT_NE(at, std::string::npos) << error;
  const double estimate_s = std::stod(error.substr(at + 12));
  EXPECT_LE(estimate_s, reference.duration_s());
  EXPECT_GE(estimate_s, 0.9 * reference.duration_s());
  std::printf("[ figures ] estimated %.1f s, planned %.1f s, %d of %d samples at %.2f m/s\n",
              estimate_s, reference.duration_s(), at_speed, on_pattern, speed_mps);
}

// A narrow enough field would give billions of levels: refused from the estimate, before any is
// built (a 1e-6 degree field at 6 m is a 0.1 micrometre footprint).
TEST(TowerPattern, APatternTooLargeToBuildIsRefusedBeforeItIsBuilt) {
  testing::TempDir dir;
  dir.write("w.yaml", kWorld);
  const std::string yaml =
      scenario("{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: 6}",
               "{hfov_deg: 0.000001}");
  EXPECT_THAT(loadError(dir.write("s.yaml", yaml)),
              MatchesRegex(".*s\\.yaml:5:[0-9]+: error: scenario\\.mission\\.standoff: the "
                           "pattern round tower 'mast' would have about .* levels .*; expected at "
                           "most 2000 levels and 2e\\+06 points: raise the standoff or widen "
                           "the camera"));
  // Few levels, but each orbit a kilometre round: the standoff is what to lower.
  EXPECT_THAT(
      loadError(dir.write(
          "far.yaml", scenario("{type: inspect_tower, start: [10, 30, 3], tower: mast, standoff: "
                               "1e9}",
                               "{}"))),
      HasSubstr("points: lower the standoff (each orbit is its perimeter long)"));
}

}  // namespace tower_pattern_test
}  // namespace uavsim::sim
