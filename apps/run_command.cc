#include "apps/run_command.h"

#include <filesystem>
#include <iostream>

#include "sim/flight.h"
#include "sim/load_error.h"
#include "sim/output_files.h"
#include "sim/report_html.h"
#include "sim/summary_json.h"
#include "sim/trajectory_csv.h"

namespace uavsim::apps {
namespace {

std::vector<sim::Override> parseSets(const std::vector<std::string>& sets) {
  std::vector<sim::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(sim::parseOverride(s));
  return overrides;
}

// A scenario name as one safe path component.
std::string folderName(const std::string& name) {
  std::string out;
  for (char c : name)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  if (out.empty() || out == "." || out == "..") out = "scenario";
  return out;
}

std::string shellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./=:,+") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

int runCommand(const RunOptions& o) {
  std::vector<sim::Override> overrides = parseSets(o.sets);
  if (o.has_seed) overrides.push_back({"sim.seed", std::to_string(o.seed)});
  const sim::Scenario scenario = sim::loadScenario(o.scenario_path, overrides);
  if (!o.quiet) std::cerr << "uavsim: flying " << scenario.name << " (" << scenario.file << ")\n";

  const sim::FlightResult result = sim::fly(scenario);

  std::string command = "uavsim run " + shellQuote(o.scenario_path);
  for (const std::string& s : o.sets) command += " --set " + shellQuote(s);
  command += " --seed " + std::to_string(scenario.sim.seed);

  const std::filesystem::path dir = o.out_dir.empty()
                                        ? std::filesystem::path("out") / folderName(scenario.name)
                                        : std::filesystem::path(o.out_dir);
  sim::writeFilesAtomically(dir, {{"summary.json", sim::summaryJson(result).dump(2) + "\n"},
                                  {"trajectory.csv", sim::trajectoryCsv(result)},
                                  {"report.html", sim::reportHtml(result, scenario, command)}});
  std::cout << (result.success ? "success"
                               : std::string("failure: ") + sim::failureName(result.failure))
            << " after " << result.sim_time_s << " s simulated (real-time factor "
            << static_cast<long long>(result.real_time_factor) << ")\n"
            << "wrote " << (dir / "summary.json").string() << "\n"
            << "wrote " << (dir / "trajectory.csv").string() << "\n"
            << "wrote " << (dir / "report.html").string() << "\n";
  return 0;
}

int validateCommand(const std::vector<std::string>& files, const std::vector<std::string>& sets,
                    bool quiet) {
  const std::vector<sim::Override> overrides = parseSets(sets);
  int exit_code = 0;
  for (const std::string& file : files) {
    try {
      const YAML::Node root = sim::loadYamlFile(file);
      if (root.IsMap() && root["world"].IsDefined() && !root["scenario"].IsDefined()) {
        sim::loadWorld(file);
      } else {
        sim::loadScenario(file, overrides);
      }
      if (!quiet) std::cout << file << ": ok\n";
    } catch (const sim::LoadError& e) {
      std::cerr << e.what() << "\n";
      exit_code = 2;
    }
  }
  return exit_code;
}

}  // namespace uavsim::apps
