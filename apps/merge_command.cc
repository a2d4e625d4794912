#include "apps/merge_command.h"

#include <iostream>

#include "apps/command_support.h"
#include "sim/batch/batch_folder.h"
#include "sim/batch/batch_merge.h"

namespace uavsim::apps {

int mergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                 bool quiet) {
  std::vector<std::filesystem::path> dirs(shard_dirs.begin(), shard_dirs.end());
  std::vector<std::filesystem::path> inputs;
  for (const std::filesystem::path& d : dirs) {
    for (const char* f : {"manifest.json", "runs.csv"}) inputs.push_back(d / f);
  }
  sim::requireFolderFor(out_dir, sim::FolderKind::kBatch, "--out");  // a shard is an input
  checkOutputFolder(out_dir, "--out", kBatchOutputFiles, inputs);
  sim::mergeBatches(dirs, out_dir);
  if (!quiet) std::cerr << "uavsim: merged " << dirs.size() << " shards\n";
  const std::filesystem::path out(out_dir);
  for (const char* f : {"runs.csv", "summary.json", "report.html"}) {
    std::cout << "wrote " << (out / f).string() << "\n";
  }
  return 0;
}

}  // namespace uavsim::apps
