#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "sim/report/batch_comparison.h"

namespace uavsim::sim {

struct CompareOptions {
  int resamples = 2000;  // bootstrap draws per metric
  std::uint64_t bootstrap_seed = 1;
  std::string label_a = "A", label_b = "B";                // the names the outputs give the batches
  std::function<void(std::size_t, std::size_t)> progress;  // as compareBatches() calls it
};

// `uavsim compare A B`: reads both batch folders (manifest.json, runs.csv) and compares
// B against A (sim/report/batch_comparison.h).
//
// Same family: the two batches fly the same task, so their numbers compare: the same
// world (manifest `world`) and the same mission (type, start, goal, line or pad, from
// each scenario file loaded with its --sets; the file is found from the manifest wherever
// compare runs: locateScenarioFile()). Anything else may differ: controller, planner,
// trajectory, variations, seeds, run counts; the comparison lists what does (differences:
// the --sets, the scenario and world files and their contents, seeds, runs, builds).
//
// Paired (run i of A against run i of B, Wilcoxon signed-rank): the same base seed and
// runs, the same variations with the very values drawn in every run, and the same random
// obstacles in every run (generated for both and compared object by object); otherwise
// independent samples (Mann-Whitney U). The reason is part of the result.
//
// Throws LoadError (exit 2) naming the folder for a folder that is no finished batch
// (a shard folder is fine when finished), a scenario file that cannot be found or loaded or
// whose files changed since the batch ran (the manifest's content hash), and two batches of
// different families, saying what differs.
BatchComparison compareBatchFolders(const std::filesystem::path& a, const std::filesystem::path& b,
                                    const CompareOptions& options);

// Writes compare.json and compare.html into `out_dir` (created), atomically.
void writeComparison(const std::filesystem::path& out_dir, const BatchComparison& comparison);

}  // namespace uavsim::sim
