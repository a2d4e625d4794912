#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/report/output_files.h"
#include "sim/scenario/override.h"

namespace uavsim::apps {

// The overrides of `--set KEY=VALUE` arguments; throws sim::LoadError.
std::vector<sim::Override> parseSets(const std::vector<std::string>& sets);

// A flag's unsigned integer, strictly: digits only, no sign, at most 2^64 - 1 (CLI11 wraps
// -1 to 2^64 - 1). Throws sim::LoadError naming the flag.
std::uint64_t parseUnsigned(const std::string& flag, const std::string& text);

// A folder a command will write into, checked before anything is computed
// (sim/report/output_files.h).
using sim::checkOutputFolder;

// What a batch (and a merge) writes into its folder; .lock is the batch's lock.
inline const std::vector<std::string> kBatchOutputFiles = {"manifest.json", "runs.csv",
                                                           "summary.json", "report.html", ".lock"};

// What `uavsim run --help` adds after the options: the exit codes, the files a run writes
// (sim/report/run_outputs.h) and the planner types (planner.type).
std::string runHelpFooter();
// Makes SIGINT and SIGTERM stop the work between runs instead of killing it (a second one kills
// as usual); the flag holds the signal once one came (0 before).
const std::atomic<int>& installStopHandlers();

// `--out`, or out/<scenario name>/ with the name made a safe folder name.
std::filesystem::path outputDir(const std::string& out_dir, const std::string& scenario_name);

}  // namespace uavsim::apps
