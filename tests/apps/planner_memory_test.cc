// The memory model of the grid searches (sim::InputLimits, sim::searchBytes: what the limits of
// the loader and of bench-planner refuse by) against the peak RSS of real searches: a goal sealed
// off in an open map, so that the search reaches every cell it can.
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "sim/scenario/input_limits.h"

namespace uavsim {
namespace {

using testing::Outcome;
using testing::runUavsim;
using testing::slurp;

class PlannerMemoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("uavsim_memory_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A map of n^3 free cells but the 26 around the goal, and one problem to that goal.
  void writeSealed(int n) {
    std::ofstream map(dir_ / "sealed.3dmap");
    map << "voxel " << n << " " << n << " " << n << "\n";
    const int g = n * 3 / 4;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (dx || dy || dz) map << g + dx << " " << g + dy << " " << g + dz << "\n";
    std::ofstream scen(dir_ / "sealed.3dmap.3dscen");
    scen << "version 1\nsealed.3dmap\n1 2 3 " << g << " " << g << " " << g << " 100.0 1.0\n";
    std::ofstream tiny(dir_ / "tiny.3dmap");
    tiny << "voxel 8 8 8\n1 1 1\n";
    std::ofstream tiny_scen(dir_ / "tiny.3dmap.3dscen");
    tiny_scen << "version 1\ntiny.3dmap\n0 0 0 7 7 7 12.12435565 1.0\n";
  }
  nlohmann::json bench(const std::string& map, const std::string& search) {
    const Outcome o = runUavsim(dir_, "bench-planner --map " + map + ".3dmap --scen " + map +
                                          ".3dmap.3dscen --search " + search + " --out " + map +
                                          "_" + search + " --quiet");
    EXPECT_EQ(o.exit_code, 0) << o.err;
    return nlohmann::json::parse(slurp(dir_ / (map + "_" + search) / "planner_bench.json"));
  }

  std::filesystem::path dir_;
};

TEST_F(PlannerMemoryTest, TheModelBoundsThePeakRssOfSearchesThatReachEveryCell) {
  const int n = 128;
  writeSealed(n);
  const double cells = double(n) * n * n;
  for (const std::string search : {"astar", "jps"}) {
    const double base_mb = bench("tiny", search)["peak_rss_mb"].get<double>();
    const nlohmann::json sealed = bench("sealed", search);
    ASSERT_EQ(sealed["solved"], 0) << search;
    const double used = (sealed["peak_rss_mb"].get<double>() - base_mb) * 1024 * 1024;
    // Everything reachable, as without a budget.
    const double model = sim::searchBytes(cells, search == "jps", true, 0);
    EXPECT_LE(used, model) << search << ": " << used / 1e6 << " MB used, model " << model / 1e6
                           << " MB";
    if (search == "astar") {
      // A node and a heap slot for every cell: the model is the cost, not a bound far above it.
      EXPECT_GE(used, 0.5 * model) << used / 1e6 << " MB used, model " << model / 1e6 << " MB";
    } else {
      // Its records for every cell reached exist.
      EXPECT_GE(sealed["cells_reached"]["max"].get<double>(), 0.9 * cells);
      EXPECT_GE(used, 8.0 * sealed["cells_reached"]["max"].get<double>())
          << used / 1e6 << " MB used";
    }
  }
}

TEST_F(PlannerMemoryTest, AMapWhoseSearchMayNeedMoreThanFourGigabytesIsRefusedBeforeItIsRead) {
  // 1.95e9 cells: jump point search may need 3.5 GB (it runs), A* 11.9 GB (refused).
  std::ofstream(dir_ / "big.3dmap") << "voxel 1250 1250 1250\n";
  std::ofstream(dir_ / "big.3dmap.3dscen") << "version 1\nbig.3dmap\n0 0 0 1 1 1 1.4142 1.0\n";
  const Outcome o = runUavsim(
      dir_, "bench-planner --map big.3dmap --scen big.3dmap.3dscen --search astar --out b");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("big.3dmap:1:1: error: --map: the map's grid of 2.0e9 cells and A* may need "
                       "about 11.9 GB"),
            std::string::npos)
      << o.err;
  EXPECT_LT(
      sim::searchBytes(1250.0 * 1250 * 1250, true, true, sim::InputLimits::kMaxAStarExpansions),
      sim::InputLimits::kMaxPlannerBytes);
  // Beyond 32-bit indices: refused whatever the search, --allow-large too.
  std::ofstream(dir_ / "huge.3dmap") << "voxel 2000 2000 1000\n";
  const Outcome huge = runUavsim(
      dir_, "bench-planner --map huge.3dmap --scen big.3dmap.3dscen --out h --allow-large");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_NE(huge.err.find("is above 2^31 - 1"), std::string::npos) << huge.err;
}

}  // namespace
}  // namespace uavsim
