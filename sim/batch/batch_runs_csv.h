#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/flight/flight_result.h"
#include "sim/scenario/override.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// The columns of a batch's runs.csv:
//   run,seed,success,failure,            the run (failure empty on success, "error" when
//                                        the run threw: see detail)
//   <metric>...,                         every numeric key of summary.json flattened
//                                        (planning.time_ms, tracking.rmse_m, ...) plus
//                                        collisions.count; empty where null
//   sample:<path>...,                    the value each variation drew, in variation order
//   clearance.min_object,                the name of the nearest object (empty: none)
//   detail                               the failure in words (empty on success)
// Numbers carry 17 significant digits, so a reader gets the very doubles of the run.
struct RunsCsvLayout {
  std::vector<std::string> metrics;
  std::vector<std::string> samples;  // variation paths

  std::string header() const;
  std::size_t columnCount() const { return 4 + metrics.size() + samples.size() + 2; }
};

RunsCsvLayout runsCsvLayout(const MonteCarloParams& monte_carlo);
// The layout whose header() is `header`. Throws std::invalid_argument for a line that
// is not a runs.csv header.
RunsCsvLayout runsCsvLayoutFromHeader(const std::string& header);

// Columns that measure the machine, not the flight: they differ between two batches of
// the same runs; every other column is a pure function of (scenario, run index).
bool isTimingColumn(const std::string& column);

// The flattened numeric keys of a run's summary.json with their values (none: null).
std::vector<std::pair<std::string, std::optional<double>>> flattenSummaryMetrics(
    const FlightResult& result);

// One run of a batch: a row of runs.csv, typed.
struct RunsCsvRow {
  std::int64_t run = 0;
  std::uint64_t seed = 0;
  bool success = false;
  std::string failure;  // the contract's reason; empty on success, "error" when the run threw
  std::vector<std::optional<double>> metrics;  // in RunsCsvLayout::metrics order; none: null
  std::vector<std::string> samples;            // the sampled values, in layout.samples order
  std::string min_clearance_object;            // empty when there was nothing to be near
  std::string detail;                          // the failure in words; empty on success

  // The value of metric `name` of `layout` (the row's layout); none when null or unknown.
  std::optional<double> metric(const RunsCsvLayout& layout, const std::string& name) const;
};

// The row of a flown run, and of a run that threw before it had a result.
RunsCsvRow runsCsvRow(const RunsCsvLayout& layout, std::int64_t run, std::uint64_t seed,
                      const FlightResult& result, const std::vector<Override>& sampled);
RunsCsvRow runsCsvErrorRow(const RunsCsvLayout& layout, std::int64_t run, std::uint64_t seed,
                           const std::vector<Override>& sampled, const std::string& reason);

// The row as a line of runs.csv (no line end); parseRunsCsvRow() reads it back exactly.
std::string runsCsvLine(const RunsCsvRow& row);

// Splits one CSV line (RFC 4180 quoting). Throws std::invalid_argument for an
// unterminated quote.
std::vector<std::string> splitCsvLine(const std::string& line);

// Parses a row; none when the line is not a complete row of `layout` (a row cut short
// by a kill, garbage).
std::optional<RunsCsvRow> parseRunsCsvRow(const RunsCsvLayout& layout, const std::string& line);

}  // namespace uavsim::sim
