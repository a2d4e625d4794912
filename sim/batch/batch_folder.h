#pragma once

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
// seeds (anything else is dropped and `clean` is false). `layout` gives the columns.
// Throws LoadError for a folder without a manifest or with another header.
BatchFolder readBatchFolder(const std::filesystem::path& dir, const RunsCsvLayout& layout);

// The final files of a batch, written atomically into `dir`: runs.csv (header, rows
// sorted by run), summary.json and report.html (with the 3D overlay `overlay_glb`, when
// given). Rows must be distinct runs.
void writeBatchOutputs(const std::filesystem::path& dir, const BatchManifest& manifest,
                       const RunsCsvLayout& layout, std::vector<RunsCsvRow> rows,
                       const std::string& overlay_glb = "");

}  // namespace uavsim::sim
