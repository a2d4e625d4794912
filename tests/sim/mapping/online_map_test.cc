#include "sim/mapping/online_map.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <memory>
#include <sstream>

namespace uavsim::sim {
namespace {

planning::OccupancyGrid emptyGrid() {
  return planning::OccupancyGrid::fromBounds({0, 0, 0}, {10, 10, 5}, 0.5);
}

TEST(OnlineMap, HitsMarkCellsAndMissesClearThemWithTheRevisionCountingChanges) {
  OnlineMap map(emptyGrid());
  const planning::GridGeometry& g = map.occupancy().geometry();
  EXPECT_EQ(map.revision(), 0u);
  const Eigen::Vector3d origin(1.1, 1.1, 1.1);
  const Eigen::Vector3d hit(6.2, 1.1, 1.1);
  map.insertScan(origin, {hit}, {1});
  const Eigen::Vector3i cell = g.cellOf(hit);
  EXPECT_TRUE(map.occupancy().occupied(cell));
  EXPECT_EQ(map.occupancy().occupiedCount(), 1);
  ASSERT_EQ(map.revision(), 1u);
  ASSERT_EQ(map.changedSince(0).size(), 1u);
  EXPECT_EQ(map.changedSince(0)[0], g.flatIndex(cell));
  EXPECT_TRUE(map.changedSince(1).empty());
  // Rays through the cell to a farther end, free space only: OctoMap's log-odds (hit +0.85,
  // miss -0.41) clear it after three of them.
  int misses = 0;
  while (map.occupancy().occupied(cell) && misses < 10) {
    map.insertScan(origin, {Eigen::Vector3d(9.2, 1.1, 1.1)}, {0});
    ++misses;
  }
  EXPECT_EQ(misses, 3);
  EXPECT_EQ(map.revision(), 2u);
  EXPECT_EQ(map.occupancy().occupiedCount(), 0);
}

TEST(OnlineMap, ThePriorStaysOccupiedWhateverIsSensed) {
  planning::OccupancyGrid prior = emptyGrid();
  prior.setOccupied({12, 2, 2});  // x 6-6.5
  OnlineMap map(prior);
  EXPECT_TRUE(map.occupancy().occupied({12, 2, 2}));
  for (int i = 0; i < 20; ++i)
    map.insertScan({1.1, 1.1, 1.1}, {Eigen::Vector3d(9.2, 1.1, 1.1)}, {0});
  EXPECT_TRUE(map.occupancy().occupied({12, 2, 2}));
  EXPECT_EQ(map.revision(), 0u);
}

TEST(OnlineMap, SpaceOutsideTheGridIsNotMapped) {
  OnlineMap map(emptyGrid());
  map.insertScan({1.1, 1.1, 1.1}, {Eigen::Vector3d(14.2, 1.1, 1.1)}, {1});
  EXPECT_EQ(map.occupancy().occupiedCount(), 0);
  EXPECT_EQ(map.sensedOccupiedCount(), 0);
}

// A ray whose end lies beyond the octree's keys (a sensor mounted 1e6 m away) is skipped, and
// silently: OctoMap's ray casting wrote a warning to stderr for each (282,240 lines in one run).
TEST(OnlineMap, RaysBeyondTheOctreesKeysAreSkippedWithoutAWord) {
  OnlineMap map(emptyGrid());
  const Eigen::Vector3d near(9.2, 1.1, 1.1);
  ::testing::internal::CaptureStderr();
  map.insertScan({1.1, 1.1, 1.1}, {Eigen::Vector3d(1e6, 1.1, 1.1), near}, {0, 1});
  map.insertScan({-1e6, 1.1, 1.1}, {near}, {0});  // the origin beyond them
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(map.occupancy().occupied(map.occupancy().geometry().cellOf(near)));
}

TEST(OnlineMap, TheSavedMapReadsBackWithOctoMapsOwnReader) {
  planning::OccupancyGrid prior = emptyGrid();
  prior.setOccupied({2, 3, 4});
  OnlineMap map(prior);
  map.insertScan({1.1, 1.1, 1.1}, {Eigen::Vector3d(6.2, 1.1, 1.1), Eigen::Vector3d(1.1, 7.3, 1.1)},
                 {1, 1});
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "uavsim_online_map_test.bt";
  ASSERT_TRUE(map.writeBinary(path.string()));
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(path.string()));
  std::filesystem::remove(path);
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.5);
  int occupied = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
    occupied += tree.isNodeOccupied(*it);
  EXPECT_EQ(occupied, 3);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(6.2, 1.1, 1.1), Eigen::Vector3d(1.1, 7.3, 1.1),
                                   Eigen::Vector3d(1.25, 1.75, 2.25)}) {
    const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
    ASSERT_NE(node, nullptr);
    EXPECT_TRUE(tree.isNodeOccupied(node));
  }
  // A free cell the rays crossed.
  const octomap::OcTreeNode* free_node = tree.search(3.2, 1.1, 1.1);
  ASSERT_NE(free_node, nullptr);
  EXPECT_FALSE(tree.isNodeOccupied(free_node));
}

// The bytes are OctoMap's own writer's, and writing them says nothing on stderr (Debian's
// liboctomap printed " done." for each, --quiet or not).
TEST(OnlineMap, TheSavedMapIsOctoMapsOwnFileWrittenWithoutAWord) {
  OnlineMap map(emptyGrid());
  map.insertScan({1.1, 1.1, 1.1}, {Eigen::Vector3d(6.2, 1.1, 1.1)}, {1});
  ::testing::internal::CaptureStderr();
  const std::string bytes = map.binary();
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  octomap::OcTree tree(0.1);
  std::istringstream in(bytes);
  ASSERT_TRUE(tree.readBinary(in));
  std::ostringstream again;
  ::testing::internal::CaptureStderr();
  ASSERT_TRUE(tree.writeBinaryConst(again));
  ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(again.str(), bytes);
}

}  // namespace
}  // namespace uavsim::sim
