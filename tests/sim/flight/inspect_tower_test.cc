// inspect_tower flown and measured: the pattern planned from the camera's footprint covers a
// tower it was not tuned on, with the default camera and with a 20 MP, 30 degree zoom.
#include <gtest/gtest.h>

#include <string>

#include "sim/flight/flight.h"
#include "sim/mission/mission_geometry.h"
#include "tests/sim/temp_files.h"

namespace uavsim::sim {
namespace {

// A 2 x 2 x 12 m mast alone in a yard.
FlightResult flyRoundMast(const std::string& camera) {
  testing::TempDir dir;
  dir.write("w.yaml", R"(world:
  name: yard
  bounds: {min: [0, 0, 0], max: [60, 60, 40]}
  ground: {height: 0.0}
  objects:
    - {name: mast, class: tower, box: {size: [2, 2, 12]}, position: [30, 30, 6]}
)");
  const Scenario s = loadMission(dir.write("s.yaml",
                                           "scenario:\n  name: mast\n  world: w.yaml\n"
                                           "  vehicle: {payload: {camera: " +
                                               camera +
                                               "}}\n  mission: {type: inspect_tower, "
                                               "start: [15, 30, 3], tower: mast, "
                                               "standoff: 5}\n  sim: {max_time: 900}\n"));
  return fly(s);
}

void expectCovered(const FlightResult& r) {
  EXPECT_TRUE(r.success) << r.failure_detail;
  ASSERT_TRUE(r.inspection);
  ASSERT_EQ(r.inspection->per_target.size(), 1u);
  const TargetCoverage& mast = r.inspection->per_target.front();
  // Seen counts only at a GSD of at most inspection.gsd_mm (3 mm by default).
  EXPECT_GE(mast.coverage, 0.90);
  ASSERT_TRUE(mast.gsd_mm_p95);
  EXPECT_LE(*mast.gsd_mm_p95, 3.0);
  std::printf("[ figures ] mast coverage %.3f, GSD p50 %.2f mm, p95 %.2f mm, %.0f s flown\n",
              mast.coverage, mast.gsd_mm_p50.value_or(0.0), *mast.gsd_mm_p95, r.sim_time_s);
}

TEST(InspectTower, TheDefaultCameraCoversAMastAtThreeMillimetres) {
  expectCovered(flyRoundMast("{gimbal: {point_at: nearest_unseen}}"));
}

TEST(InspectTower, AWideCameraCoversItToo) {  // DJI's Zenmuse X4S: fewer, wider levels
  expectCovered(flyRoundMast(
      "{resolution: [5472, 3648], hfov_deg: 73.74, gimbal: {point_at: nearest_unseen}}"));
}

// A lattice of the tests' own (tests/sim/towers/), flown to the end with the default camera and
// covered at 3 mm: in view of more than the mast's few faces, the aim at the nearest unseen
// sample it has in view (not one behind a member) and levels a footprint apart take the
// coverage from 0.88 to 0.92 round the yard's lattice (docs/inspection.md).
void expectLatticeCovered(const std::string& file, const std::string& tower) {
  const FlightResult r = fly(loadMission(std::string(UAVSIM_SOURCE_DIR) + "/" + file));
  EXPECT_TRUE(r.success) << r.failure_detail;
  EXPECT_EQ(r.failure, Failure::kNone);
  ASSERT_TRUE(r.inspection);
  const TargetCoverage& lattice = r.inspection->per_target.front();
  EXPECT_EQ(lattice.name, tower);
  EXPECT_GE(lattice.coverage, 0.90);
  ASSERT_TRUE(lattice.gsd_mm_p95);
  EXPECT_LE(*lattice.gsd_mm_p95, 3.0);
  std::printf("[ figures ] %s coverage %.3f, GSD p50 %.2f mm, p95 %.2f mm, %.1f s flown\n",
              tower.c_str(), lattice.coverage, lattice.gsd_mm_p50.value_or(0.0),
              *lattice.gsd_mm_p95, r.sim_time_s);
}

// The project's lattice at 0.6 scale, yawed 30 deg, with a feed conductor, at 4 m.
TEST(InspectTower, AYawedLatticeIsFlownToTheEndAndCovered) {
  expectLatticeCovered("tests/sim/towers/lattice_yard_inspection.yaml", "mast");
}

// Stretched to 1.3 times its width, 0.75 times its height, yawed 60 deg, at 4 m.
TEST(InspectTower, ASquatBroadLatticeIsCovered) {
  expectLatticeCovered("tests/sim/towers/squat_lattice_inspection.yaml", "pylon");
}

}  // namespace
}  // namespace uavsim::sim
