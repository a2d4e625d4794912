#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "sim/batch/batch_manifest.h"
#include "sim/batch/batch_runs_csv.h"

namespace uavsim::sim {

// summary.json of a batch (SCENARIO_FORMAT.md), from the rows of its runs.csv, so a
// batch and a merge of its shards reduce the very same numbers:
//   scenario, seed, shard [K, M], runs (rows), successes, success_rate,
//   success_rate_ci95 (Wilson, z = 1.96), failures (count per reason, every reason
//   listed), metrics (per runs.csv metric over the rows where it is not empty:
//   count, mean, std (n - 1), min, p50, p95, max (numpy's linear percentiles); null
//   when no row has it), failed_runs ([{run, seed, failure, detail, replay}]).
nlohmann::ordered_json batchSummaryJson(const BatchManifest& manifest, const RunsCsvLayout& layout,
                                        const std::vector<RunsCsvRow>& rows);

}  // namespace uavsim::sim
