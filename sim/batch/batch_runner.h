#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/scenario/input_limits.h"
#include "sim/scenario/override.h"

namespace uavsim::sim {

struct BatchOptions {
  std::string scenario_path;
  std::vector<Override> sets;  // --set, with --runs and --seed as monte_carlo.runs / .seed
  int jobs = 0;                // threads; 0: one per core
  int shard_index = 0;         // run only the runs i with i mod shard_count == shard_index
  int shard_count = 1;
  std::filesystem::path out_dir;
  // Build what every run uses (clearance BVHs) once per batch when the runs' worlds are
  // all the scenario's world. Off only to measure what it saves.
  bool share_world_data = true;
  // The report's 3D overlay of the paths flown by this call (--no-scene: none).
  bool overlay = true;
  // When it becomes non-zero (a signal number, set by a handler), no new run starts: the
  // runs in flight finish and write their rows, and runBatch returns with `stopped_by`.
  const std::atomic<int>* stop = nullptr;
  LoadOptions load;  // of the scenario's load (--allow-large)
};

// Where a batch is, for a progress display.
struct BatchProgress {
  std::int64_t done = 0;      // rows in runs.csv, resumed ones included
  std::int64_t total = 0;     // runs of this shard
  std::int64_t resumed = 0;   // found finished in runs.csv at the start
  std::int64_t failures = 0;  // failed runs among `done`
  double elapsed_s = 0.0;     // since the first new run started
};

struct BatchOutcome {
  BatchProgress progress;
  bool shared_world_data = false;  // whether runs shared the clearance BVHs
  double wall_time_s = 0.0;
  int stopped_by = 0;  // the signal that stopped the batch early; 0 when it finished
};

// `uavsim batch`: flies every run of the shard not yet in `out_dir/runs.csv` on `jobs`
// threads, appending each row as it finishes (one write, then fdatasync, so a kill
// loses at most the runs in flight), then writes runs.csv in run order, summary.json
// and report.html (batch_folder.h). A run that throws is a row with failure "error".
// `progress` is called after each run (from the worker that finished it, one at a time).
// Throws LoadError for a bad scenario, shard or jobs, and for an out_dir that holds
// another batch (manifest.json), another kind of result, or a folder another batch has
// locked (an advisory flock on OUT/.lock, held while it runs); std::runtime_error when files cannot
// be written.
BatchOutcome runBatch(const BatchOptions& options,
                      const std::function<void(const BatchProgress&)>& progress = {});

}  // namespace uavsim::sim
