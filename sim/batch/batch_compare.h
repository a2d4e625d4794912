#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>

#include "sim/report/batch_comparison.h"

namespace uavsim::sim {

struct CompareOptions {
  int resamples = 2000;  // bootstrap draws per metric
  std::uint64_t bootstrap_seed = 1;
  std::function<void(std::size_t, std::size_t)> progress;  // as compareBatches() calls it
};

// `uavsim compare A B`: reads both batch folders (manifest.json, runs.csv) and compares
// B against A (sim/report/batch_comparison.h).
//
// Same family: the two batches fly the same task, so their numbers compare: the same
// world (manifest `world`) and the same mission (type, start, goal, line or pad, from
// each scenario file loaded with its --sets, paths relative to the current folder as in
// the replay commands). Anything else may differ: controller, planner, trajectory,
// variations, seeds, run counts.
//
// Paired (run i of A against run i of B, Wilcoxon signed-rank): the same base seed and
// runs, the same variations with the very values drawn in every run, and the same random
// obstacles in every run (generated for both and compared object by object); otherwise
// independent samples (Mann-Whitney U). The reason is part of the result.
//
// Throws LoadError (exit 2) naming the folder for a folder that is no finished batch
// (a shard folder is fine when finished), a scenario file that cannot be loaded, and
// two batches of different families, saying what differs.
BatchComparison compareBatchFolders(const std::filesystem::path& a, const std::filesystem::path& b,
                                    const CompareOptions& options);

// Writes compare.json and compare.html into `out_dir` (created), atomically.
void writeComparison(const std::filesystem::path& out_dir, const BatchComparison& comparison);

}  // namespace uavsim::sim
