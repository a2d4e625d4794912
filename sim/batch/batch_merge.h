#pragma once

#include <filesystem>
#include <vector>

namespace uavsim::sim {

// `uavsim merge`: joins the shard folders of one batch into `out_dir`, whose files are
// then those of the batch run on one machine (manifest shard 0/1, runs.csv in run
// order, summary.json, report.html). Refuses (LoadError) shards of different batches
// (scenario content hash, base seed, runs, columns), a shard given twice, a missing
// shard and an unfinished one, naming the folder and what to do.
void mergeBatches(const std::vector<std::filesystem::path>& shard_dirs,
                  const std::filesystem::path& out_dir);

}  // namespace uavsim::sim
