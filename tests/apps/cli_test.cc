// The uavsim binary as a user runs it: exit codes, outputs, messages, --set.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/cli_harness.h"
#include "tests/sim/temp_files.h"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

using uavsim::testing::Outcome;
using uavsim::testing::slurp;

class CliTest : public ::testing::Test {
 protected:
  Outcome run(const std::string& args) { return uavsim::testing::runUavsim(dir_.path(), args); }
  std::string scenario(const std::string& name, const std::string& extra = "") {
    dir_.write("world.yaml",
               "world: {name: w, bounds: {min: [0, 0, 0], max: [50, 50, 30]}, ground: {height: "
               "0}}\n");
    return dir_.write(name,
                      "scenario:\n  name: cli\n  world: world.yaml\n  mission: {type: "
                      "goto, start: [10, 10, 5], goal: [14, 12, 6]}\n  planner: {type: "
                      "straight}\n  sim: {max_time: 30}\n" +
                          extra);
  }
  uavsim::testing::TempDir dir_;
};

TEST_F(CliTest, RunWritesTheThreeOutputsAndExitsZero) {
  scenario("s.yaml");
  const Outcome o = run("run s.yaml --out result");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* f :
       {"summary.json", "trajectory.csv", "clearance.csv", "scene.glb", "report.html"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_.path() / "result" / f)) << f;
    EXPECT_THAT(o.out, HasSubstr(std::string("result/") + f));
  }
  const auto summary = nlohmann::json::parse(slurp(dir_.path() / "result" / "summary.json"));
  EXPECT_EQ(summary["scenario"], "cli");
  EXPECT_EQ(summary["success"], true);
  EXPECT_TRUE(summary["failure"].is_null());
  for (const char* key :
       {"planning", "flight", "tracking", "clearance", "collisions", "landing", "control"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  const std::string csv = slurp(dir_.path() / "result" / "trajectory.csv");
  // The contract's columns first and in its order; the extensions after them.
  EXPECT_THAT(csv.substr(0, csv.find('\n')),
              StartsWith("t,x,y,z,vx,vy,vz,roll,pitch,yaw,x_ref,y_ref,z_ref,yaw_ref,thrust_1,"
                         "thrust_2,thrust_3,thrust_4,wind_x,wind_y,wind_z,clearance,"));
  // No temporary file is left beside the outputs.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_.path() / "result")) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 5);
  // One clearance row per object: here only the ground, at the lowest height flown less
  // the vehicle's collision radius.
  const std::string clearance = slurp(dir_.path() / "result" / "clearance.csv");
  EXPECT_EQ(clearance.substr(0, clearance.find('\n')), "name,class,min_m,time_s,x,y,z");
  EXPECT_EQ(clearance.rfind("ground,ground,", clearance.find('\n') + 1), clearance.find('\n') + 1);
}

// The header's columns and each row's cells, by name.
std::vector<std::map<std::string, std::string>> readCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells(1);
    for (char c : l) {
      if (c == ',') {
        cells.emplace_back();
      } else {
        cells.back().push_back(c);
      }
    }
    return cells;
  };
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST_F(CliTest, TrajectoryCsvAppendsAttitudeRatesRotorsEstimateAndBattery) {
  scenario("s.yaml");
  ASSERT_EQ(run("run s.yaml --out r --quiet").exit_code, 0);
  const std::string csv = slurp(dir_.path() / "r" / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,x,y,z,vx,vy,vz,roll,pitch,yaw,x_ref,y_ref,z_ref,yaw_ref,thrust_1,thrust_2,"
            "thrust_3,thrust_4,wind_x,wind_y,wind_z,clearance,qw,qx,qy,qz,wx,wy,wz,rotor_1,"
            "rotor_2,rotor_3,rotor_4,x_est,y_est,z_est,battery_v,battery_pct");
  const auto rows = readCsv(csv);
  ASSERT_GT(rows.size(), 100u);
  const auto summary = nlohmann::json::parse(slurp(dir_.path() / "r" / "summary.json"));
  const double kf = 1.25e-5;  // the f450's thrust coefficient (vehicle.md): T = kf w^2
  for (const auto& row : rows) {
    const auto d = [&](const char* k) { return std::stod(row.at(k)); };
    const double qn = std::hypot(std::hypot(d("qw"), d("qx")), std::hypot(d("qy"), d("qz")));
    ASSERT_NEAR(qn, 1.0, 1e-8) << row.at("t");
    // The quaternion's yaw is the yaw column's.
    const double yaw = std::atan2(2 * (d("qw") * d("qz") + d("qx") * d("qy")),
                                  1 - 2 * (d("qy") * d("qy") + d("qz") * d("qz")));
    ASSERT_NEAR(std::remainder(yaw - d("yaw"), 2 * M_PI), 0.0, 1e-7) << row.at("t");
    for (const char* k : {"1", "2", "3", "4"}) {
      const double w = d((std::string("rotor_") + k).c_str());
      ASSERT_NEAR(kf * w * w, d((std::string("thrust_") + k).c_str()), 1e-8) << row.at("t");
    }
    // The truth estimator hands the controller the true position.
    ASSERT_EQ(row.at("x_est"), row.at("x"));
    ASSERT_EQ(row.at("z_est"), row.at("z"));
    // The f450's 4S pack: above its cut-off (4 x 3.3 V) and the summary's lowest voltage.
    ASSERT_GT(d("battery_v"), 13.2);
    ASSERT_GE(d("battery_v"), summary["battery"]["min_voltage_v"].get<double>() - 1e-6);
    ASSERT_LE(d("battery_pct"), 100.0);
  }
  // Draining, to the summary's charge left at the end.
  EXPECT_LT(std::stod(rows.back().at("battery_pct")), std::stod(rows.front().at("battery_pct")));
  EXPECT_NEAR(std::stod(rows.back().at("battery_pct")),
              summary["battery"]["remaining_pct"].get<double>(), 0.01);
  // Without a battery the battery's cells are empty.
  ASSERT_EQ(run("run s.yaml --out nb --quiet --set vehicle.battery=none").exit_code, 0);
  const auto plain = readCsv(slurp(dir_.path() / "nb" / "trajectory.csv"));
  ASSERT_FALSE(plain.empty());
  EXPECT_EQ(plain.front().at("battery_v"), "");
  EXPECT_EQ(plain.front().at("battery_pct"), "");
}

TEST_F(CliTest, DetailLogHzDecimatesDetailCsv) {
  scenario("s.yaml");
  const auto rowsOf = [&](const std::string& out) {
    const std::string csv = slurp(dir_.path() / out / "detail.csv");
    return std::count(csv.begin(), csv.end(), '\n') - 1;
  };
  ASSERT_EQ(run("run s.yaml --out every --quiet --set sim.max_time=3 --set sim.detail_log=true")
                .exit_code,
            0);
  ASSERT_EQ(run("run s.yaml --out tenth --quiet --set sim.max_time=3 --set sim.detail_log=true "
                "--set sim.detail_log_hz=100")
                .exit_code,
            0);
  const auto every = rowsOf("every"), tenth = rowsOf("tenth");
  EXPECT_GT(every, 1000);  // a row per physics step (1 kHz) of the flight
  // One row in ten: at the steps 0, 10, 20, ... of the same flight.
  EXPECT_EQ(tenth, (every + 9) / 10);
  const auto a = readCsv(slurp(dir_.path() / "every" / "detail.csv"));
  const auto b = readCsv(slurp(dir_.path() / "tenth" / "detail.csv"));
  EXPECT_EQ(b[3], a[30]);
  // It decimates what only detail_log writes, and within physics_hz.
  Outcome o = run("run s.yaml --out x --quiet --set sim.detail_log_hz=100");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("detail_log_hz: decimates detail.csv, which only sim.detail_log"));
  o = run("run s.yaml --out x --quiet --set sim.detail_log=true --set sim.detail_log_hz=5000");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("detail_log_hz"));
}

TEST_F(CliTest, HelpNamesEveryCommandAndRunsHelpItsExitCodesOutputsAndPlanners) {
  const Outcome all = run("help");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  for (const char* c : {"run", "batch", "merge", "compare", "validate", "plan", "bench-planner"}) {
    EXPECT_THAT(all.out, HasSubstr(c));
  }
  const Outcome help_run = run("help run");
  ASSERT_EQ(help_run.exit_code, 0) << help_run.err;
  const Outcome run_help = run("run --help");
  ASSERT_EQ(run_help.exit_code, 0);
  EXPECT_EQ(help_run.out, run_help.out);
  for (const char* s :
       {"Exit codes:", "2  bad input or usage", "summary.json", "trajectory.csv", "clearance.csv",
        "scene.glb", "report.html", "detail.csv", "map.bt", "astar", "apf_aco", "straight",
        "rrt_star", "bit_star", "rrt_connect", "--seed UINT"}) {
    EXPECT_THAT(run_help.out, HasSubstr(s)) << s;
  }
  EXPECT_THAT(run("batch --help").out, HasSubstr("--seed UINT"));
  const Outcome unknown = run("help frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("no command 'frobnicate'"));
}

TEST_F(CliTest, VersionAndBuildAreRecordedEverywhere) {
  const Outcome v = run("--version");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_THAT(v.out, StartsWith("uavsim 0."));
  EXPECT_THAT(v.out, HasSubstr("(git "));
  scenario("s.yaml");
  ASSERT_EQ(run("run s.yaml --out result --quiet").exit_code, 0);
  const auto summary = nlohmann::json::parse(slurp(dir_.path() / "result" / "summary.json"));
  const std::string version = summary["uavsim"]["version"];
  const std::string commit = summary["uavsim"]["git_commit"];
  EXPECT_THAT(v.out, HasSubstr(version));
  EXPECT_THAT(v.out, HasSubstr(commit));
  EXPECT_EQ(summary["uavsim"]["schema_version"], 2);
  EXPECT_THAT(slurp(dir_.path() / "result" / "report.html"), HasSubstr(commit));
  ASSERT_EQ(run("batch s.yaml --runs 2 --jobs 1 --out batch --quiet").exit_code, 0);
  const auto manifest = nlohmann::json::parse(slurp(dir_.path() / "batch" / "manifest.json"));
  EXPECT_EQ(manifest["uavsim_version"], version);
  EXPECT_EQ(manifest["git_commit"], commit);
  // runs.csv has no column for them: a resume across builds keeps its header.
  EXPECT_THAT(slurp(dir_.path() / "batch" / "runs.csv"), Not(HasSubstr("uavsim")));
}

TEST_F(CliTest, AnUnknownCommandIsNamed) {
  const Outcome o = run("frobnicate s.yaml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("unknown command 'frobnicate'"));
  EXPECT_THAT(o.err, HasSubstr("run, batch"));
}

TEST_F(CliTest, NoSceneWritesNoGlbAndNoThreeDView) {
  scenario("s.yaml");
  const Outcome o = run("run s.yaml --out result --no-scene");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "result" / "scene.glb"));
  EXPECT_THAT(o.out, Not(HasSubstr("scene.glb")));
  const std::string html = slurp(dir_.path() / "result" / "report.html");
  EXPECT_EQ(html.find("id='view3d'"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("id='top-view'"), std::string::npos);
}

TEST_F(CliTest, DefaultOutputFolderIsOutSlashScenarioName) {
  scenario("s.yaml");
  ASSERT_EQ(run("run s.yaml --quiet").exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir_.path() / "out" / "cli" / "summary.json"));
}

TEST_F(CliTest, SeedAndSetOverrideTheScenario) {
  scenario("s.yaml");
  ASSERT_EQ(run("run s.yaml --out a --seed 42 --set trajectory.max_speed=1.0").exit_code, 0);
  const auto a = nlohmann::json::parse(slurp(dir_.path() / "a" / "summary.json"));
  EXPECT_EQ(a["seed"], 42);
  ASSERT_EQ(run("run s.yaml --out b --set sim.seed=9").exit_code, 0);
  const auto b = nlohmann::json::parse(slurp(dir_.path() / "b" / "summary.json"));
  EXPECT_EQ(b["seed"], 9);
  // A slower reference over the same path takes longer.
  EXPECT_GT(a["flight"]["sim_time_s"].get<double>(), b["flight"]["sim_time_s"].get<double>());
}

TEST_F(CliTest, BadScenarioExitsTwoWithALocatedMessageAndWritesNothing) {
  scenario("bad.yaml", "  vehicle: {mass: -2}\n");
  const Outcome o = run("run bad.yaml --out result");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("bad.yaml:7:19: error: scenario.vehicle.mass: expected a positive"));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "result"));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "out"));
}

// A value its library refuses (the sensors', the controllers', the planners'), located at the
// key that set it.
TEST_F(CliTest, ALibrarysRefusalExitsTwoLocatedAtTheKey) {
  scenario("dropout.yaml", "  disturbances: {sensors: {range: {type: lidar, dropout: 1}}}\n");
  scenario("step.yaml", "  controller: {preset: mpc, mpc: {step: 0}}\n");
  dir_.write("ants.yaml",
             "scenario:\n  name: ants\n  world: world.yaml\n  mission: {type: goto, start: [10, "
             "10, 5], goal: [14, 12, 6]}\n  planner: {type: apf_aco, apf_aco: {ants: 100001}}\n");
  const Outcome o = run("validate dropout.yaml step.yaml ants.yaml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("dropout.yaml:7:58: error: scenario.disturbances.sensors.range."
                               "dropout: expected a number in [0, 1), got 1"));
  EXPECT_THAT(o.err, HasSubstr("step.yaml:7:41: error: scenario.controller.mpc.step: expected a "
                               "finite number > 0, got 0"));
  EXPECT_THAT(o.err, HasSubstr("ants.yaml:5:44: error: scenario.planner.apf_aco.ants: expected "
                               "a number in [1, 100000], got 100001"));
}

TEST_F(CliTest, ABadCameraKeyExitsTwoWithALocatedMessageAndWritesNothing) {
  scenario("bad.yaml", "  vehicle: {payload: {camera: {gimbal: {point_at: sky}}}}\n");
  const Outcome o = run("run bad.yaml --out result");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("bad.yaml:7:51: error: scenario.vehicle.payload.camera.gimbal."
                               "point_at: expected one of mission, conductors, nearest_target, "
                               "along_track, nearest_unseen, got 'sky'"));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "result"));
}

TEST_F(CliTest, BadSetValueExitsTwo) {
  scenario("s.yaml");
  const Outcome o = run("run s.yaml --out r --set sim.max_time=-1");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--set sim.max_time=-1: error: scenario.sim.max_time"));
  EXPECT_EQ(run("run s.yaml --out r --set nonsense").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "r"));
}

TEST_F(CliTest, MissingFileAndUsageErrorsExitTwo) {
  Outcome o = run("run nowhere.yaml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("nowhere.yaml: error: file not found"));
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("fly s.yaml").exit_code, 2);
  EXPECT_EQ(run("run").exit_code, 2);
  EXPECT_EQ(run("run s.yaml --seed notanumber").exit_code, 2);
  // Ranges in integers (CLI11's positive-number check printed DBL_MAX in full).
  o = run("batch s.yaml --runs 0");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--runs: Value 0 not in range 1 to 9223372036854775807"));
  EXPECT_EQ(run("--help").exit_code, 0);
}

// Paths that cannot work are bad input, found before anything is flown, and leave nothing.
TEST_F(CliTest, PathsThatCannotWorkExitTwoBeforeFlyingAndLeaveNothing) {
  scenario("s.yaml");
  dir_.write("a_file", "x");
  Outcome o = run("run s.yaml --out a_file/below/out");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("--out a_file/below/out: error: cannot create this folder"));
  EXPECT_THAT(o.err, Not(HasSubstr("simulated")));  // refused before the flight
  // A folder that can be made is not left behind by the check when the run is refused.
  o = run("run s.yaml --out new/deeper --seed x");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "new"));
  // A world behind a symlink loop: a located load error, not an internal one.
  std::filesystem::create_symlink("loop.yaml", dir_.path() / "loop.yaml");
  dir_.write("l.yaml",
             "scenario: {name: l, world: loop.yaml, mission: {type: goto, start: [1, 1, 1], "
             "goal: [2, 2, 2]}}\n");
  o = run("validate l.yaml");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("l.yaml:1:28: error: scenario.world: world file"));
  // An output name taken by a folder: refused before the flight with exit 2, and no output of
  // the set is left; the same for a batch (its lock too).
  std::filesystem::create_directories(dir_.path() / "taken" / "trajectory.csv");
  o = run("run s.yaml --out taken --no-scene");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("--out taken: error: holds a folder named 'trajectory.csv' where "
                               "this command writes its file trajectory.csv"));
  EXPECT_THAT(o.err, Not(HasSubstr("flying")));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "taken" / "summary.json"));
  for (const char* name : {".lock", "summary.json"}) {
    const std::filesystem::path folder = dir_.path() / ("b_" + std::string(name));
    std::filesystem::create_directories(folder / name);
    o = run("batch s.yaml --runs 2 --out " + folder.filename().string());
    EXPECT_EQ(o.exit_code, 2) << o.err;
    EXPECT_THAT(o.err, HasSubstr("holds a folder named '" + std::string(name) + "'"));
    EXPECT_FALSE(std::filesystem::exists(folder / "runs.csv"));
  }
}

// --save-map writes the online map, atomically, where it is told; a path that cannot take it
// is refused before the flight (it was exit 1 after writing every other output).
TEST_F(CliTest, SaveMapWritesTheOctomapAndRefusesAPathThatCannotTakeIt) {
  scenario("l.yaml",
           "  disturbances: {sensors: {range: {type: lidar, horizontal_beams: 16, "
           "vertical_beams: 4}}}\n");
  Outcome o = run("run l.yaml --out r --no-scene --save-map maps/m.bt");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(slurp(dir_.path() / "maps" / "m.bt").rfind("# Octomap OcTree binary file", 0), 0u);
  std::filesystem::create_directories(dir_.path() / "afolder");
  o = run("run l.yaml --out r2 --save-map afolder");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--save-map afolder: error: names a folder"));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "r2"));
  o = run("run l.yaml --out r3 --save-map ''");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--save-map: expected a file path"));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "r3"));
}

TEST_F(CliTest, ValidateChecksScenariosAndWorlds) {
  scenario("good.yaml");
  scenario("bad.yaml", "  trajectory: {max_accel: 0}\n");
  Outcome o = run("validate good.yaml world.yaml");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("good.yaml: ok"));
  EXPECT_THAT(o.out, HasSubstr("world.yaml: ok"));
  o = run("validate good.yaml bad.yaml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("bad.yaml:7:27: error: scenario.trajectory.max_accel"));
  EXPECT_EQ(run("validate good.yaml --set planner.type=dijkstra").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "out"));
  // A --set is not silently ignored on a world file (it said "ok").
  o = run("validate world.yaml --set world.bounds.min.0=abc");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--set world.bounds.min.0=abc: error: applies to scenario files"));
}

TEST_F(CliTest, AnInspectLineMissionFliesAlongTheLine) {
  dir_.write("lined.yaml", R"(world:
  name: lined
  bounds: {min: [0, 0, 0], max: [50, 50, 30]}
  power_lines:
    - {name: line_a, from: [10, 25, 15], to: [40, 25, 15], sag: 1.0, radius: 0.015}
)");
  dir_.write("s.yaml", R"(scenario:
  name: cli
  world: lined.yaml
  mission: {type: inspect_line, start: [5, 5, 5], line: line_a, standoff: 4, height_offset: 1}
  planner: {type: straight}
)");
  const Outcome o = run("run s.yaml --out result");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto summary = nlohmann::json::parse(slurp(dir_.path() / "result" / "summary.json"));
  EXPECT_EQ(summary["success"], true) << summary.dump();
  // The pass runs 4 m beside and 1 m above the conductor: sqrt(17) m from its axis.
  const auto& per_object = summary["clearance"]["per_object"];
  ASSERT_EQ(per_object.size(), 1u);
  EXPECT_EQ(per_object[0]["name"], "line_a");
  EXPECT_NEAR(per_object[0]["min_m"].get<double>(), std::sqrt(17.0) - 0.36 - 0.015, 0.1);
}

TEST_F(CliTest, ShippedScenariosValidate) {
  for (const auto& e : std::filesystem::directory_iterator(UAVSIM_SOURCE_DIR "/scenarios")) {
    const Outcome o = run("validate '" + e.path().string() + "'");
    EXPECT_EQ(o.exit_code, 0) << e.path() << ": " << o.err;
  }
}

}  // namespace

namespace {

TEST_F(CliTest, PlanWritesPlanJsonAndANoPathIsStillExitZero) {
  dir_.write("walled.yaml", R"(world:
  name: walled
  bounds: {min: [0, 0, 0], max: [40, 20, 20]}
  objects:
    - {name: wall, class: building, box: {size: [2, 20, 20]}, position: [20, 10, 10]}
    - {name: post, class: generic, box: {size: [2, 2, 2]}, position: [30, 10, 15]}
)");
  dir_.write("p.yaml", R"(scenario:
  name: plan_cli
  world: walled.yaml
  mission: {type: goto, start: [5, 10, 10], goal: [35, 10, 10]}
  planner: {type: astar, resolution: 1.0, safety_radius: 0.5}
)");
  Outcome o = run("plan p.yaml --out p");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  auto plan = nlohmann::json::parse(slurp(dir_.path() / "p" / "plan.json"));
  // The wall fills the whole cross-section: no path, and that is a result.
  EXPECT_EQ(plan["found"], false);
  EXPECT_EQ(plan["status"], "no_path");
  EXPECT_EQ(plan["planner"], "astar");
  EXPECT_EQ(plan["grid"]["size"], nlohmann::json({40, 20, 20}));
  EXPECT_TRUE(plan["path"].empty());

  // The flight it cannot fly: exit 0, failure no_path, every key present, and what needs a flight
  // null (the contract's "null where not applicable"), not zeros a batch would average.
  o = run("run p.yaml --out f --no-scene");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto summary = nlohmann::json::parse(slurp(dir_.path() / "f" / "summary.json"));
  EXPECT_EQ(summary["failure"], "no_path");
  EXPECT_EQ(summary["success"], false);
  // The reason on the line below the failure, as the report gives it.
  EXPECT_NE(o.out.find("failure: no_path after 0 s simulated (real-time factor 0)\n"
                       "  the planner found no path (no_path)\n"),
            std::string::npos)
      << o.out;
  EXPECT_GT(summary["planning"]["nodes_expanded"].get<int>(), 0);
  EXPECT_TRUE(summary["planning"]["path_length_m"].is_null());
  for (const char* key : {"sim_time_s", "wall_time_s", "real_time_factor", "energy_wh",
                          "max_jerk_mps3", "mean_jerk_mps3"}) {
    ASSERT_TRUE(summary["flight"].contains(key)) << key;
    EXPECT_TRUE(summary["flight"][key].is_null()) << key;
  }
  for (const char* key : {"mean_m", "rmse_m", "max_m", "yaw_rmse_rad"}) {
    ASSERT_TRUE(summary["tracking"].contains(key)) << key;
    EXPECT_TRUE(summary["tracking"][key].is_null()) << key;
  }
  EXPECT_TRUE(summary["control"]["step_time_us_mean"].is_null());

  // A lower wall with room above it: found, from the start cell to the goal cell.
  dir_.write("walled.yaml", R"(world:
  name: walled
  bounds: {min: [0, 0, 0], max: [40, 20, 20]}
  objects:
    - {name: wall, class: building, box: {size: [2, 20, 12]}, position: [20, 10, 6]}
)");
  o = run("plan p.yaml --out r");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  plan = nlohmann::json::parse(slurp(dir_.path() / "r" / "plan.json"));
  EXPECT_EQ(plan["found"], true);
  ASSERT_GE(plan["path"].size(), 2u);
  EXPECT_EQ(plan["path"].front(), nlohmann::json({5.5, 10.5, 10.5}));
  EXPECT_EQ(plan["path"].back(), nlohmann::json({35.5, 10.5, 10.5}));
  // Over the wall top (z = 12) with the inflation of 0.5 + 0.36 m.
  double top = 0.0;
  for (const auto& p : plan["path"]) top = std::max(top, p[2].get<double>());
  EXPECT_GE(top, 12.86);
  EXPECT_GT(plan["path_length_m"].get<double>(), 30.0);
  EXPECT_GT(plan["nodes_expanded"].get<int>(), 0);
}

TEST_F(CliTest, BenchPlannerSolvesMovingAiProblemsOptimally) {
  const std::string map = UAVSIM_SHARED_DIR "/external/movingai3d/Simple.3dmap";
  const Outcome o = run("bench-planner --map '" + map + "' --scen '" + map +
                        ".3dscen' --limit 50 --out b --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto bench = nlohmann::json::parse(slurp(dir_.path() / "b" / "planner_bench.json"));
  EXPECT_EQ(bench["problems"], 50);
  EXPECT_EQ(bench["solved"], 50);
  EXPECT_EQ(bench["cost_mismatches"], 0);
  EXPECT_LT(bench["max_abs_cost_error"].get<double>(), 1e-4);
  for (const char* key : {"mean", "p50", "p95", "max"}) EXPECT_TRUE(bench["time_ms"].contains(key));
  EXPECT_EQ(run("bench-planner --map nowhere.3dmap --scen x.3dscen").exit_code, 2);
  EXPECT_EQ(run("bench-planner --map '" + map + "'").exit_code, 2);
}

// Counts that multiply a command's work are bounded before it starts (a billion bootstrap
// resamples ran out of memory; a billion benchmark runs never ended).
TEST_F(CliTest, CountsThatMultiplyTheWorkAreBounded) {
  const std::pair<const char*, const char*> cases[] = {
      {"compare a b --bootstrap 1000001", "--bootstrap: Value 1000001 not in range 1 to 1000000"},
      {"bench-planner --scenario s.yaml --planners astar --runs 100001",
       "--runs: Value 100001 not in range 1 to 100000"}};
  for (const auto& [args, message] : cases) {
    const Outcome o = run(args);
    EXPECT_EQ(o.exit_code, 2) << args;
    EXPECT_THAT(o.err, HasSubstr(message));
  }
}

// Options that bench-planner turns into scenario values are named as the user wrote them
// when the value is refused, not as a --set nobody wrote.
TEST_F(CliTest, BenchPlannerErrorsNameTheOptionThatWasWritten) {
  const std::string scenario = UAVSIM_SOURCE_DIR "/scenarios/corridor_goto.yaml";
  const Outcome limit = run("bench-planner --scenario '" + scenario +
                            "' --planners rrt_connect --runs 1 --time-limit 5000 --out t --quiet");
  EXPECT_EQ(limit.exit_code, 2);
  EXPECT_EQ(limit.err.rfind("--time-limit 5000: error: scenario.planner.ompl.time_limit: "
                            "expected a time in (0, 3600] s",
                            0),
            0u)
      << limit.err;
  const Outcome planner = run("bench-planner --scenario '" + scenario +
                              "' --planners astar,warp_drive --runs 1 --out p --quiet");
  EXPECT_EQ(planner.exit_code, 2);
  EXPECT_EQ(planner.err.rfind("--planners warp_drive: error: scenario.planner.type: ", 0), 0u)
      << planner.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "t"));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "p"));  // nothing half-written
}

}  // namespace
