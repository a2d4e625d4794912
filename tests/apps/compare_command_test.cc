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
  // The per-class clearance, re-planning, mapping and battery columns are compared too (the
  // random trees are near in every run), the machine's planning times flagged as timing.
  EXPECT_EQ(j["metrics"]["clearance.min_m_by_class.tree"]["a"]["count"], 12);
  EXPECT_EQ(j["metrics"]["battery.consumed_mah"]["b"]["count"], 12);
  for (const char* c : {"replanning.stalled_s", "mapping.scans"}) {
    EXPECT_TRUE(j["metrics"].contains(c)) << c;
  }
  EXPECT_EQ(j["metrics"]["replanning.plan_time_ms_max"]["timing"], true);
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

TEST_F(CompareCommandTest, BatchesFlownFromTwoFoldersCompareFromAThird) {
  // Each batch flown from a folder of its own, the scenario given relative to it.
  for (const char* folder : {"one", "two", "third"}) {
    std::filesystem::create_directories(dir_.path() / folder);
  }
  ASSERT_EQ(uavsim::testing::runUavsim(dir_.path() / "one", "batch ../s.yaml --jobs 2 -q --out a")
                .exit_code,
            0);
  ASSERT_EQ(uavsim::testing::runUavsim(dir_.path() / "two",
                                       "batch ../s.yaml --jobs 2 -q --out b "
                                       "--set trajectory.max_speed=2")
                .exit_code,
            0);
  const auto manifest = nlohmann::json::parse(slurp(dir_.path() / "one" / "a" / "manifest.json"));
  EXPECT_EQ(manifest["scenario_file"], "../s.yaml");  // as given, for the replay commands
  EXPECT_EQ(std::filesystem::path(manifest["scenario_path"].get<std::string>()),
            std::filesystem::absolute(dir_.path() / "s.yaml").lexically_normal());
  EXPECT_EQ(manifest["scenario_path_from_folder"], "../../s.yaml");
  Outcome o =
      uavsim::testing::runUavsim(dir_.path() / "third", "compare ../one/a ../two/b --out c -q");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  nlohmann::json j = nlohmann::json::parse(slurp(dir_.path() / "third" / "c" / "compare.json"));
  EXPECT_EQ(j["paired"], true) << j["pairing"];
  EXPECT_EQ(j["family"]["world"], "w");

  // The whole tree moved elsewhere (the absolute path gone): found from the manifest's folder.
  uavsim::testing::TempDir moved;
  for (const char* f : {"s.yaml", "w.yaml"}) {
    std::filesystem::copy(dir_.path() / f, moved.path() / f);
  }
  std::filesystem::create_directories(moved.path() / "one");
  std::filesystem::create_directories(moved.path() / "two");
  std::filesystem::create_directories(moved.path() / "third");
  std::filesystem::copy(dir_.path() / "one" / "a", moved.path() / "one" / "a");
  std::filesystem::copy(dir_.path() / "two" / "b", moved.path() / "two" / "b");
  std::filesystem::rename(dir_.path() / "s.yaml", dir_.path() / "s.yaml.away");
  o = uavsim::testing::runUavsim(moved.path() / "third", "compare ../one/a ../two/b --out c -q");
  EXPECT_EQ(o.exit_code, 0) << o.err;

  // A scenario edited since the batch ran is not what it flew: refused, saying so.
  std::ofstream(moved.path() / "s.yaml", std::ios::app) << "# edited\n";
  o = uavsim::testing::runUavsim(moved.path() / "third", "compare ../one/a ../two/b --out d -q");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("has changed since the batch ran"));
  // Found nowhere: the paths tried are named.
  std::filesystem::remove(moved.path() / "s.yaml");
  o = uavsim::testing::runUavsim(moved.path() / "third", "compare ../one/a ../two/b --out d -q");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("its scenario file (manifest.json) is at none of"));
}

TEST_F(CompareCommandTest, SaysWhatDiffersUnderTheGivenLabelsWithTimingApart) {
  batch("a");
  batch("slow", "--set trajectory.max_speed=2 --set controller.reactive=false");
  const Outcome o = run("compare a slow --out c --label A=baseline --label B=slow");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("differs: --set trajectory.max_speed: baseline (not set), slow 2"));
  EXPECT_THAT(o.out, HasSubstr("differs: --set controller.reactive: baseline (not set), slow "
                               "false"));
  EXPECT_THAT(o.out, HasSubstr("success: baseline "));
  const nlohmann::json j = json("c");
  EXPECT_EQ(j["labels"]["a"], "baseline");
  EXPECT_EQ(j["labels"]["b"], "slow");
  ASSERT_EQ(j["differences"].size(), 2u) << j["differences"].dump();
  EXPECT_EQ(j["differences"][0]["what"], "--set trajectory.max_speed");
  EXPECT_EQ(j["differences"][0]["a"], "(not set)");
  EXPECT_EQ(j["differences"][0]["b"], "2");
  const std::string html = slurp(dir_.path() / "c" / "compare.html");
  EXPECT_THAT(html, HasSubstr("<h2>What differs</h2>"));
  EXPECT_THAT(html, HasSubstr("<th>baseline</th>"));
  // The timing columns in a table of their own, after the flights' numbers.
  const std::size_t timing = html.find("<table class='timing'>");
  ASSERT_NE(timing, std::string::npos);
  EXPECT_GT(html.find("flight.wall_time_s"), timing);
  EXPECT_LT(html.find("flight.energy_wh"), timing);
  // Batches of the same inputs differ in nothing.
  batch("again");
  const Outcome same = run("compare a again --out d");
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_THAT(same.out, HasSubstr("differs: nothing"));
  EXPECT_TRUE(json("d")["differences"].empty());
  // A label that is not A=NAME or B=NAME.
  for (const char* bad : {"--label C=x", "--label A=", "--label baseline"}) {
    const Outcome refused = run(std::string("compare a slow --out e ") + bad);
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_THAT(refused.err, HasSubstr("expected A=NAME or B=NAME")) << bad;
  }
}

}  // namespace
