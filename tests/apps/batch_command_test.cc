// uavsim batch, merge and run --batch-run as a user runs them: kill and resume,
// replay of one run, refusals, progress output.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "sim/batch/batch_runs_csv.h"
#include "tests/apps/cli_harness.h"
#include "tests/sim/temp_files.h"

namespace {

using ::testing::HasSubstr;

using uavsim::testing::Outcome;
using uavsim::testing::slurp;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// runs.csv with the timing columns blanked.
std::string withoutTiming(const std::string& csv) {
  const std::vector<std::string> rows = lines(csv);
  const std::vector<std::string> header = uavsim::sim::splitCsvLine(rows.at(0));
  std::string out = rows[0] + "\n";
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::vector<std::string> cells = uavsim::sim::splitCsvLine(rows[r]);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      out += (uavsim::sim::isTimingColumn(header[i]) ? "-" : cells[i]) +
             (i + 1 < cells.size() ? "," : "\n");
    }
  }
  return out;
}

class BatchCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write("world.yaml",
               "world: {name: w, bounds: {min: [0, 0, 0], max: [40, 40, 20]}, ground: {height: "
               "0}}\n");
    scenario(8);
  }
  void scenario(int runs, const std::string& extra = "") {
    dir_.write("s.yaml",
               "scenario:\n  name: cli_batch\n  world: world.yaml\n"
               "  mission: {type: goto, start: [8, 8, 5], goal: [12, 10, 6]}\n"
               "  planner: {type: straight}\n  trajectory: {max_speed: 4.0, max_accel: 3.0}\n"
               "  disturbances: {wind: {mean: [0.5, 0, 0]}}\n"
               "  sim: {max_time: 8, physics_hz: 500, control_hz: 250, log_hz: 20}\n"
               "  success: {settle_time: 0.2}\n"
               "  monte_carlo:\n    runs: " +
                   std::to_string(runs) +
                   "\n    seed: 5\n    variations: [{path: disturbances.wind.mean.1, uniform: "
                   "[-2, 2]}]\n" +
                   extra);
  }
  Outcome run(const std::string& args) { return uavsim::testing::runUavsim(dir_.path(), args); }
  std::string csv(const std::string& out) { return slurp(dir_.path() / out / "runs.csv"); }
  uavsim::testing::TempDir dir_;
};

TEST_F(BatchCommandTest, KilledBatchResumesToTheFilesOfAnUninterruptedOne) {
  // Long enough runs that the kill lands mid-batch: 24 runs on one thread.
  scenario(24);
  ASSERT_EQ(run("batch s.yaml --jobs 1 --out whole -q").exit_code, 0);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (chdir(dir_.path().c_str()) != 0) _exit(127);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(UAVSIM_BINARY, UAVSIM_BINARY, "batch", "s.yaml", "--jobs", "1", "--out", "killed", "-q",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill once a few runs are in, well before the end.
  std::size_t rows_at_kill = 0;
  for (int i = 0; i < 6000; ++i) {
    rows_at_kill = lines(csv("killed")).size();
    if (rows_at_kill >= 4) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before the kill; make runs longer";
  const std::vector<std::string> before = lines(csv("killed"));
  ASSERT_GE(before.size(), 4u);
  ASSERT_LT(before.size(), 25u);

  const Outcome resumed = run("batch s.yaml --jobs 2 --out killed");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("found finished"));
  const std::string after = csv("killed");
  EXPECT_EQ(withoutTiming(after), withoutTiming(csv("whole")));
  // Every row finished before the kill is in the final file as it was (not re-flown).
  for (std::size_t i = 1; i < before.size(); ++i) EXPECT_THAT(after, HasSubstr(before[i] + "\n"));
  EXPECT_EQ(lines(after).size(), 25u);
  EXPECT_EQ(slurp(dir_.path() / "killed" / "manifest.json"),
            slurp(dir_.path() / "whole" / "manifest.json"));
}

TEST_F(BatchCommandTest, BatchRunReplaysTheRunExactly) {
  ASSERT_EQ(run("batch s.yaml --out b -q").exit_code, 0);
  const std::vector<std::string> rows = lines(csv("b"));
  const std::vector<std::string> header = uavsim::sim::splitCsvLine(rows[0]);
  const std::vector<std::string> row3 = uavsim::sim::splitCsvLine(rows[4]);
  ASSERT_EQ(row3[0], "3");

  const Outcome replay = run("run s.yaml --batch-run 3 --out r -q");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const auto summary = nlohmann::json::parse(slurp(dir_.path() / "r" / "summary.json"));
  EXPECT_EQ(std::to_string(summary["seed"].get<std::uint64_t>()), row3[1]);
  const auto cell = [&](const std::string& name) {
    return std::stod(row3[std::find(header.begin(), header.end(), name) - header.begin()]);
  };
  EXPECT_EQ(summary["tracking"]["rmse_m"].get<double>(), cell("tracking.rmse_m"));
  EXPECT_EQ(summary["flight"]["energy_wh"].get<double>(), cell("flight.energy_wh"));
  EXPECT_EQ(summary["flight"]["sim_time_s"].get<double>(), cell("flight.sim_time_s"));
  EXPECT_EQ(summary["clearance"]["min_m"].get<double>(), cell("clearance.min_m"));
  // The report of a batch lists the replay command of its failed runs; here all pass,
  // so check the command shape on the range error instead.
  const Outcome out_of_range = run("run s.yaml --batch-run 8 --out r2");
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_THAT(out_of_range.err, HasSubstr("runs 0 to 7"));
  EXPECT_EQ(run("run s.yaml --batch-run 1 --seed 3").exit_code, 2);
}

TEST_F(BatchCommandTest, RefusesAnotherBatchInTheSameFolderAndMismatchedShards) {
  ASSERT_EQ(run("batch s.yaml --shard 0/2 --out a0 -q").exit_code, 0);
  ASSERT_EQ(run("batch s.yaml --shard 1/2 --out a1 -q").exit_code, 0);
  ASSERT_EQ(run("batch s.yaml --shard 1/2 --seed 6 --out b1 -q").exit_code, 0);

  const Outcome reseeded = run("batch s.yaml --shard 0/2 --seed 6 --out a0");
  EXPECT_EQ(reseeded.exit_code, 2);
  EXPECT_THAT(reseeded.err, HasSubstr("holds another batch (base seed 5 there, 6 here)"));

  const Outcome mixed = run("merge a0 b1 --out m");
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_THAT(mixed.err, HasSubstr("holds another batch"));

  const Outcome merged = run("merge a1 a0 --out m");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  ASSERT_EQ(run("batch s.yaml --jobs 2 --out single -q").exit_code, 0);
  EXPECT_EQ(withoutTiming(csv("m")), withoutTiming(csv("single")));

  EXPECT_EQ(run("batch s.yaml --shard 2/2").exit_code, 2);
  EXPECT_EQ(run("batch s.yaml --shard x").exit_code, 2);
}

TEST_F(BatchCommandTest, PlainProgressLinesWhenNotATerminalAndNoneWhenQuiet) {
  const Outcome loud = run("batch s.yaml --out p");
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_THAT(loud.err, HasSubstr("8/8 runs"));
  EXPECT_EQ(loud.err.find('\r'), std::string::npos);
  EXPECT_THAT(loud.out, HasSubstr("p/summary.json"));
  const Outcome quiet = run("batch s.yaml --out q --quiet");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
}

TEST_F(BatchCommandTest, FailedRunsAppearInTheReportWithTheirReplayCommand) {
  // A 1 s limit cannot reach a goal 4.5 m away: every run times out.
  scenario(3);
  const Outcome o = run("batch s.yaml --set sim.max_time=1 --out f -q");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto summary = nlohmann::json::parse(slurp(dir_.path() / "f" / "summary.json"));
  EXPECT_EQ(summary["failures"]["timeout"], 3);
  EXPECT_EQ(summary["success_rate"], 0.0);
  const std::string report = slurp(dir_.path() / "f" / "report.html");
  EXPECT_THAT(report, HasSubstr("uavsim run s.yaml --set sim.max_time=1 --batch-run 2"));
}

}  // namespace
