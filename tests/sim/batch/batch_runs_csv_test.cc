#include "sim/batch/batch_runs_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace uavsim::sim {
namespace {

TEST(RunsCsvRow, ALineReadsBackAsTheVeryRowWritten) {
  MonteCarloParams mc;
  mc.variations.push_back({"vehicle.mass", Variation::Kind::kUniform, 2.0, 3.0, {}, {}, {}});
  mc.variations.push_back(
      {"planner.type", Variation::Kind::kChoice, 0, 0, {}, {"astar", "apf"}, {}});
  const RunsCsvLayout layout = runsCsvLayout(mc);
  FlightResult result;
  result.success = false;
  result.failure = Failure::kClearance;
  result.failure_detail = "came within 0.1 m of \"tree, 7\"\nagain";
  result.tracking_rmse_m = 0.1 + 0.2;  // not a short decimal
  result.energy_wh = std::numeric_limits<double>::denorm_min();
  result.clearance_per_object.push_back({"tree, 7", "tree", 0.1, 3.0, {}});
  const RunsCsvRow row = runsCsvRow(layout, 12, 987654321987654321ULL, result,
                                    {{"vehicle.mass", "2.5"}, {"planner.type", "apf"}});
  ASSERT_EQ(row.metrics.size(), layout.metrics.size());
  EXPECT_EQ(row.metric(layout, "tracking.rmse_m"), 0.1 + 0.2);
  EXPECT_FALSE(row.metric(layout, "landing.touchdown_time_s"));  // null: not a landing
  EXPECT_FALSE(row.metric(layout, "no.such_metric"));

  const std::string line = runsCsvLine(row);
  const std::optional<RunsCsvRow> back = parseRunsCsvRow(layout, line);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->run, 12);
  EXPECT_EQ(back->seed, 987654321987654321ULL);
  EXPECT_FALSE(back->success);
  EXPECT_EQ(back->failure, "clearance");
  EXPECT_EQ(back->samples, (std::vector<std::string>{"2.5", "apf"}));
  EXPECT_EQ(back->min_clearance_object, "tree, 7");
  EXPECT_EQ(back->detail, "came within 0.1 m of \"tree, 7\" again");  // one line in the file
  for (std::size_t i = 0; i < row.metrics.size(); ++i) {
    EXPECT_EQ(back->metrics[i], row.metrics[i]) << layout.metrics[i];  // bit for bit
  }
  EXPECT_EQ(back->metric(layout, "flight.energy_wh"), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(runsCsvLine(*back), line);
}

TEST(RunsCsvRow, LinesCutShortOrGarbledAreNotRows) {
  const RunsCsvLayout layout = runsCsvLayout(MonteCarloParams{});
  const RunsCsvRow error = runsCsvErrorRow(layout, 3, 7, {}, "boom");
  const std::string line = runsCsvLine(error);
  ASSERT_TRUE(parseRunsCsvRow(layout, line));
  EXPECT_EQ(parseRunsCsvRow(layout, line)->failure, "error");
  EXPECT_FALSE(parseRunsCsvRow(layout, line.substr(0, line.size() / 2)));
  std::string garbled = line;
  garbled.replace(garbled.find(",false,"), 7, ",maybe,");
  EXPECT_FALSE(parseRunsCsvRow(layout, garbled));
  // A metric cell that is not a number.
  const RunsCsvRow flown = runsCsvRow(layout, 3, 7, FlightResult{}, {});
  std::string bad = runsCsvLine(flown);
  bad.replace(bad.find(",0,"), 3, ",x0,");
  EXPECT_FALSE(parseRunsCsvRow(layout, bad));
  // What no run writes: a number that is not finite (a resumed batch's statistics took "nan"
  // as a value), a failure the contract does not name.
  const std::string good = runsCsvLine(flown);
  ASSERT_TRUE(parseRunsCsvRow(layout, good));
  for (const char* word : {"nan", "inf", "-inf", "1e999"}) {
    std::string odd = good;
    odd.replace(odd.find(",0,"), 3, std::string(",") + word + ",");
    EXPECT_FALSE(parseRunsCsvRow(layout, odd)) << word;
  }
  std::string gremlins = line;
  gremlins.replace(gremlins.find(",error,"), 7, ",gremlins,");
  EXPECT_FALSE(parseRunsCsvRow(layout, gremlins));
  FlightResult blocked;
  blocked.failure = Failure::kBlocked;  // the last reason the enum declares
  ASSERT_TRUE(parseRunsCsvRow(layout, runsCsvLine(runsCsvRow(layout, 3, 7, blocked, {}))));
}

}  // namespace
}  // namespace uavsim::sim
