#include "sim/batch/batch_summary.h"

#include <gtest/gtest.h>

namespace uavsim::sim {
namespace {

BatchManifest manifest() {
  BatchManifest m;
  m.scenario = "s";
  m.scenario_file = "s.yaml";
  m.runs = 2;
  return m;
}

TEST(BatchSummary, EveryFailureReasonIsListedWithZeroWhenNoRunFailedSo) {
  const RunsCsvLayout layout = runsCsvLayout(MonteCarloParams{});
  FlightResult ok;
  ok.success = true;
  const std::vector<RunsCsvRow> rows{runsCsvRow(layout, 0, 1, ok, {}),
                                     runsCsvRow(layout, 1, 2, ok, {})};
  const auto j = batchSummaryJson(manifest(), layout, rows);
  const auto& f = j["failures"];
  for (const Failure reason : kFailureReasons) {
    ASSERT_TRUE(f.contains(failureName(reason))) << failureName(reason);
    EXPECT_EQ(f[failureName(reason)], 0) << failureName(reason);
  }
  EXPECT_EQ(f["blocked"], 0);
  EXPECT_EQ(f["error"], 0);
  EXPECT_EQ(f.size(), std::size(kFailureReasons) + 1);
}

TEST(BatchSummary, ABlockedRunIsCountedUnderItsReason) {
  const RunsCsvLayout layout = runsCsvLayout(MonteCarloParams{});
  FlightResult ok, blocked;
  ok.success = true;
  blocked.failure = Failure::kBlocked;
  const std::vector<RunsCsvRow> rows{runsCsvRow(layout, 0, 1, ok, {}),
                                     runsCsvRow(layout, 1, 2, blocked, {})};
  const auto j = batchSummaryJson(manifest(), layout, rows);
  EXPECT_EQ(j["failures"]["blocked"], 1);
  EXPECT_EQ(j["successes"], 1);
  ASSERT_EQ(j["failed_runs"].size(), 1u);
  EXPECT_EQ(j["failed_runs"][0]["failure"], "blocked");
}

}  // namespace
}  // namespace uavsim::sim
