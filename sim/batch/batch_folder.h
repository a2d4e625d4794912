#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "sim/batch/batch_manifest.h"
#include "sim/batch/batch_runs_csv.h"

namespace uavsim::sim {

// A batch output folder as read back: manifest.json and the complete rows of runs.csv.
struct BatchFolder {
  BatchManifest manifest;
  std::vector<RunsCsvRow> rows;  // as in the file; lines cut short by a kill are dropped
  bool clean = true;             // false when runs.csv held something beyond complete rows
};

// Reads `dir`: its manifest and, if present, runs.csv, whose header must be
// manifest.columns and whose rows must be runs of the manifest's shard with their
// seeds, each once, success exactly when failure is empty. A last line cut short (a kill) is
// dropped and `clean` is false. `layout` gives the columns. Throws LoadError for a folder
// without a manifest, with another header, a runs.csv larger than its runs can fill, or a
// row that breaks these rules (FILE:LINE).
BatchFolder readBatchFolder(const std::filesystem::path& dir, const RunsCsvLayout& layout);

// The most bytes runsCsvLine() writes for one row of `layout`.
std::uintmax_t runsCsvRowBytesBound(const RunsCsvLayout& layout);
// The largest magnitude of a metric in runs.csv: beyond it a value is not a flight's.
inline constexpr double kMaxRunsCsvMagnitude = 1e100;

// What an output folder holds, told by its files: a batch or a shard of one
// (manifest.json; a shard has shard_count > 1), a run or a plan of its scenario (trajectory.csv,
// plan.json: `run` and `plan` share the default out/<scenario>/), a comparison (compare.json),
// a planner benchmark (planner_bench.json or .log), or nothing known.
enum class FolderKind { kEmpty, kRun, kBatch, kShard, kOther, kComparison, kBenchmark };
FolderKind folderKind(const std::filesystem::path& dir);
const char* folderKindName(FolderKind kind);

// Refuses (LoadError) to write a result of `wanted` kind (kRun, kBatch, kShard, kComparison or
// kBenchmark) into a folder holding another kind, so one never overwrites the other: a run
// into a batch folder, a merge into a shard, a comparison into a batch. A batch folder may be
// written again by the same batch (resume).
void requireFolderFor(const std::filesystem::path& dir, FolderKind wanted, const std::string& flag);

// Removes the temporary files a killed writer left (".NAME.tmp.PID"), once the folder
// is locked so that no live writer owns them. Returns how many.
int removeStaleTemporaries(const std::filesystem::path& dir);

// The final files of a batch, written atomically into `dir`: runs.csv (header, rows
// sorted by run), summary.json and report.html (with the 3D overlay `overlay_glb`, when
// given). Rows must be distinct runs.
void writeBatchOutputs(const std::filesystem::path& dir, const BatchManifest& manifest,
                       const RunsCsvLayout& layout, std::vector<RunsCsvRow> rows,
                       const std::string& overlay_glb = "");

}  // namespace uavsim::sim
