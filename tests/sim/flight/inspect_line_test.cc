// The inspect_line mission: the pass beside a power line, computed at load and flown.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "sim/flight/flight.h"
#include "sim/mission/mission_geometry.h"
#include "sim/mission/mission_planner.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/sortie_plan.h"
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
  uavsim::testing::TempDir dir_;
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

// A stretch: four towers, the line turning at t1, one phase each side 2.5 m from the towers'
// axis at 16 m, and a mast standing in the pass of span t1-t2 on its south side.
std::string stretchWorld() {
  const Eigen::Vector2d t[4] = {{0, 0}, {40, 0}, {80, 10}, {120, 10}};
  std::ostringstream w;
  w << "world:\n  name: stretch\n  bounds: {min: [-20, -40, 0], max: [140, 40, 35]}\n"
    << "  ground: {height: 0}\n  objects:\n";
  std::vector<Eigen::Vector2d> across;
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    if (k > 0) sum += (t[k] - t[k - 1]).normalized();
    if (k < 3) sum += (t[k + 1] - t[k]).normalized();
    sum.normalize();
    across.emplace_back(-sum.y(), sum.x());
    w << "    - {name: t" << k << ", class: tower, box: {size: [1, 6, 18]}, position: [" << t[k].x()
      << ", " << t[k].y() << ", 9], rpy_deg: [0, 0, "
      << std::atan2(-across[k].x(), across[k].y()) * 180.0 / 3.141592653589793 << "]}\n";
  }
  // The pass beside span t1-t2 on the south: 2.5 m + standoff 3 m right of the line.
  const Eigen::Vector2d mid = 0.5 * (t[1] + t[2]);
  const Eigen::Vector2d right =
      -(Eigen::Vector2d(-(t[2] - t[1]).y(), (t[2] - t[1]).x()).normalized());
  const Eigen::Vector2d mast = mid + 5.5 * right;
  w << "    - {name: mast, class: generic, box: {size: [1, 1, 40]}, position: [" << mast.x() << ", "
    << mast.y() << ", 20]}\n  power_lines:\n";
  for (int k = 0; k < 3; ++k) {
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector2d a = t[k] + side * 2.5 * across[k];
      const Eigen::Vector2d b = t[k + 1] + side * 2.5 * across[k + 1];
      w << "    - {name: c_s" << k << (side > 0 ? "_n" : "_s") << ", circuit: c, from: [" << a.x()
        << ", " << a.y() << ", 16], to: [" << b.x() << ", " << b.y() << ", 16], sag: 1}\n";
    }
  }
  return w.str();
}

class InspectStretch : public ::testing::Test {
 protected:
  Scenario load(const std::string& mission, const std::string& extra = "") {
    dir_.write("w.yaml", stretchWorld());
    return loadMission(
        dir_.write("s.yaml",
                   "scenario:\n  name: stretch\n  world: w.yaml\n"
                   "  mission: {type: inspect_line, start: [-10, -15, 3], circuit: c, standoff: 3, "
                   "height_offset: 1, " +
                       mission +
                       "}\n  planner: {type: astar, resolution: 0.5, safety_radius: 0.5}\n"
                       "  sim: {max_time: 400}\n" +
                       extra));
  }
  std::string errorOf(const std::string& mission, const std::string& extra = "") {
    try {
      load(mission, extra);
    } catch (const LoadError& e) {
      return e.what();
    }
    return "no error";
  }
  uavsim::testing::TempDir dir_;
};

TEST_F(InspectStretch, FliesTheWholeStretchRoundTheMastAndBackToTheTakeOffPoint) {
  const Scenario s = load("takeoff_points: [[130, -15, 3], [-10, -15, 3]]");
  ASSERT_EQ(s.mission.stretch.size(), 3u);
  ASSERT_EQ(s.mission.sorties.sorties.size(), 1u);  // 150 m of pass: one battery
  // The nearer take-off point: the stretch starts at t0, nearer the mission's start.
  EXPECT_EQ(s.mission.sorties.sorties[0].takeoff, 1);
  EXPECT_EQ(s.mission.start_W, Eigen::Vector3d(-10, -15, 3));
  EXPECT_EQ(s.mission.goal_W, s.mission.start_W);
  // The mast splits the pass in two pieces.
  ASSERT_EQ(s.mission.track_pieces.size(), 2u);
  const FlightResult r = fly(s);
  ASSERT_TRUE(r.success) << failureName(r.failure) << ": " << r.failure_detail;
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_LT((r.log.back().p_W - s.mission.start_W).norm(), s.success.goal_tolerance_m);
  // Every point of both pieces was flown past within 0.3 m: the pass, not a way beside it; but
  // where the path turns onto a piece or off it, which the smoother rounds, within two cells.
  for (const auto& [begin, end] : s.mission.track_pieces) {
    for (std::size_t k = begin; k < end; ++k) {
      const Eigen::Vector3d& p = s.mission.track_W[k];
      double nearest_m = 1e9;
      for (const LogRow& row : r.log) nearest_m = std::min(nearest_m, (row.p_W - p).norm());
      const bool joint = k == begin || k + 1 == end;
      EXPECT_LT(nearest_m, joint ? 2.0 * s.planner.resolution_m : 0.3)
          << k << ": " << p.transpose();
    }
  }
  // Clearance per conductor and span: the south phases 3 m off, less the vehicle's radius.
  int phases = 0;
  for (const ObjectClearance& c : r.clearance_per_object) {
    if (c.name.size() == 6 && c.name.substr(0, 3) == "c_s" && c.name.back() == 's') {
      if (c.name == "c_s1_s") {
        // The way round the mast passes between it and this phase, nearer than the standoff but
        // outside the planner's inflation (less half a cell).
        EXPECT_GT(c.min_m, s.planner.safety_radius_m - 0.5 * s.planner.resolution_m) << c.name;
        EXPECT_LT(c.min_m, std::hypot(3.0, 1.0) - 0.36) << c.name;
      } else {
        EXPECT_NEAR(c.min_m, std::hypot(3.0, 1.0) - 0.36, 0.25)
            << c.name << " at " << c.p_W.transpose();
      }
      ++phases;
    }
    if (c.name == "mast") {
      EXPECT_GT(c.min_m, 0.5) << "round the mast";
    }
  }
  EXPECT_EQ(phases, 3);
  ASSERT_TRUE(r.sortie);
  EXPECT_EQ(r.sortie->spans, 3);
  EXPECT_EQ(r.sortie->from_tower, "t0");
  EXPECT_EQ(r.sortie->to_tower, "t3");
}

TEST_F(InspectStretch, SortiesFromTheNearestTakeOffPointWithinTheBattery) {
  // A 900 mAh pack: about 90 s at 3 m/s; each sortie flies some spans and comes back.
  const std::string small = "  vehicle: {battery: {capacity_mah: 900}}\n";
  const Scenario s1 = load("takeoff_points: [[-10, -15, 3], [130, -15, 3]], sortie: 1", small);
  const SortiePlan& plan = s1.mission.sorties;
  ASSERT_GE(plan.sorties.size(), 2u);
  for (const Sortie& o : plan.sorties) EXPECT_GE(*o.reserve_pct, 20.0 - 1e-9);
  EXPECT_EQ(plan.sorties.front().takeoff, 0);
  EXPECT_EQ(plan.sorties.back().takeoff, 1);  // the far end: from the far take-off point
  // Sortie K flies its own spans from its own take-off point, in a world cropped to them.
  const int last = static_cast<int>(plan.sorties.size());
  const Scenario sk = load(
      "takeoff_points: [[-10, -15, 3], [130, -15, 3]], sortie: " + std::to_string(last), small);
  EXPECT_EQ(sk.mission.start_W, Eigen::Vector3d(130, -15, 3));
  const Sortie& o = plan.sorties.back();
  EXPECT_EQ(sk.mission.track_W.back(),
            sk.mission.stretch[static_cast<std::size_t>(o.last_span)].pass_W.back());
  EXPECT_LE(sk.world.bounds.min_W.x(), 30.0);
  // More reserve: a span too long for a sortie is flown in pieces, a piece's track starting and
  // ending at its points of the pass.
  bool pieces = false;
  for (int reserve = 25; reserve <= 85 && !pieces; reserve += 5) {
    const std::string mission =
        "takeoff_points: [[-10, -15, 3], [130, -15, 3]], reserve_pct: " + std::to_string(reserve);
    if (errorOf(mission, small) != "no error") break;
    const SortiePlan split = load(mission, small).mission.sorties;
    for (std::size_t k = 0; k < split.sorties.size(); ++k) {
      const Sortie& piece = split.sorties[k];
      if (piece.first_point == 0) continue;
      pieces = true;
      const Scenario sp = load(mission + ", sortie: " + std::to_string(k + 1), small);
      const std::vector<Eigen::Vector3d>& pass =
          sp.mission.stretch[static_cast<std::size_t>(piece.first_span)].pass_W;
      EXPECT_EQ(sp.mission.track_W.front(), pass[static_cast<std::size_t>(piece.first_point)]);
      EXPECT_LE(sp.mission.track_W.size(), sortiePass(sp.mission.stretch, piece).size());
      EXPECT_EQ(split.sorties[k - 1].last_point, piece.first_point);  // no gap, no overlap
    }
  }
  EXPECT_TRUE(pieces);
  // More reserve than the pack allows for a span, or a sortie that is not there: refused.
  EXPECT_THAT(errorOf("takeoff_points: [[-10, -15, 3]], reserve_pct: 90", small),
              HasSubstr("scenario.mission.takeoff_points: span 1 of the stretch (t0 to t1) needs"));
  EXPECT_THAT(errorOf("takeoff_points: [[-10, -15, 3], [130, -15, 3]], sortie: 99", small),
              HasSubstr("sorties (uavsim plan lists them); expected 1 to"));
  EXPECT_THAT(errorOf("line: c_s0_n"), HasSubstr("expected either 'line' (one span) or 'circuit'"));
  EXPECT_THAT(errorOf("reserve_pct: 100"), HasSubstr("a percentage in [0, 100)"));
}

}  // namespace
}  // namespace uavsim::sim
