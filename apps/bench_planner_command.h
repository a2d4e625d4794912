#pragma once

#include <string>
#include "sim/scenario/input_limits.h"

namespace uavsim::apps {

struct BenchPlannerOptions {
  std::string map_path;   // Moving AI .3dmap
  std::string scen_path;  // Moving AI .3dmap.3dscen
  // astar (26-connected, octile), astar_euclidean, or dijkstra (no heuristic).
  std::string planner = "astar";
  // The grid search: jps (jump point search, the default) or astar; the same costs.
  std::string search = "jps";
  int limit = 0;        // the first `limit` problems of the file; 0 = all
  std::string out_dir;  // empty: out/<map file name without extension>/
  bool quiet = false;   // no progress on stderr
  sim::LoadOptions load;  // --allow-large
};

// `uavsim bench-planner`: solves a Moving AI 3D benchmark (grid cells 1:1, no inflation,
// resolution 1) and writes DIR/planner_bench.json (SCENARIO_FORMAT.md), through a temporary
// file renamed into place. Returns 0 when the benchmark ran, whatever its results; 2, with
// "FILE:LINE: error: ..." on stderr, for a malformed or unreadable map or scenario, a problem
// outside the map, or a bad option. Failing to write the output throws std::runtime_error.
int benchPlannerCommand(const BenchPlannerOptions& options);

}  // namespace uavsim::apps
