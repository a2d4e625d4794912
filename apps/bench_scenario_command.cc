#include "apps/bench_scenario_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "apps/command_support.h"
#include "apps/ompl_benchmark_log.h"
#include "sim/batch/batch_folder.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/mission/mission_geometry.h"
#include "sim/mission/mission_planner.h"
#include "sim/report/output_files.h"

namespace uavsim::apps {
namespace {

using Clock = std::chrono::steady_clock;

// Round-trip precision: a reader gets back the double plan.json holds.
std::string real(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

std::string hostName() {
  char name[256] = {};
  return gethostname(name, sizeof(name) - 1) == 0 ? std::string(name) : std::string("UNKNOWN");
}

std::string cpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  int cores = 0;
  std::string model;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      ++cores;
      if (model.empty()) model = line.substr(line.find(':') + 2);
    }
  }
  return model.empty() ? "unknown" : model + " (" + std::to_string(cores) + " cores)";
}

std::string isoNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

OmplStatus omplStatus(planning::PlannerStatus s) {
  switch (s) {
    case planning::PlannerStatus::kFound:
      return OmplStatus::kExactSolution;
    case planning::PlannerStatus::kStartBlocked:
    case planning::PlannerStatus::kStartOutside:
      return OmplStatus::kInvalidStart;
    case planning::PlannerStatus::kGoalBlocked:
    case planning::PlannerStatus::kGoalOutside:
      return OmplStatus::kInvalidGoal;
    case planning::PlannerStatus::kNoPath:
    case planning::PlannerStatus::kLocalMinimum:
    case planning::PlannerStatus::kSearchLimit:
    case planning::PlannerStatus::kStopped:
      break;
  }
  return OmplStatus::kTimeout;  // no solution within the search
}

// The smallest clearance of the reference the vehicle is asked to fly, sampled at 100 Hz like
// a flight's clearance: the vehicle's collision sphere against everything, exact (FCL).
double referenceClearance_m(const sim::MissionPlan& plan, const sim::ClearanceMonitor::Geometry& g,
                            double vehicle_radius_m) {
  sim::ClearanceMonitor monitor(g, vehicle_radius_m);
  const planning::Trajectory& reference = plan.trajectory();
  double min_m = std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(std::ceil(reference.duration_s() / 0.01));
  for (int k = 0; k <= steps; ++k) {
    const double t_s = std::min(reference.duration_s(), 0.01 * k);
    const auto sample = monitor.query(reference.sample(t_s).p_W, t_s);
    if (sample.clearance_m) min_m = std::min(min_m, *sample.clearance_m);
  }
  return min_m;
}

// How the planner's best cost improved: the sampling planners' own record; the ant colony's
// best after each iteration, at the time its share of the search would have elapsed (the
// colony times only the whole search). Grid A* and apf report none.
std::vector<BenchmarkLog::Properties> progressOf(const sim::MissionPlan& plan) {
  std::vector<BenchmarkLog::Properties> out;
  for (const auto& c : plan.cost_progress) {
    out.push_back({{"time REAL", real(c.time_ms / 1000.0)},
                   {"iterations INTEGER", std::to_string(c.iteration)},
                   {"best cost REAL", real(c.cost_m)}});
  }
  const auto& colony = plan.best_cost_per_iteration;
  double last = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < colony.size(); ++k) {
    if (!(colony[k] < last)) continue;
    last = colony[k];
    const double t_s =
        plan.time_ms / 1000.0 * static_cast<double>(k + 1) / static_cast<double>(colony.size());
    out.push_back({{"time REAL", real(t_s)},
                   {"iterations INTEGER", std::to_string(k + 1)},
                   {"best cost REAL", real(colony[k])}});
  }
  return out;
}

}  // namespace

int benchScenarioCommand(const BenchScenarioOptions& o) {
  if (o.runs < 1) {
    std::cerr << "uavsim bench-planner: error: --runs must be >= 1, got " << o.runs << "\n";
    return 2;
  }
  if (o.planners.empty()) {
    std::cerr << "uavsim bench-planner: error: --planners names no planner\n";
    return 2;
  }
  if (o.time_limit_s && !(*o.time_limit_s > 0.0)) {
    std::cerr << "uavsim bench-planner: error: --time-limit must be positive\n";
    return 2;
  }
  const std::vector<sim::Override> base_sets = parseSets(o.sets);
  const sim::Scenario base = sim::loadMission(o.scenario_path, base_sets, o.load);
  const std::filesystem::path dir = outputDir(o.out_dir, base.name);
  checkOutputFolder(dir, "--out", {"planner_bench.log"}, sim::inputFiles(base));
  sim::requireFolderFor(dir, sim::FolderKind::kBenchmark, "--out");
  const sim::ClearanceMonitor::Geometry geometry(base.world);
  const auto t_start = Clock::now();

  BenchmarkLog log;
  log.experiment = base.name;
  log.host = hostName();
  log.start_time = isoNow();
  log.cpu_info = cpuInfo();
  log.seed = static_cast<unsigned long>(base.sim.seed);
  log.time_limit_s = o.time_limit_s ? *o.time_limit_s : base.planner.ompl.time_limit_s;
  log.runs_per_planner = o.runs;
  std::ostringstream setup;
  setup << "uavsim bench-planner: scenario " << o.scenario_path << ", world " << base.world.name
        << "\nrun k: sim.seed = " << base.sim.seed << " + k; each run is `uavsim plan` of it"
        << "\nlengths are of the flown reference (shortcut and smoothed), clearance its minimum"
        << " at 100 Hz from the vehicle's collision sphere; best cost is the planner's own";
  for (const std::string& s : o.sets) setup << "\n--set " << s;
  log.setup = setup.str();

  for (const std::string& name : o.planners) {
    BenchmarkLog::Planner entry;
    entry.name = name;
    bool any_progress = false;
    for (int k = 0; k < o.runs; ++k) {
      std::vector<sim::Override> sets = base_sets;
      sets.push_back({"planner.type", name, "--planners " + name});
      sets.push_back({"sim.seed", std::to_string(base.sim.seed + static_cast<std::uint64_t>(k)),
                      "run " + std::to_string(k + 1) + "'s seed"});
      if (o.time_limit_s) {
        sets.push_back({"planner.ompl.time_limit", real(*o.time_limit_s),
                        "--time-limit " + real(*o.time_limit_s)});
      }
      const sim::Scenario sc = sim::loadMission(o.scenario_path, sets, o.load);
      if (k == 0) {
        entry.common = {{"planner.resolution", real(sc.planner.resolution_m)},
                        {"planner.safety_radius", real(sc.planner.safety_radius_m)},
                        {"vehicle.collision_radius", real(sc.vehicle.collision_radius_m)}};
      }
      const sim::MissionPlan plan = sim::planMission(sc);
      BenchmarkLog::Properties run;
      run["seed INTEGER"] = std::to_string(sc.sim.seed);
      run["time REAL"] = real(plan.time_ms / 1000.0);
      run["solved BOOLEAN"] = plan.found() ? "1" : "0";
      run["status ENUM"] = std::to_string(static_cast<int>(omplStatus(plan.status)));
      run["setup time REAL"] = real(plan.grid_ms / 1000.0);
      run["graph states INTEGER"] =
          plan.nodes_expanded ? std::to_string(*plan.nodes_expanded) : std::string();
      run["iterations INTEGER"] = plan.iterations ? std::to_string(*plan.iterations) : "";
      if (plan.found()) {
        run["solution length REAL"] = real(plan.path_length_m);
        run["solution clearance REAL"] =
            real(referenceClearance_m(plan, geometry, sc.vehicle.collision_radius_m));
        run["time to first solution REAL"] =
            real((plan.first_solution_ms ? *plan.first_solution_ms : plan.time_ms) / 1000.0);
      }
      std::vector<BenchmarkLog::Properties> progress = progressOf(plan);
      any_progress = any_progress || !progress.empty();
      entry.runs.push_back(std::move(run));
      entry.progress.push_back(std::move(progress));
      if (!o.quiet) {
        std::cerr << "uavsim: bench-planner " << name << " run " << k + 1 << "/" << o.runs << ": "
                  << (plan.found() ? "found, " + real(plan.path_length_m) + " m" : "no path")
                  << "\n";
      }
    }
    if (!any_progress) entry.progress.clear();
    log.planners.push_back(std::move(entry));
  }
  log.total_time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  sim::writeFilesAtomically(dir, {{"planner_bench.log", formatBenchmarkLog(log)}});
  std::cout << "wrote " << (dir / "planner_bench.log").string() << "\n";
  return 0;
}

}  // namespace uavsim::apps
