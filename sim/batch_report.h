#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace uavsim::sim {

// report.html of a batch: self-contained (no script, no fetch): the success rate with
// its interval, failures by reason, the metrics table and, for each failed run, the
// command that replays it. Built from the batch summary.json alone.
std::string batchReportHtml(const nlohmann::ordered_json& batch_summary);

}  // namespace uavsim::sim
