#pragma once

#include <optional>
#include <string>
#include <vector>
#include "sim/scenario/input_limits.h"

namespace uavsim::apps {

struct BenchScenarioOptions {
  std::string scenario_path;
  std::vector<std::string> planners;  // planner.type names: astar, apf_aco, rrt_star, ...
  int runs = 1;
  std::optional<double> time_limit_s;  // sets planner.ompl.time_limit
  std::vector<std::string> sets;       // --set KEY=VALUE, applied to every run
  std::string out_dir;                 // empty: out/<scenario name>/
  bool quiet = false;
  sim::LoadOptions load;  // --allow-large
};

// `uavsim bench-planner --scenario S --planners P,Q --runs N [--time-limit T]`: plans the
// scenario's mission N times with each planner, run k (0-based) with sim.seed = the scenario's
// seed + k, exactly as `uavsim plan S --set planner.type=P --set sim.seed=SEED` (and
// `--set planner.ompl.time_limit=T`) would, and writes DIR/planner_bench.log in OMPL's
// benchmark log format (ompl_benchmark_log.h; docs/planning.md lists the properties).
// Returns 0 when the benchmark ran; 2 for a bad option; throws sim::LoadError for a bad
// scenario or override (exit 2 in main).
int benchScenarioCommand(const BenchScenarioOptions& options);

}  // namespace uavsim::apps
