// uavsim compare as a user runs it: two batches of one scenario family, paired or not,
// and the refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/apps/cli_harness.h"
#include "tests/sim/temp_files.h"

namespace {

using ::testing::HasSubstr;
using uavsim::testing::Outcome;
using uavsim::testing::slurp;

class CompareCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : {"w", "other"}) {
      dir_.write(std::string(name) + ".yaml",
                 "world: {name: " + std::string(name) +
                     ", bounds: {min: [0, 0, 0], max: [40, 40, 20]}, ground: {height: 0}}\n");
    }
    scenario("s.yaml", "w.yaml");
    scenario("elsewhere.yaml", "other.yaml");
  }
  void scenario(const std::string& file, const std::string& world) {
    dir_.write(
        file, "scenario:\n  name: cmp\n  world: " + world +
                  "\n  mission: {type: goto, start: [5, 5, 5], goal: [30, 30, 6]}\n"
                  "  planner: {type: astar, resolution: 1.0, safety_radius: 0.5}\n"
                  "  trajectory: {max_speed: 4.0, max_accel: 3.0}\n"
                  "  disturbances: {wind: {mean: [0.5, 0, 0]}}\n"
                  "  sim: {max_time: 30, physics_hz: 500, control_hz: 250, log_hz: 20}\n"
                  "  monte_carlo:\n    runs: 12\n    seed: 5\n"
                  "    variations: [{path: disturbances.wind.mean.1, uniform: [-2, 2]}]\n"
                  "    obstacles: {count: 3, class: tree, cylinder: {radius: 0.4, height: 10},\n"
                  "                region: {min: [10, 10, 5], max: [25, 25, 5]}, keep_clear: 3}\n");
  }
  Outcome run(const std::string& args) { return uavsim::testing::runUavsim(dir_.path(), args); }
  nlohmann::json json(const std::string& out) {
    return nlohmann::json::parse(slurp(dir_.path() / out / "compare.json"));
  }
  void batch(const std::string& out, const std::string& extra = "") {
    const Outcome o = run("batch s.yaml --jobs 2 -q --out " + out + " " + extra);
    ASSERT_EQ(o.exit_code, 0) << o.err;
  }
  uavsim::testing::TempDir dir_;
};

TEST_F(CompareCommandTest, SameSeedsAndObstaclesArePairedRunByRun) {
  batch("a");
  batch("slow", "--set trajectory.max_speed=2");
  const Outcome o = run("compare a slow --out c");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("success: A "));
  EXPECT_THAT(o.out, HasSubstr("wrote c/compare.html"));
  const nlohmann::json j = json("c");
  EXPECT_EQ(j["paired"], true) << j["pairing"];
  EXPECT_EQ(j["a"]["runs"], 12);
  EXPECT_EQ(j["family"]["world"], "w");
  const nlohmann::json& t = j["metrics"]["flight.energy_wh"];
  EXPECT_EQ(t["test"]["name"], "wilcoxon_signed_rank");
  // Half the speed, a longer flight and more energy in every run: all 12 differences
  // positive, V = 1 + ... + 12 = 78, the exact two-sided p = 2 / 2^12.
  EXPECT_GT(t["median_difference"].get<double>(), 0.0);
  EXPECT_EQ(t["test"]["statistic"], 78.0);
  EXPECT_EQ(t["test"]["exact"], true);
  EXPECT_DOUBLE_EQ(t["test"]["p_value"].get<double>(), 2.0 / 4096.0);
  EXPECT_LE(t["median_difference_ci95"][0].get<double>(), t["median_difference"].get<double>());
  EXPECT_THAT(slurp(dir_.path() / "c" / "compare.html"), HasSubstr("<svg"));
  // Deterministic: the same comparison writes the same numbers.
  ASSERT_EQ(run("compare a slow --out c2 -q").exit_code, 0);
  EXPECT_EQ(slurp(dir_.path() / "c" / "compare.json"), slurp(dir_.path() / "c2" / "compare.json"));
}

TEST_F(CompareCommandTest, OtherSeedsOrOtherObstaclesAreIndependentSamples) {
  batch("a");
  batch("seed6", "--seed 6");
  batch("two_trees", "--set monte_carlo.obstacles.count=2");
  ASSERT_EQ(run("compare a seed6 --out c -q").exit_code, 0);
  nlohmann::json j = json("c");
  EXPECT_EQ(j["paired"], false);
  EXPECT_THAT(j["pairing"].get<std::string>(), HasSubstr("base seeds differ (5 and 6)"));
  EXPECT_EQ(j["metrics"]["flight.sim_time_s"]["test"]["name"], "mann_whitney_u");
  ASSERT_EQ(run("compare a two_trees --out d -q").exit_code, 0);
  j = json("d");
  EXPECT_EQ(j["paired"], false);
  EXPECT_THAT(j["pairing"].get<std::string>(), HasSubstr("other random obstacles"));
}

TEST_F(CompareCommandTest, RefusesOtherFamiliesAndUnfinishedBatches) {
  batch("a");
  ASSERT_EQ(run("batch elsewhere.yaml -q --out o").exit_code, 0);
  Outcome o = run("compare a o");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("o: error: is not of the same scenario family as a: world 'other'"));
  ASSERT_EQ(run("batch s.yaml -q --out g --set mission.goal.0=20").exit_code, 0);
  o = run("compare a g");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("mission goto from (5, 5, 5) to (20, 30, 6) here"));
  o = run("compare a nothing");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("nothing: error: is not a batch output folder"));
  // A batch cut short: its runs.csv without the last rows.
  std::filesystem::copy(dir_.path() / "a", dir_.path() / "cut");
  const std::string csv = slurp(dir_.path() / "cut" / "runs.csv");
  std::ofstream(dir_.path() / "cut" / "runs.csv")
      << csv.substr(0, csv.find('\n', csv.size() / 2) + 1);
  o = run("compare a cut");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("cut: error: holds an unfinished batch"));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "out" / "compare"));
}

}  // namespace
