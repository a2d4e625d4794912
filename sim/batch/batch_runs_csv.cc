#include "sim/batch/batch_runs_csv.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "sim/report/summary_json.h"

namespace uavsim::sim {
namespace {

// 17 significant digits: the text reads back as the very double (and an integer as itself).
std::string numberText(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string csvField(const std::string& text) {
  std::string flat = text;
  for (char& c : flat) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  if (flat.find_first_of(",\"") == std::string::npos) return flat;
  std::string quoted = "\"";
  for (char c : flat) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Top-level keys that are not metrics (or are columns of their own).
const std::set<std::string> kNotMetrics = {"scenario", "seed", "success", "failure", "uavsim"};

void flatten(const nlohmann::ordered_json& summary,
             std::vector<std::pair<std::string, std::optional<double>>>& out) {
  for (const auto& [key, value] : summary.items()) {
    if (kNotMetrics.count(key)) continue;
    if (value.is_array()) {
      out.emplace_back(key + ".count", static_cast<double>(value.size()));
      continue;
    }
    if (!value.is_object()) continue;  // a section that does not apply (null)
    const auto number = [&](const std::string& name, const nlohmann::ordered_json& v) {
      if (!v.is_number() && !v.is_null()) return;
      out.emplace_back(name, v.is_null() ? std::nullopt : std::optional<double>(v.get<double>()));
    };
    for (const auto& [child, v] : value.items()) {
      if (v.is_object()) {  // a map of numbers (clearance.min_m_by_class)
        for (const auto& [grandchild, w] : v.items())
          number(key + "." + child + "." + grandchild, w);
        continue;
      }
      number(key + "." + child, v);
    }
  }
}

std::vector<std::string> sampledValues(const RunsCsvLayout& layout,
                                       const std::vector<Override>& sampled) {
  std::vector<std::string> values;
  for (std::size_t i = 0; i < layout.samples.size(); ++i) {
    values.push_back(i < sampled.size() ? sampled[i].value : "");
  }
  return values;
}

// Reads a number written by numberText(); none for an empty cell.
bool readCell(const std::string& cell, std::optional<double>& value) {
  if (cell.empty()) {
    value.reset();
    return true;
  }
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);  // no throw: a subnormal reads as itself
  // A run writes a number or nothing: "nan" or "inf" is not its row (the statistics and a
  // batch's summary would take it as a value).
  return end == cell.c_str() + cell.size() && std::isfinite(*value);
}

// The failure column of a row a run wrote: empty, a contract reason, or "error".
bool knownFailure(const std::string& failure) {
  if (failure.empty() || failure == "error") return true;
  for (const Failure f : kFailureReasons) {
    if (failure == failureName(f)) return true;
  }
  return false;
}

}  // namespace

std::string RunsCsvLayout::header() const {
  std::string h = "run,seed,success,failure";
  for (const std::string& m : metrics) h += "," + m;
  for (const std::string& s : samples) h += "," + csvField("sample:" + s);
  return h + ",clearance.min_object,detail";
}

RunsCsvLayout runsCsvLayout(const MonteCarloParams& mc) {
  RunsCsvLayout layout;
  // A result with an object, so that the clearance keys show their types (a name is no
  // metric, a distance is).
  FlightResult typical;
  typical.clearance_per_object.push_back({"object", "generic", 1.0, 0.0, {}});
  // And the blocks that apply to some flights only (landing, battery, mapping, re-planning), so
  // that every batch has the same columns, whatever it flies.
  typical.landing = LandingSummary{"pad", 0.0, 0.0, 0.0, Eigen::Vector2d::Zero(), true};
  typical.battery = BatterySummary{};
  typical.mapping = MappingSummary{};
  typical.replanning = ReplanningSummary{};
  typical.inspection = InspectionSummary{};
  for (const auto& [name, value] : flattenSummaryMetrics(typical)) {
    layout.metrics.push_back(name);
  }
  for (const Variation& v : mc.variations) layout.samples.push_back(v.path);
  return layout;
}

RunsCsvLayout runsCsvLayoutFromHeader(const std::string& header) {
  const std::vector<std::string> cells = splitCsvLine(header);
  if (cells.size() < 6 || cells[0] != "run" || cells[1] != "seed" || cells[2] != "success" ||
      cells[3] != "failure" || cells[cells.size() - 2] != "clearance.min_object" ||
      cells.back() != "detail") {
    throw std::invalid_argument("not a runs.csv header: " + header);
  }
  RunsCsvLayout layout;
  for (std::size_t i = 4; i + 2 < cells.size(); ++i) {
    if (cells[i].rfind("sample:", 0) == 0) {
      layout.samples.push_back(cells[i].substr(7));
    } else {
      layout.metrics.push_back(cells[i]);
    }
  }
  if (layout.header() != header) throw std::invalid_argument("not a runs.csv header: " + header);
  return layout;
}

bool isTimingColumn(const std::string& column) {
  return column == "planning.time_ms" || column == "flight.wall_time_s" ||
         column == "flight.real_time_factor" || column == "control.step_time_us_mean" ||
         column == "control.step_time_us_max" || column == "replanning.plan_time_ms_mean" ||
         column == "replanning.plan_time_ms_max" || column == "mapping.scan_time_us_mean";
}

std::vector<std::pair<std::string, std::optional<double>>> flattenSummaryMetrics(
    const FlightResult& result) {
  std::vector<std::pair<std::string, std::optional<double>>> out;
  flatten(summaryJson(result), out);
  return out;
}

std::optional<double> RunsCsvRow::metric(const RunsCsvLayout& layout,
                                         const std::string& name) const {
  for (std::size_t i = 0; i < layout.metrics.size() && i < metrics.size(); ++i) {
    if (layout.metrics[i] == name) return metrics[i];
  }
  return std::nullopt;
}

RunsCsvRow runsCsvRow(const RunsCsvLayout& layout, std::int64_t run, std::uint64_t seed,
                      const FlightResult& result, const std::vector<Override>& sampled) {
  const std::vector<std::pair<std::string, std::optional<double>>> values =
      flattenSummaryMetrics(result);
  RunsCsvRow row;
  row.run = run;
  row.seed = seed;
  row.success = result.success;
  row.failure = result.failure == Failure::kNone ? "" : failureName(result.failure);
  for (const std::string& m : layout.metrics) {
    std::optional<double> cell;
    for (const auto& [name, value] : values) {
      if (name == m) cell = value;
    }
    row.metrics.push_back(cell);
  }
  row.samples = sampledValues(layout, sampled);
  const ObjectClearance* nearest = result.minClearance();
  row.min_clearance_object = nearest ? nearest->name : "";
  row.detail = result.failure_detail;
  return row;
}

RunsCsvRow runsCsvErrorRow(const RunsCsvLayout& layout, std::int64_t run, std::uint64_t seed,
                           const std::vector<Override>& sampled, const std::string& reason) {
  RunsCsvRow row;
  row.run = run;
  row.seed = seed;
  row.failure = "error";
  row.metrics.resize(layout.metrics.size());
  row.samples = sampledValues(layout, sampled);
  row.detail = reason;
  return row;
}

std::string runsCsvLine(const RunsCsvRow& row) {
  std::string line = std::to_string(row.run) + "," + std::to_string(row.seed) + "," +
                     (row.success ? "true" : "false") + "," + row.failure;
  for (const std::optional<double>& m : row.metrics) line += "," + (m ? numberText(*m) : "");
  for (const std::string& s : row.samples) line += "," + csvField(s);
  return line + "," + csvField(row.min_clearance_object) + "," + csvField(row.detail);
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) throw std::invalid_argument("unterminated quote in CSV line");
  return cells;
}

std::optional<RunsCsvRow> parseRunsCsvRow(const RunsCsvLayout& layout, const std::string& line) {
  RunsCsvRow row;
  std::vector<std::string> cells;
  try {
    cells = splitCsvLine(line);
    if (cells.size() != layout.columnCount()) return std::nullopt;
    std::size_t used = 0;
    row.run = std::stoll(cells[0], &used);
    if (used != cells[0].size() || row.run < 0) return std::nullopt;
    row.seed = std::stoull(cells[1], &used);
    if (used != cells[1].size()) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (cells[2] != "true" && cells[2] != "false") return std::nullopt;
  row.success = cells[2] == "true";
  row.failure = cells[3];
  if (!knownFailure(row.failure)) return std::nullopt;
  std::size_t c = 4;
  row.metrics.resize(layout.metrics.size());
  for (std::optional<double>& m : row.metrics) {
    if (!readCell(cells[c++], m)) return std::nullopt;
  }
  for (std::size_t i = 0; i < layout.samples.size(); ++i) row.samples.push_back(cells[c++]);
  row.min_clearance_object = cells[c++];
  row.detail = cells[c];
  return row;
}

}  // namespace uavsim::sim
