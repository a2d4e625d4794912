#include "apps/ompl_benchmark_log.h"

#include <set>
#include <sstream>

namespace uavsim::apps {
namespace {

// OMPL 1.5's PlannerStatus::asString, in enum order.
constexpr const char* kStatusNames[] = {
    "Unknown status",         "Invalid start", "Invalid goal",
    "Unrecognized goal type", "Timeout",       "Approximate solution",
    "Exact solution",         "Crashed",       "Abort"};

template <typename Rows>
std::set<std::string> namesOf(const Rows& rows) {
  std::set<std::string> names;
  for (const auto& row : rows) {
    for (const auto& [name, value] : row) names.insert(name);
  }
  return names;
}

std::string valueOr(const BenchmarkLog::Properties& p, const std::string& name) {
  const auto it = p.find(name);
  return it == p.end() ? std::string() : it->second;
}

}  // namespace

std::string formatBenchmarkLog(const BenchmarkLog& log) {
  std::ostringstream out;
  out << "OMPL version 1.5.2\n";  // the format of this version; the planners are uavsim's too
  out << "Experiment " << (log.experiment.empty() ? "NO_NAME" : log.experiment) << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << (log.host.empty() ? "UNKNOWN" : log.host) << "\n";
  out << "Starting at " << log.start_time << "\n";
  out << "<<<|\n"
      << log.setup << (log.setup.empty() || log.setup.back() == '\n' ? "" : "\n") << "|>>>\n";
  out << "<<<|\n"
      << log.cpu_info << (log.cpu_info.empty() || log.cpu_info.back() == '\n' ? "" : "\n")
      << "|>>>\n";
  out << log.seed << " is the random seed\n";
  out << log.time_limit_s << " seconds per run\n";
  out << log.memory_limit_mb << " MB per run\n";
  out << log.runs_per_planner << " runs per planner\n";
  out << log.total_time_s << " seconds spent to collect the data\n";
  out << "1 enum type\nstatus";
  for (const char* name : kStatusNames) out << '|' << name;
  out << "\n";
  out << log.planners.size() << " planners\n";
  for (const BenchmarkLog::Planner& planner : log.planners) {
    out << planner.name << "\n";
    out << planner.common.size() << " common properties\n";
    for (const auto& [name, value] : planner.common) out << name << " = " << value << "\n";
    const std::set<std::string> names = namesOf(planner.runs);
    out << names.size() << " properties for each run\n";
    for (const std::string& name : names) out << name << "\n";
    out << planner.runs.size() << " runs\n";
    for (const BenchmarkLog::Properties& run : planner.runs) {
      for (const std::string& name : names) out << valueOr(run, name) << "; ";
      out << "\n";
    }
    if (!planner.progress.empty()) {
      std::set<std::string> progress_names;
      for (const auto& run : planner.progress) progress_names.merge(namesOf(run));
      out << progress_names.size() << " progress properties for each run\n";
      for (const std::string& name : progress_names) out << name << "\n";
      out << planner.progress.size() << " runs\n";
      for (const auto& run : planner.progress) {
        for (const BenchmarkLog::Properties& point : run) {
          for (const std::string& name : progress_names) out << valueOr(point, name) << ",";
          out << ";";
        }
        out << "\n";
      }
    }
    out << ".\n";
  }
  return out.str();
}

}  // namespace uavsim::apps
