#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace uavsim::apps {

// A planner benchmark in OMPL's log format (the "Benchmark logfile format" of OMPL's
// documentation, what ompl::tools::Benchmark::saveResultsToStream writes), which OMPL's
// ompl_benchmark_statistics.py turns into the database Planner Arena plots.
struct BenchmarkLog {
  // One value per property name; a name is "NAME TYPE", TYPE one of BOOLEAN, INTEGER, REAL,
  // ENUM (status), and a value is "" where a run has none.
  using Properties = std::map<std::string, std::string>;

  struct Planner {
    std::string name;
    std::vector<std::pair<std::string, std::string>> common;  // "name = value" lines
    std::vector<Properties> runs;
    // Per run, the planner's progress: one Properties per time point ("time REAL" among them).
    // Empty for a planner that reports none.
    std::vector<std::vector<Properties>> progress;
  };

  std::string experiment;
  std::string host;
  std::string start_time;  // ISO 8601
  std::string setup;       // free text, one or more lines
  std::string cpu_info;
  unsigned long seed = 0;
  double time_limit_s = 0.0;
  double memory_limit_mb = 0.0;
  int runs_per_planner = 0;
  double total_time_s = 0.0;
  std::vector<Planner> planners;
};

// The status enum of OMPL 1.5's PlannerStatus, in its order: the value of "status ENUM".
enum class OmplStatus {
  kUnknown = 0,
  kInvalidStart,
  kInvalidGoal,
  kUnrecognizedGoalType,
  kTimeout,
  kApproximateSolution,
  kExactSolution,
  kCrash,
  kAbort,
};

// The log's text. Property names of a planner's runs are the union over its runs, sorted (as
// OMPL writes them); progress names likewise.
std::string formatBenchmarkLog(const BenchmarkLog& log);

}  // namespace uavsim::apps
