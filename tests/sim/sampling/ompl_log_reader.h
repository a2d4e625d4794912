#pragma once

#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavsim::testing {

// A reader of OMPL's benchmark log, written to the grammar of OMPL's documentation ("The
// benchmark logfile format"), independent of the writer in apps/. Throws std::runtime_error
// at the first line that does not fit.
struct OmplLog {
  struct Planner {
    std::string name;
    std::map<std::string, std::string> common;
    std::vector<std::string> run_properties;                      // "name TYPE"
    std::vector<std::vector<std::string>> runs;                   // values in run_properties' order
    std::vector<std::string> progress_properties;                 // "name TYPE"
    std::vector<std::vector<std::vector<std::string>>> progress;  // run, time point, value

    // The value of property `name` (without its type) in run k; "" when absent.
    std::string value(std::size_t k, const std::string& name) const {
      for (std::size_t i = 0; i < run_properties.size(); ++i) {
        if (run_properties[i].substr(0, run_properties[i].rfind(' ')) == name) return runs[k][i];
      }
      return "";
    }
  };
  std::string version, experiment, host, date, setup, cpu_info;
  long seed = 0;
  double time_limit_s = 0, memory_limit_mb = 0, total_time_s = 0;
  int runs_per_planner = 0;
  std::vector<std::string> enums;
  std::vector<Planner> planners;
};

namespace detail {

struct Lines {
  std::istringstream in;
  int number = 0;
  std::string next() {
    std::string line;
    if (!std::getline(in, line)) fail("unexpected end of the log");
    ++number;
    return line;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("log line " + std::to_string(number) + ": " + what);
  }
  // "<int> <suffix>" -> the int.
  long count(const std::string& line, const std::string& suffix) const {
    const auto at = line.find(suffix);
    if (at == std::string::npos || at + suffix.size() != line.size()) {
      fail("expected '<number>" + suffix + "', got '" + line + "'");
    }
    return std::stol(line.substr(0, at));
  }
  std::string multiline() {
    if (next() != "<<<|") fail("expected '<<<|'");
    std::string text;
    for (std::string line = next(); line != "|>>>"; line = next()) text += line + "\n";
    return text;
  }
};

inline std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t at; (at = s.find(sep, from)) != std::string::npos; from = at + sep.size()) {
    out.push_back(s.substr(from, at - from));
  }
  if (from != s.size()) throw std::runtime_error("trailing data after the last '" + sep + "'");
  return out;
}

}  // namespace detail

inline OmplLog readOmplLog(const std::string& text) {
  detail::Lines l{std::istringstream(text)};
  OmplLog log;
  std::string line = l.next();
  if (line.find(" version ") == std::string::npos) l.fail("expected the version line");
  log.version = line;
  line = l.next();
  if (line.rfind("Experiment ", 0) != 0) l.fail("expected 'Experiment NAME'");
  log.experiment = line.substr(11);
  line = l.next();
  if (line.find(" experiment properties") != std::string::npos) {
    const long n = l.count(line, " experiment properties");
    for (long i = 0; i < n; ++i) l.next();
    line = l.next();
  }
  if (line.rfind("Running on ", 0) != 0) l.fail("expected 'Running on HOST'");
  log.host = line.substr(11);
  line = l.next();
  if (line.rfind("Starting at ", 0) != 0) l.fail("expected 'Starting at DATE'");
  log.date = line.substr(12);
  log.setup = l.multiline();
  log.cpu_info = l.multiline();
  log.seed = l.count(l.next(), " is the random seed");
  line = l.next();
  log.time_limit_s = std::stod(line.substr(0, line.find(" seconds per run")));
  line = l.next();
  log.memory_limit_mb = std::stod(line.substr(0, line.find(" MB per run")));
  log.runs_per_planner = static_cast<int>(l.count(l.next(), " runs per planner"));
  line = l.next();
  log.total_time_s = std::stod(line.substr(0, line.find(" seconds spent to collect the data")));
  const long enums = l.count(l.next(), " enum type");
  for (long i = 0; i < enums; ++i) log.enums.push_back(l.next());
  const long planners = l.count(l.next(), " planners");
  for (long p = 0; p < planners; ++p) {
    OmplLog::Planner planner;
    planner.name = l.next();
    const long common = l.count(l.next(), " common properties");
    for (long i = 0; i < common; ++i) {
      line = l.next();
      const auto eq = line.find(" = ");
      if (eq == std::string::npos) l.fail("expected 'name = value'");
      planner.common[line.substr(0, eq)] = line.substr(eq + 3);
    }
    const long properties = l.count(l.next(), " properties for each run");
    for (long i = 0; i < properties; ++i) planner.run_properties.push_back(l.next());
    const long runs = l.count(l.next(), " runs");
    for (long k = 0; k < runs; ++k) {
      std::vector<std::string> values = detail::split(l.next(), "; ");
      if (static_cast<long>(values.size()) != properties) l.fail("wrong number of values");
      planner.runs.push_back(std::move(values));
    }
    line = l.next();
    if (line != ".") {
      const long n = l.count(line, " progress properties for each run");
      for (long i = 0; i < n; ++i) planner.progress_properties.push_back(l.next());
      const long progress_runs = l.count(l.next(), " runs");
      for (long k = 0; k < progress_runs; ++k) {
        std::vector<std::vector<std::string>> points;
        for (const std::string& point : detail::split(l.next(), ";")) {
          std::vector<std::string> values = detail::split(point, ",");
          if (static_cast<long>(values.size()) != n) l.fail("wrong number of progress values");
          points.push_back(std::move(values));
        }
        planner.progress.push_back(std::move(points));
      }
      if (l.next() != ".") l.fail("expected '.' after a planner");
    }
    log.planners.push_back(std::move(planner));
  }
  return log;
}

}  // namespace uavsim::testing
