#include "sim/mapping/online_map.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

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
  const std::string said = ::testing::internal::GetCapturedStderr();
#ifdef NDEBUG
  EXPECT_EQ(said, "");
#else
  // Without NDEBUG (the sanitizer build) OctoMap's headers print their OCTOMAP_DEBUG lines: only
  // that one is allowed.
  EXPECT_TRUE(said.empty() || (said.rfind("Writing ", 0) == 0 &&
                               said.find(" nodes to output stream...") + 26 == said.size()))
      << said;
#endif
  octomap::OcTree tree(0.1);
  std::istringstream in(bytes);
  ASSERT_TRUE(tree.readBinary(in));
  std::ostringstream again;
  ::testing::internal::CaptureStderr();
  ASSERT_TRUE(tree.writeBinaryConst(again));
  ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(again.str(), bytes);
}

// OctoMap's own insertion of a scan, the reference: computeUpdate's semantics (every cell a ray
// touches updated once, occupied where a hit ends, which wins over free) with its KeySets,
// computeRayKeys and updateNode, on the octree cells inside the grid.
class OctoMapReference {
 public:
  explicit OctoMapReference(const planning::OccupancyGrid& prior)
      : tree(prior.resolution_m()), size(prior.geometry().size()) {
    const double res = prior.resolution_m();
    tree.coordToKeyChecked(
        octomap::point3d(static_cast<float>(0.5 * res), static_cast<float>(0.5 * res),
                         static_cast<float>(0.5 * res)),
        k0);
    for (std::int64_t i = 0; i < prior.cellCount(); ++i) {
      if (prior.occupiedAt(i))
        tree.setNodeValue(keyOf(prior.geometry().cellFromFlat(i)), tree.getClampingThresMaxLog(),
                          true);
    }
  }
  octomap::OcTreeKey keyOf(const Eigen::Vector3i& c) const {
    return octomap::OcTreeKey(static_cast<octomap::key_type>(k0[0] + c.x()),
                              static_cast<octomap::key_type>(k0[1] + c.y()),
                              static_cast<octomap::key_type>(k0[2] + c.z()));
  }
  bool inGrid(const octomap::OcTreeKey& k) const {
    for (int i = 0; i < 3; ++i) {
      const int c = static_cast<int>(k[i]) - static_cast<int>(k0[i]);
      if (c < 0 || c >= size[i]) return false;
    }
    return true;
  }
  void insert(const Eigen::Vector3d& origin_W, const std::vector<Eigen::Vector3d>& end_W,
              const std::vector<std::uint8_t>& hit) {
    const auto point = [](const Eigen::Vector3d& p) {
      return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                              static_cast<float>(p.z()));
    };
    octomap::KeySet occupied;
    octomap::KeySet free;
    octomap::OcTreeKey k;
    for (std::size_t r = 0; r < end_W.size(); ++r) {
      if (hit[r] && tree.coordToKeyChecked(point(end_W[r]), k) && inGrid(k)) occupied.insert(k);
    }
    octomap::KeyRay ray;
    for (const Eigen::Vector3d& e : end_W) {
      if (!tree.computeRayKeys(point(origin_W), point(e), ray)) continue;
      for (const octomap::OcTreeKey& key : ray) {
        if (inGrid(key) && !occupied.count(key)) free.insert(key);
      }
    }
    for (const octomap::OcTreeKey& key : free) tree.updateNode(key, false, true);
    for (const octomap::OcTreeKey& key : occupied) tree.updateNode(key, true, true);
  }
  octomap::OcTree tree;
  Eigen::Vector3i size;
  octomap::OcTreeKey k0;
};

// Recorded scans (from a fixed generator: origins along a path that leaves the grid, beams in
// every direction, axis-parallel ones among them, hits and no-hits, ends on cell faces and
// outside the grid) into the map and into OctoMap itself: every cell's log-odds the same, bit for
// bit, and the saved .bt the same bytes as OctoMap's tree.
// Both walks of the rays: four at a time (where the processor has AVX2) and one by one.
class OnlineMapWalks : public ::testing::TestWithParam<bool> {};

TEST_P(OnlineMapWalks, TheMapIsOctoMapsCellForCellOnRecordedScans) {
  planning::OccupancyGrid prior = planning::OccupancyGrid::fromBounds({0, 0, 0}, {30, 20, 10}, 0.5);
  for (int x = 30; x < 34; ++x) {
    for (int z = 0; z < 12; ++z) prior.setOccupied({x, 20, z});
  }
  OnlineMap map(prior);
  map.walkRaysOneByOne(GetParam());
  OctoMapReference reference(prior);
  std::mt19937_64 random(2027);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(random() >> 11) * 0x1.0p-53;
  };
  for (int scan = 0; scan < 40; ++scan) {
    // From x = -3 to 33 (out of the grid at both ends) and up to z = 11 (above it).
    const Eigen::Vector3d origin(-3.0 + 0.9 * scan + 0.013, 4.0 + 0.2 * scan, 1.0 + 0.25 * scan);
    std::vector<Eigen::Vector3d> ends;
    std::vector<std::uint8_t> hits;
    for (int r = 0; r < 600; ++r) {
      Eigen::Vector3d d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      if (r % 50 == 0) d = Eigen::Vector3d::Unit(r / 50 % 3) * (r % 100 == 0 ? 1.0 : -1.0);
      d.normalize();
      double range = uniform(0.2, 30.0);
      // An end on a cell face, now and then.
      if (r % 7 == 0) range = std::max(0.5, std::round((origin + range * d).x() * 2.0) / 2.0);
      ends.push_back(origin + range * d);
      hits.push_back(uniform(0, 1) < 0.6 ? 1 : 0);
    }
    map.insertScan(origin, ends, hits);
    reference.insert(origin, ends, hits);
  }
  // And the ties of the traversal: from cell centres and corners along diagonals, where two or
  // three axes are crossed at once, to ends on cell faces and corners.
  for (int scan = 0; scan < 12; ++scan) {
    const Eigen::Vector3d origin =
        Eigen::Vector3d(4.25 + 2.0 * scan, 3.75 + scan, 1.25 + 0.5 * scan) +
        Eigen::Vector3d::Constant(scan % 2 == 0 ? 0.0 : 0.25);
    std::vector<Eigen::Vector3d> ends;
    std::vector<std::uint8_t> hits;
    for (int x = -2; x <= 2; ++x) {
      for (int y = -2; y <= 2; ++y) {
        for (int z = -1; z <= 1; ++z) {
          for (const double length : {3.0, 7.5, 11.0, 40.0}) {
            ends.push_back(origin + length * Eigen::Vector3d(x, y, z) / 2.0);
            hits.push_back((x + y + z + static_cast<int>(length)) % 3 == 0 ? 1 : 0);
          }
        }
      }
    }
    map.insertScan(origin, ends, hits);
    reference.insert(origin, ends, hits);
  }
  const planning::GridGeometry& g = prior.geometry();
  int observed = 0;
  int mismatches = 0;
  for (std::int64_t i = 0; i < g.cellCount(); ++i) {
    const octomap::OcTreeNode* node = reference.tree.search(reference.keyOf(g.cellFromFlat(i)));
    const float expected = node != nullptr ? node->getLogOdds() : 0.0f;
    observed += node != nullptr;
    mismatches += expected != map.logOddsAt(i);
    EXPECT_EQ(map.occupancy().occupiedAt(i), prior.occupiedAt(i) || expected > 0.0f);
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(observed, g.cellCount() / 4);
  reference.tree.updateInnerOccupancy();
  std::ostringstream bt;
  reference.tree.writeBinaryConst(bt);
  EXPECT_EQ(map.binary(), bt.str());
}

INSTANTIATE_TEST_SUITE_P(FourAtATimeAndOneByOne, OnlineMapWalks, ::testing::Values(false, true));

// Discretised insertion against OctoMap's own insertPointCloud(..., discretize = true)
// (computeDiscreteUpdate: one ray per distinct end cell, to its centre): dense scans of hits,
// many beams to a cell, from inside a grid they stay in. Every cell's log-odds the same.
TEST(OnlineMap, DiscretisedInsertionIsOctoMapsComputeDiscreteUpdate) {
  const planning::OccupancyGrid prior =
      planning::OccupancyGrid::fromBounds({0, 0, 0}, {30, 20, 10}, 0.5);
  OnlineMap map(prior);
  OctoMapReference reference(prior);
  std::mt19937_64 random(31);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(random() >> 11) * 0x1.0p-53;
  };
  std::size_t beams = 0;
  std::size_t distinct = 0;
  for (int scan = 0; scan < 8; ++scan) {
    const Eigen::Vector3d origin(5.0 + 2.0 * scan + 0.013, 8.0 + 0.3 * scan, 2.0 + 0.2 * scan);
    std::vector<Eigen::Vector3d> ends;
    octomap::Pointcloud cloud;
    octomap::KeySet end_cells;
    // Beams onto three walls of the grid's interior: far more beams than the cells they end in.
    for (int r = 0; r < 2000; ++r) {
      const double u = uniform(10.0, 20.0);
      const double v = uniform(2.0, 6.0);
      const Eigen::Vector3d e = r % 3 == 0   ? Eigen::Vector3d(29.7, 1.0 + 18.0 * v / 10.0, v)
                                : r % 3 == 1 ? Eigen::Vector3d(u, 19.6, v)
                                             : Eigen::Vector3d(u, 0.3, v);
      ends.push_back(e);
      cloud.push_back(static_cast<float>(e.x()), static_cast<float>(e.y()),
                      static_cast<float>(e.z()));
      end_cells.insert(reference.tree.coordToKey(cloud.back()));
    }
    beams += ends.size();
    distinct += end_cells.size();
    map.insertScan(origin, ends, std::vector<std::uint8_t>(ends.size(), 1), true);
    reference.tree.insertPointCloud(
        cloud,
        octomap::point3d(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                         static_cast<float>(origin.z())),
        -1.0, false, true);
  }
  EXPECT_LT(distinct, beams / 3);  // the case discretising is for
  const planning::GridGeometry& g = prior.geometry();
  int mismatches = 0;
  int occupied = 0;
  for (std::int64_t i = 0; i < g.cellCount(); ++i) {
    const octomap::OcTreeNode* node = reference.tree.search(reference.keyOf(g.cellFromFlat(i)));
    const float expected = node != nullptr ? node->getLogOdds() : 0.0f;
    mismatches += expected != map.logOddsAt(i);
    occupied += expected > 0.0f;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(occupied, 300);
}

}  // namespace
}  // namespace uavsim::sim
