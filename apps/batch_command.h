#pragma once

#include <optional>
#include <string>
#include <vector>
#include "sim/scenario/input_limits.h"

namespace uavsim::apps {

struct BatchCommandOptions {
  std::string scenario_path;
  std::optional<long long> runs;           // --runs: monte_carlo.runs
  std::optional<unsigned long long> seed;  // --seed: monte_carlo.seed (the base seed)
  int jobs = 0;                            // 0: one per core
  std::string shard = "0/1";               // K/M
  std::string out_dir;                     // empty: out/<scenario name>/
  std::vector<std::string> sets;           // KEY=VALUE
  bool quiet = false;
  bool no_scene = false;  // --no-scene: no 3D overlay in report.html
  sim::LoadOptions load;  // --allow-large
};

// `uavsim batch`: a Monte Carlo batch into --out (runs.csv, summary.json, report.html,
// manifest.json), resuming what the folder already holds of the same batch. Progress on
// stderr: a bar on a terminal, a plain line every 5 s otherwise, nothing when quiet.
// Returns the exit code; throws sim::LoadError for bad input.
int batchCommand(const BatchCommandOptions& options);

// Parses "K/M"; throws sim::LoadError.
std::pair<int, int> parseShard(const std::string& text);

}  // namespace uavsim::apps
