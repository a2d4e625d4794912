#include "sim/batch/batch_merge.h"

#include <set>

#include "sim/batch/batch_folder.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim {
namespace {

RunsCsvLayout layoutOf(const BatchManifest& m, const std::filesystem::path& dir) {
  try {
    return runsCsvLayoutFromHeader(m.columns);
  } catch (const std::invalid_argument& e) {
    throw LoadError((dir / "manifest.json").string(), 0, 0, e.what());
  }
}

}  // namespace

void mergeBatches(const std::vector<std::filesystem::path>& dirs,
                  const std::filesystem::path& out_dir) {
  if (dirs.empty()) throw LoadError("merge", 0, 0, "give the shard folders to merge");
  // A merge writes a whole batch: never over a shard (one of its inputs) or a run.
  requireFolderFor(out_dir, FolderKind::kBatch, "--out");
  std::vector<BatchFolder> shards;
  // Each folder is read with the columns of its own manifest.
  for (const std::filesystem::path& dir : dirs) {
    const BatchManifest m = BatchManifest::read(dir / "manifest.json");
    shards.push_back(readBatchFolder(dir, layoutOf(m, dir)));
  }
  const BatchManifest& first = shards.front().manifest;
  std::set<int> seen;
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const BatchManifest& m = shards[k].manifest;
    const std::string where = dirs[k].string();
    requireSameBatch(m, first, where + " (against " + dirs.front().string() + ")", false);
    if (m.shard_count != first.shard_count) {
      throw LoadError(where, 0, 0,
                      "is shard " + std::to_string(m.shard_index) + "/" +
                          std::to_string(m.shard_count) + " but " + dirs.front().string() +
                          " is one of " + std::to_string(first.shard_count) +
                          " shards; merge the shards of one split");
    }
    if (!seen.insert(m.shard_index).second) {
      throw LoadError(where, 0, 0,
                      "shard " + std::to_string(m.shard_index) + " is given twice; give each once");
    }
    if (static_cast<std::int64_t>(shards[k].rows.size()) != m.shardRuns()) {
      throw LoadError(where, 0, 0,
                      "shard " + std::to_string(m.shard_index) + " is unfinished (" +
                          std::to_string(shards[k].rows.size()) + " of " +
                          std::to_string(m.shardRuns()) +
                          " runs); re-run its uavsim batch command to finish it");
    }
  }
  for (int k = 0; k < first.shard_count; ++k) {
    if (!seen.count(k)) {
      throw LoadError("merge", 0, 0,
                      "shard " + std::to_string(k) + "/" + std::to_string(first.shard_count) +
                          " is missing; give every shard folder of the batch");
    }
  }
  BatchManifest merged = first;
  merged.shard_index = 0;
  merged.shard_count = 1;
  // Where the scenario is, seen from the merged folder (the shards' say it from theirs).
  if (!first.scenario_path.empty()) setScenarioPaths(merged, first.scenario_path, out_dir);
  // Over a batch folder only of this very batch (a merge done again), never of another.
  if (folderKind(out_dir) == FolderKind::kBatch) {
    requireSameBatch(BatchManifest::read(out_dir / "manifest.json"), merged,
                     "--out " + out_dir.string(), true);
  }
  std::vector<RunsCsvRow> rows;
  for (BatchFolder& s : shards) {
    for (RunsCsvRow& r : s.rows) rows.push_back(std::move(r));
  }
  writeBatchOutputs(out_dir, merged, layoutOf(first, dirs.front()), std::move(rows));
}

}  // namespace uavsim::sim
