#pragma once

#include <string>
#include <vector>
#include "sim/scenario/input_limits.h"

namespace uavsim::apps {

struct PlanOptions {
  std::string scenario_path;
  std::string out_dir;            // empty: out/<scenario name>/
  std::vector<std::string> sets;  // KEY=VALUE
  bool quiet = false;
  sim::LoadOptions load;  // --allow-large
};

// `uavsim plan`: plans the scenario's mission, no flight; writes plan.json. A planner
// that finds no path is still a result (found: false, exit 0). Throws sim::LoadError.
int planCommand(const PlanOptions& options);

}  // namespace uavsim::apps
