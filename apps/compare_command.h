#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace uavsim::apps {

struct CompareCommandOptions {
  std::string a_dir, b_dir;          // batch output folders: B is compared against A
  std::string out_dir;               // empty: out/compare/
  int resamples = 2000;              // --bootstrap
  std::uint64_t bootstrap_seed = 1;  // --seed
  std::vector<std::string> labels;   // --label A=NAME, --label B=NAME
  bool quiet = false;
};

// `uavsim compare A B`: compare.json and compare.html of two batches of one scenario
// family (docs/batch.md, "Comparing batches"), and the success rates and the metrics
// whose p-value is under 0.05 on stdout, after what differs between the two. Returns the exit
// code; throws sim::LoadError for folders that are no finished batches or not of one family,
// and for a --label that is not A=NAME or B=NAME.
int compareCommand(const CompareCommandOptions& options);

}  // namespace uavsim::apps
