#include "sim/batch/batch_summary.h"

#include <cstdlib>
#include <map>

#include "sim/report/monte_carlo_stats.h"

namespace uavsim::sim {

nlohmann::ordered_json batchSummaryJson(const BatchManifest& m, const RunsCsvLayout& layout,
                                        const std::vector<RunsCsvRow>& rows) {
  using json = nlohmann::ordered_json;
  json j;
  j["scenario"] = m.scenario;
  j["seed"] = m.seed;
  j["shard"] = {m.shard_index, m.shard_count};
  j["runs"] = rows.size();
  long long successes = 0;
  json failures = json::object();
  // Every reason a run can end with, 0 when none did, so that every batch has the same keys.
  for (const Failure f : kFailureReasons) failures[failureName(f)] = 0;
  failures["error"] = 0;
  json failed = json::array();
  for (const RunsCsvRow& r : rows) {
    if (r.success) {
      ++successes;
      continue;
    }
    const std::string& reason = r.failure;
    failures[reason] = failures.value(reason, 0) + 1;
    failed.push_back({{"run", r.run},
                      {"seed", r.seed},
                      {"failure", reason},
                      {"detail", r.detail},
                      {"replay", replayCommand(m, r.run)}});
  }
  j["successes"] = successes;
  if (rows.empty()) {
    j["success_rate"] = nullptr;
    j["success_rate_ci95"] = nullptr;
  } else {
    const auto n = static_cast<long long>(rows.size());
    const auto [lo, hi] = wilsonInterval(successes, n);
    j["success_rate"] = static_cast<double>(successes) / static_cast<double>(n);
    j["success_rate_ci95"] = {lo, hi};
  }
  j["failures"] = failures;
  json metrics = json::object();
  for (std::size_t c = 0; c < layout.metrics.size(); ++c) {
    std::vector<double> values;
    for (const RunsCsvRow& r : rows) {
      if (r.metrics[c]) values.push_back(*r.metrics[c]);
    }
    if (values.empty()) {
      metrics[layout.metrics[c]] = nullptr;
      continue;
    }
    const MetricStats s = metricStats(std::move(values));
    metrics[layout.metrics[c]] = {{"count", s.count}, {"mean", s.mean}, {"std", s.std},
                                  {"min", s.min},     {"p50", s.p50},   {"p95", s.p95},
                                  {"max", s.max}};
  }
  j["metrics"] = metrics;
  j["failed_runs"] = failed;
  return j;
}

}  // namespace uavsim::sim
