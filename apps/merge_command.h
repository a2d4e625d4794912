#pragma once

#include <string>
#include <vector>

namespace uavsim::apps {

// `uavsim merge DIR... --out DIR`: joins the shards of one batch. Returns the exit
// code; throws sim::LoadError for shards that do not make one batch.
int mergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                 bool quiet);

}  // namespace uavsim::apps
