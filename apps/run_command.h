#pragma once

#include <optional>
#include <string>
#include <vector>
#include "sim/scenario/input_limits.h"

namespace uavsim::apps {

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;            // empty: out/<scenario name>/
  std::vector<std::string> sets;  // KEY=VALUE
  bool has_seed = false;
  unsigned long long seed = 0;
  bool quiet = false;
  bool no_scene = false;  // --no-scene: no scene.glb and no 3D view in report.html
  // --batch-run K: fly run K of the scenario's Monte Carlo batch (its run seed, sampled
  // values and random obstacles), exactly as `uavsim batch` flew it.
  std::optional<long long> batch_run;
  // --save-map PATH: write the final online map (OctoMap .bt) there; needs a range sensor.
  std::string save_map;
  sim::LoadOptions load;  // --allow-large
};

// `uavsim run`: one flight, writing summary.json, trajectory.csv, clearance.csv, scene.glb
// (unless no_scene) and report.html.
// Returns the exit code; throws sim::LoadError for bad input.
int runCommand(const RunOptions& options);

// `uavsim validate`: loads each scenario or world file. Returns 0 when all are valid,
// 2 otherwise (each error printed on stderr).
int validateCommand(const std::vector<std::string>& files, const std::vector<std::string>& sets,
                    bool quiet, const sim::LoadOptions& load = {});

}  // namespace uavsim::apps
