#include "apps/bench_planner_command.h"

#include "apps/command_support.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <sys/resource.h>
#include <nlohmann/json.hpp>

#include "planning/astar.h"
#include "planning/brick_grid.h"
#include "planning/jump_point_search.h"
#include "planning/movingai.h"
#include "sim/batch/batch_folder.h"
#include "sim/report/output_files.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"

namespace uavsim::apps {
namespace {

// A cost differing from the published optimum by more than this is a mismatch (the contract).
constexpr double kCostTolerance = 1e-4;

// Linear interpolation between order statistics (numpy's default); v must not be empty.
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double rank = p * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

bool plannerOptions(const std::string& name, planning::AStarOptions* options) {
  if (name == "astar") {
    *options = {planning::Connectivity::k26, planning::Heuristic::kOctile};
  } else if (name == "astar_euclidean") {
    *options = {planning::Connectivity::k26, planning::Heuristic::kEuclidean};
  } else if (name == "dijkstra") {
    *options = {planning::Connectivity::k26, planning::Heuristic::kZero};
  } else {
    return false;
  }
  return true;
}

}  // namespace

namespace {

// A FIFO or a device (/dev/zero) would hang or grow without end; a header asking for a grid
// whose search may need more memory than InputLimits::kMaxPlannerBytes (or more cells than 32-bit
// indices hold) is refused before its grid is allocated.
void checkBenchFile(const std::string& path, const std::string& flag, bool map, bool jump_point,
                    const sim::LoadOptions& load) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw sim::LoadError(
        path, 0, 0,
        flag + ": " +
            (std::filesystem::exists(path, ec) ? "not a regular file" : "file not found"));
  }
  if (!map) return;
  std::ifstream in(path);
  std::string word;
  double x = 0, y = 0, z = 0;
  if (!(in >> word >> x >> y >> z && word == "voxel")) return;  // the parser says what is wrong
  const double cells = x * y * z;
  if (cells > static_cast<double>(sim::InputLimits::kMaxLazyGridCells)) {
    throw sim::LoadError(path, 1, 1,
                         flag + ": the map's grid of " + sim::formatCount(cells) +
                             " cells is above 2^31 - 1 (its cells are 32-bit indices)");
  }
  if (load.allow_large) return;
  const double bytes =
      sim::searchBytes(cells, jump_point, true, sim::InputLimits::kMaxAStarExpansions);
  if (bytes > sim::InputLimits::kMaxPlannerBytes) {
    throw sim::LoadError(
        path, 1, 1,
        flag + ": the map's grid of " + sim::formatCount(cells) + " cells and " +
            (jump_point ? "jump point search" : "A*") + " may need " + sim::formatBytes(bytes) +
            ", above the " + sim::formatBytes(sim::InputLimits::kMaxPlannerBytes) +
            " a planner may use" + (jump_point ? "" : " (--search jps needs less)") +
            " (--allow-large lifts this)");
  }
}

}  // namespace

int benchPlannerCommand(const BenchPlannerOptions& o) {
  planning::AStarOptions astar_options;
  if (!plannerOptions(o.planner, &astar_options)) {
    std::cerr << "uavsim bench-planner: error: unknown planner '" << o.planner
              << "' (choose astar, astar_euclidean or dijkstra)\n";
    return 2;
  }
  if (o.limit < 0) {
    std::cerr << "uavsim bench-planner: error: --limit must be >= 0 (0 runs every problem), got "
              << o.limit << "\n";
    return 2;
  }
  const bool jps = o.search == "jps";
  checkBenchFile(o.map_path, "--map", true, jps, o.load);
  checkBenchFile(o.scen_path, "--scen", false, jps, o.load);
  // The budget of the scenario loader's searches: memory and time bounded before the first.
  astar_options.max_expansions = o.load.allow_large ? 0 : sim::InputLimits::kMaxAStarExpansions;
  std::optional<planning::OccupancyGrid> grid;
  planning::MovingAiScenario scenario;
  try {
    grid.emplace(planning::loadMovingAiMap(o.map_path));
    scenario = planning::loadMovingAiScenario(o.scen_path);
  } catch (const std::runtime_error& e) {  // MovingAiParseError included
    std::cerr << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path dir =
      o.out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(o.map_path).stem()
                        : std::filesystem::path(o.out_dir);
  checkOutputFolder(dir, "--out", {"planner_bench.json"}, {o.map_path, o.scen_path});
  sim::requireFolderFor(dir, sim::FolderKind::kBenchmark, "--out");
  size_t count = scenario.problems.size();
  if (o.limit > 0) count = std::min(count, static_cast<size_t>(o.limit));
  for (size_t i = 0; i < count; ++i) {
    const planning::MovingAiProblem& p = scenario.problems[i];
    for (const Eigen::Vector3i& cell : {p.start, p.goal}) {
      if (!grid->contains(cell)) {
        std::cerr << o.scen_path << ":" << p.line
                  << ": error: " << (cell == p.start ? "start" : "goal") << " " << cell.transpose()
                  << " is outside the map " << o.map_path << " of " << grid->size().transpose()
                  << " voxels\n";
        return 2;
      }
    }
  }
  const std::string map_name = std::filesystem::path(o.map_path).filename().string();
  if (!o.quiet && scenario.map_name != map_name) {
    std::cerr << o.scen_path << ":2: warning: the scenario names map '" << scenario.map_name
              << "' but runs on '" << map_name << "'\n";
  }
  if (!o.quiet) {
    std::cerr << "uavsim: bench-planner " << o.planner << " on " << map_name << ": " << count
              << " problems\n";
  }

  std::optional<planning::AStar> astar;
  std::optional<planning::BrickGrid> bricks;
  std::optional<planning::JumpPointSearch> jump;
  if (jps) {
    bricks.emplace(*grid);
    jump.emplace(*bricks, astar_options);
  } else {
    astar.emplace(*grid, astar_options);
  }
  std::vector<double> times_ms, expanded, scanned, reached;
  times_ms.reserve(count);
  expanded.reserve(count);
  int64_t solved = 0, mismatches = 0;
  double max_error = 0;
  for (size_t i = 0; i < count; ++i) {
    const planning::MovingAiProblem& p = scenario.problems[i];
    const planning::AStarResult r =
        jps ? jump->plan(p.start, p.goal) : astar->plan(p.start, p.goal);
    times_ms.push_back(r.time_ms);
    expanded.push_back(static_cast<double>(r.nodes_expanded));
    scanned.push_back(static_cast<double>(r.cells_scanned));
    reached.push_back(static_cast<double>(r.cells_reached));
    if (r.found()) {
      ++solved;
      const double error = std::abs(r.cost_m - p.optimal_cost);
      max_error = std::max(max_error, error);
      if (error > kCostTolerance) ++mismatches;
    } else {
      ++mismatches;  // a problem with a published optimum that went unsolved
    }
    if (!o.quiet && count >= 10 && (i + 1) % (count / 10) == 0 && i + 1 < count) {
      std::cerr << "  " << (i + 1) << " / " << count << "\n";
    }
  }

  nlohmann::json j;
  j["map"] = map_name;
  j["planner"] = o.planner;
  j["search"] = o.search;
  j["problems"] = count;
  j["solved"] = solved;
  j["cost_mismatches"] = mismatches;
  j["max_abs_cost_error"] = solved > 0 ? nlohmann::json(max_error) : nlohmann::json(nullptr);
  if (count > 0) {
    j["time_ms"] = {{"mean", mean(times_ms)},
                    {"p50", percentile(times_ms, 0.5)},
                    {"p95", percentile(times_ms, 0.95)},
                    {"max", percentile(times_ms, 1.0)}};
    j["nodes_expanded"] = {{"mean", mean(expanded)},
                           {"p50", percentile(expanded, 0.5)},
                           {"max", percentile(expanded, 1.0)}};
    if (jps) {
      j["cells_scanned"] = {{"mean", mean(scanned)},
                            {"p50", percentile(scanned, 0.5)},
                            {"max", percentile(scanned, 1.0)}};
      j["cells_reached"] = {{"mean", mean(reached)},
                            {"p50", percentile(reached, 0.5)},
                            {"max", percentile(reached, 1.0)}};
    }
  } else {
    j["time_ms"] = {{"mean", nullptr}, {"p50", nullptr}, {"p95", nullptr}, {"max", nullptr}};
    j["nodes_expanded"] = {{"mean", nullptr}, {"p50", nullptr}, {"max", nullptr}};
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  j["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  sim::writeFilesAtomically(dir, {{"planner_bench.json", j.dump(2) + "\n"}});
  std::cout << "solved " << solved << " / " << count << ", " << mismatches << " cost mismatches";
  if (count > 0) std::cout << ", p50 " << percentile(times_ms, 0.5) << " ms";
  std::cout << "\nwrote " << (dir / "planner_bench.json").string() << "\n";
  return 0;
}

}  // namespace uavsim::apps
