#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>
#include "sim/scenario/input_limits.h"

namespace uavsim::apps {

struct TuneCommandOptions {
  std::string scenario_path;
  std::vector<std::string> params;  // KEY=LO:HI[:log]
  std::string objective;
  std::vector<std::string> constraints;
  long long runs = 0;
  int budget = 0;
  int jobs = 0;
  std::optional<std::uint64_t> seed;
  std::string algorithm;
  long long check_runs = 200;
  std::string out_dir;            // empty: out/<scenario name>/
  std::vector<std::string> sets;  // KEY=VALUE
  bool quiet = false;
  sim::LoadOptions load;  // --allow-large
};

// `uavsim tune` (docs/tune.md): a line per candidate on stderr unless quiet; the best
// candidate and the files on stdout. SIGINT and SIGTERM stop it between runs (the same
// command resumes). Returns the exit code; throws sim::LoadError for bad input.
int tuneCommand(const TuneCommandOptions& options);

}  // namespace uavsim::apps
