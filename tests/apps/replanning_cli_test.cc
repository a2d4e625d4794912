// The shipped re-planning scenario as a user runs it: it flies around the trees it senses and
// writes the replanning block; --set turns re-planning off and the same flight collides.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/apps/cli_harness.h"
#include "tests/sim/temp_files.h"

namespace {

using uavsim::testing::Outcome;
using uavsim::testing::slurp;

const std::string kForest = std::string(UAVSIM_SOURCE_DIR) + "/scenarios/replan_forest.yaml";

TEST(ReplanningCli, TheShippedForestScenarioReplansAroundTheUnknownTreesAndReportsIt) {
  uavsim::testing::TempDir dir;
  const Outcome o = uavsim::testing::runUavsim(dir.path(), "run '" + kForest + "' --out r --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto s = nlohmann::json::parse(slurp(dir.path() / "r" / "summary.json"));
  EXPECT_EQ(s["success"], true) << s["failure"];
  EXPECT_TRUE(s["collisions"].empty());
  const auto& rp = s["replanning"];
  ASSERT_TRUE(rp.is_object());
  EXPECT_GE(rp["count"].get<int>(), 1);
  EXPECT_EQ(rp["replans"].size(), rp["attempts"].get<size_t>());
  EXPECT_GT(rp["extra_distance_m"].get<double>(), 0.0);  // the detours
  for (const auto& p : rp["replans"]) {
    EXPECT_GE(p["plan_time_ms"].get<double>(), 0.0);
    EXPECT_LE(p["plan_time_ms"].get<double>(), rp["plan_time_ms_max"].get<double>());
    EXPECT_EQ(p["start"].size(), 3u);
  }
  // The report marks where each re-plan started.
  EXPECT_NE(slurp(dir.path() / "r" / "report.html").find("re-plan start"), std::string::npos);
}

TEST(ReplanningCli, WithReplanningOffTheForestScenarioCollidesWithAnUnknownTree) {
  uavsim::testing::TempDir dir;
  const Outcome o = uavsim::testing::runUavsim(
      dir.path(), "run '" + kForest + "' --out r --quiet --set replanning.enabled=false");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto s = nlohmann::json::parse(slurp(dir.path() / "r" / "summary.json"));
  EXPECT_EQ(s["failure"], "collision");
  EXPECT_TRUE(s["replanning"].is_null());
  ASSERT_FALSE(s["collisions"].empty());
  EXPECT_EQ(s["collisions"][0]["object"].get<std::string>().rfind("unknown_", 0), 0u);
}

// Run 7 of the shipped re-planning batch, which once stalled: its re-plan at 15.4 s starts
// inside the inflation of a tree it sensed late, so the new path backs out and turns forward
// again, a corner of about 130 degrees. Flown as a curve at the speed its tip allows, the
// reference crawled at 2 cm/s for 30 s while the vehicle hovered (95.3 s in all); made a stop
// and a turn in place, the corner costs seconds.
TEST(ReplanningCli, ABatchRunThatOnceCrawledAfterAReplanFliesWithoutAStall) {
  uavsim::testing::TempDir dir;
  const std::string batch = std::string(UAVSIM_SOURCE_DIR) + "/scenarios/batch_replan.yaml";
  const Outcome o = uavsim::testing::runUavsim(
      dir.path(), "run '" + batch + "' --batch-run 7 --out r --quiet --no-scene");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto s = nlohmann::json::parse(slurp(dir.path() / "r" / "summary.json"));
  EXPECT_EQ(s["success"], true) << s["failure"];
  ASSERT_TRUE(s["replanning"].is_object());
  EXPECT_LE(s["replanning"]["stalled_s"].get<double>(), 2.0);
  // The batch's median flight is 47 s (docs/replanning.md); this run's detours cost a third more.
  EXPECT_LT(s["flight"]["sim_time_s"].get<double>(), 70.0);
}

}  // namespace
