#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/input_limits.h"
#include "sim/scenario/override.h"

namespace uavsim::sim {

struct TuneOptions {
  std::string scenario_path;
  std::vector<Override> sets;            // --set, applied to every candidate
  std::vector<std::string> params;       // --param KEY=LO:HI[:log], without the flag
  std::string objective;                 // minimised
  std::vector<std::string> constraints;  // LHS <= RHS or LHS >= RHS
  std::int64_t runs = 0;                 // per candidate
  int budget = 0;                        // candidates
  int jobs = 0;                          // threads of each batch; 0: one per core
  std::optional<std::uint64_t> seed;     // base seed of the candidates' batches and the
                                         // optimiser's; none: the scenario's monte_carlo.seed
  std::string algorithm;                 // empty: bobyqa, or cobyla with constraints
  std::int64_t check_runs = 200;         // fresh runs of the start and the best; 0: none
  std::filesystem::path out_dir;
  // As BatchOptions::stop: no new run, no new candidate once it is non-zero.
  const std::atomic<int>* stop = nullptr;
  LoadOptions load;  // of the scenario's loads (--allow-large)
};

// One candidate as it finished, for a progress display.
struct TuneProgress {
  int candidate = 0;  // 0-based
  int budget = 0;
  bool resumed = false;  // read back from its kept batch, not flown now
  std::string params;    // KEY=VALUE, ...
  std::optional<double> objective;
  bool feasible = true;
  int best = 0;  // the best candidate so far
  std::optional<double> best_objective;
  double wall_time_s = 0.0;  // of its batch
};

struct TuneOutcome {
  int candidates = 0;
  int resumed = 0;  // of them, read back from kept batches
  int best = 0;
  bool best_feasible = true;
  std::string stop_reason;  // budget | converged | roundoff
  bool checked = false;     // the start and the best flown on fresh seeds
  int stopped_by = 0;       // the signal that stopped the tune; 0 when it finished
};

// `uavsim tune` (docs/tune.md): the parameters tuned by NLopt against the objective, every
// candidate a batch of `runs` runs with one base seed (so every candidate flies the same run
// seeds: common random numbers) kept in out_dir/candidates/NNNN/; the start is candidate 0.
// Writes tune.json after every candidate (finished: false until the end), then best.set,
// best.yaml, the fresh-seed check (out_dir/check/: the start and the best, compare.json and
// compare.html) and tune.html. A kill loses only the runs in flight: the same call replays
// the optimiser from the kept batches, which gives the same candidates, and goes on.
// Throws LoadError (exit 2) for bad input before anything is flown, and for an out_dir that
// holds another tune or another kind of result.
TuneOutcome runTune(const TuneOptions& options,
                    const std::function<void(const TuneProgress&)>& progress = {});

// The algorithms --algorithm takes, NLopt's derivative-free ones: bobyqa, cobyla, neldermead,
// sbplx (local), crs2, isres (global); cobyla and isres take constraints.
const std::vector<std::string>& tuneAlgorithms();

}  // namespace uavsim::sim
