#include "sim/batch/batch_runs_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(RunsCsvLayout, HasTheReplanningMappingBatteryAndPerClassClearanceColumns) {
  const RunsCsvLayout layout = runsCsvLayout(MonteCarloParams{});
  const auto has = [&](const std::string& c) {
    return std::find(layout.metrics.begin(), layout.metrics.end(), c) != layout.metrics.end();
  };
  for (const char* c : {"replanning.count", "replanning.attempts", "replanning.stalled_s",
                        "replanning.extra_distance_m", "mapping.scans", "mapping.held_fraction",
                        "mapping.unknown_held_fraction", "battery.consumed_mah",
                        "battery.min_voltage_v", "battery.remaining_pct"}) {
    EXPECT_TRUE(has(c)) << c;
  }
  for (const std::string_view c : kClearanceClasses) {
    EXPECT_TRUE(has("clearance.min_m_by_class." + std::string(c))) << c;
  }
  for (const char* c : {"replanning.plan_time_ms_mean", "replanning.plan_time_ms_max",
                        "mapping.scan_time_us_mean"}) {
    EXPECT_TRUE(has(c)) << c;
    EXPECT_TRUE(isTimingColumn(c)) << c;  // the machine's, not the flight's
  }
  EXPECT_FALSE(isTimingColumn("replanning.stalled_s"));

  // A run near two conductors of one line and a tower, re-planning and with a battery.
  FlightResult r;
  r.success = true;
  r.clearance_per_object = {{"phase_a", "line", 3.2, 10.0, {}},
                            {"phase_b", "line", 2.1, 12.0, {}},
                            {"tower_1", "tower", 5.0, 11.0, {}},
                            {"ground", "ground", 7.5, 0.0, {}}};
  r.replanning = ReplanningSummary{};
  r.replanning->count = 3;
  r.replanning->stalled_s = 1.5;
  r.battery = BatterySummary{812.5, 15.1, 14.9, 83.75};
  const RunsCsvRow row = runsCsvRow(layout, 0, 1, r, {});
  EXPECT_EQ(row.metric(layout, "clearance.min_m_by_class.line"), 2.1);
  EXPECT_EQ(row.metric(layout, "clearance.min_m_by_class.tower"), 5.0);
  EXPECT_EQ(row.metric(layout, "clearance.min_m_by_class.ground"), 7.5);
  EXPECT_FALSE(row.metric(layout, "clearance.min_m_by_class.tree"));  // none in the world
  EXPECT_EQ(row.metric(layout, "clearance.min_m"), 2.1);
  EXPECT_EQ(row.metric(layout, "replanning.count"), 3.0);
  EXPECT_EQ(row.metric(layout, "replanning.stalled_s"), 1.5);
  EXPECT_EQ(row.metric(layout, "battery.consumed_mah"), 812.5);
  EXPECT_FALSE(row.metric(layout, "mapping.scans"));  // no range sensor: null, an empty cell
  const std::optional<RunsCsvRow> back = parseRunsCsvRow(layout, runsCsvLine(row));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->metric(layout, "clearance.min_m_by_class.line"), 2.1);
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
