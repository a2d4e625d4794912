// uavsim tune as a user runs it: refusals before anything flies, and a tune killed with
// SIGKILL that the same command resumes to the very tune.json of an uninterrupted one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/apps/cli_harness.h"
#include "tests/sim/temp_files.h"

namespace {

using ::testing::HasSubstr;
using uavsim::testing::Outcome;
using uavsim::testing::slurp;

class TuneCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write(
        "w.yaml",
        "world: {name: w, bounds: {min: [0, 0, 0], max: [40, 40, 20]}, ground: {height: 0}}\n");
    // Gusty enough that the runs differ, short enough to be cheap; a soft start to improve on.
    dir_.write(
        "s.yaml",
        "scenario:\n  name: tunable\n  world: w.yaml\n"
        "  mission: {type: goto, start: [5, 5, 5], goal: [15, 12, 6]}\n"
        "  planner: {type: straight}\n"
        "  trajectory: {max_speed: 3.0, max_accel: 2.0}\n"
        "  controller: {position: {kp: [1.2, 1.2, 4.5]}}\n"
        "  disturbances: {wind: {mean: [2, 0, 0], turbulence: moderate}}\n"
        "  sim: {max_time: 12, physics_hz: 500, control_hz: 250, log_hz: 20, clearance_hz: 50}\n");
  }
  Outcome run(const std::string& args) { return uavsim::testing::runUavsim(dir_.path(), args); }
  static std::string tune(const std::string& out) {
    return "tune s.yaml --param controller.position.kp.0,controller.position.kp.1=1:12:log "
           "--param trajectory.max_speed=1.5:4 --objective 'metrics.tracking.rmse_m.mean' "
           "--constraint 'success_rate >= 0.5' --runs 3 --budget 8 --jobs 2 --check-runs 4 "
           "--algorithm isres -q --out " +
           out;
  }
  uavsim::testing::TempDir dir_;
};

TEST_F(TuneCommandTest, BadInputExitsTwoLocatedWithNothingFlown) {
  const std::string good = "--objective metrics.tracking.rmse_m.mean --runs 2 --budget 3 --out bad";
  const struct {
    std::string args, message;
  } cases[] = {
      {"--param controller.position.kq.0=1:5 " + good,
       "--param controller.position.kq.0=1:5: error: the scenario refuses the value 1"},
      {"--param controller.position.kp.0=5:1 " + good,
       "--param controller.position.kp.0=5:1: error: expected LO < HI, got LO 5 and HI 1"},
      {"--param controller.position.kp.0=0:5:log " + good,
       "--param controller.position.kp.0=0:5:log: error: a log scale needs LO > 0"},
      {"--param controller.position.kp.0=1:5 --objective 'metrics.tracking.rmse.mean' --runs 2 "
       "--budget 3 --out bad",
       "--objective metrics.tracking.rmse.mean: error: column 1: 'metrics.tracking.rmse.mean' is "
       "no key of a batch summary.json"},
      {"--param controller.position.kp.0=1:5 --objective metrics.tracking.rmse_m.mean --runs 2 "
       "--budget 0 --out bad",
       "--budget 0: error: expected a number of candidates in [1, 100000]"},
      {"--param controller.position.kp.0=1:5 " + good + " --constraint 'success_rate = 1'",
       "--constraint success_rate = 1: error: column 1: expected one comparison"},
  };
  for (const auto& c : cases) {
    const Outcome o = run("tune s.yaml " + c.args);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.err;
    EXPECT_THAT(o.err, HasSubstr(c.message)) << c.args;
    EXPECT_FALSE(std::filesystem::exists(dir_.path() / "bad")) << c.args;
  }
}

TEST_F(TuneCommandTest, AKilledTuneResumesToTheTuneOfAnUninterruptedOne) {
  const Outcome whole = run(tune("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir_.path() / "whole" / "tune.json"));
  ASSERT_EQ(j["candidates"].size(), 8u);
  EXPECT_TRUE(j["finished"]);
  EXPECT_EQ(j["stop_reason"], "budget");
  // Every candidate flew the same run seeds (common random numbers).
  const std::string seeds = slurp(dir_.path() / "whole/candidates/0000/runs.csv");
  const auto seedColumn = [](const std::string& csv) {
    std::string column;
    std::istringstream lines(csv);
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line))
      column += line.substr(0, line.find(',', line.find(',') + 1)) + "\n";
    return column;
  };
  EXPECT_EQ(seedColumn(seeds), seedColumn(slurp(dir_.path() / "whole/candidates/0005/runs.csv")));
  EXPECT_FALSE(j["check"].is_null());
  EXPECT_TRUE(std::filesystem::exists(dir_.path() / "whole/check/compare.json"));

  // Killed (SIGKILL) once the third candidate is in its tune.json, then resumed.
  const std::string binary = UAVSIM_BINARY;
  const std::string script =
      "cd '" + dir_.path().string() + "' && ('" + binary + "' " + tune("killed") +
      " & pid=$!; for i in $(seq 1 600); do grep -q '\"index\": 2' killed/tune.json 2>/dev/null "
      "&& break; sleep 0.05; done; kill -9 $pid; wait $pid; exit 0) 2>/dev/null";
  ASSERT_EQ(std::system(script.c_str()), 0);
  const nlohmann::json part = nlohmann::json::parse(slurp(dir_.path() / "killed" / "tune.json"));
  EXPECT_FALSE(part["finished"]);
  EXPECT_LT(part["candidates"].size(), 8u);
  const Outcome resumed = run(tune("killed"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(slurp(dir_.path() / "killed" / "tune.json"),
            slurp(dir_.path() / "whole" / "tune.json"));
  EXPECT_EQ(slurp(dir_.path() / "killed" / "best.set"), slurp(dir_.path() / "whole" / "best.set"));

  // Another tune into that folder is refused, naming what differs.
  const Outcome other = run(tune("killed") + " --seed 9");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.err, HasSubstr("holds another tune: its seed is"));
}

}  // namespace
