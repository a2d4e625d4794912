#include "apps/run_command.h"

#include "apps/command_support.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "sim/batch/batch_folder.h"
#include "sim/batch/monte_carlo.h"
#include "sim/flight/flight.h"
#include "sim/mission/mission_geometry.h"
#include "sim/report/output_files.h"
#include "sim/report/run_outputs.h"
#include "sim/report/shell_quote.h"
#include "sim/scenario/load_error.h"

namespace uavsim::apps {
int runCommand(const RunOptions& o) {
  std::vector<sim::Override> overrides = parseSets(o.sets);
  if (o.has_seed && o.batch_run) {
    throw sim::LoadError("--seed", 0, 0,
                         "--batch-run K flies with the seed of run K; leave out --seed (or set "
                         "the batch's base seed with --set monte_carlo.seed=N)");
  }
  if (o.has_seed) overrides.push_back({"sim.seed", std::to_string(o.seed)});
  sim::Scenario scenario;
  std::shared_ptr<const sim::WorldModel> world;  // built once: the mission, the plan, the flight
  if (o.batch_run) {
    const sim::MonteCarloSource source(o.scenario_path, overrides, o.load);
    const int runs = source.base().monte_carlo.runs;
    if (*o.batch_run < 0 || *o.batch_run >= runs) {
      throw sim::LoadError("--batch-run " + std::to_string(*o.batch_run), 0, 0,
                           "the batch has runs 0 to " + std::to_string(runs - 1) +
                               " (monte_carlo.runs = " + std::to_string(runs) + ")");
    }
    scenario = source.run(*o.batch_run).scenario;
  } else {
    const sim::ScenarioDocument document(o.scenario_path, overrides, o.load);
    sim::CompiledMission mission = sim::compileMission(document.base(), document.missionKeys());
    scenario = std::move(mission.scenario);
    world = std::move(mission.world);
    if (scenario.mission.all_sorties) {
      throw sim::LoadError(document.missionKeys().circuit.file, 0, 0,
                           "mission.sortie: all flies each of the stretch's " +
                               std::to_string(scenario.mission.sorties.sorties.size()) +
                               " sorties in a batch (uavsim batch); a run flies one: "
                               "--set mission.sortie=K");
    }
  }
  if (!o.save_map.empty()) {
    if (!scenario.disturbances.sensors.range) {
      throw sim::LoadError("--save-map", 0, 0,
                           "the map is built from a range sensor: the scenario needs "
                           "disturbances.sensors.range");
    }
    scenario.sim.save_map = true;
  }
  // What the run writes into the folder, named now: the folder is checked before the flight,
  // so that a wrong --out costs nothing. sim.save_map: map.bt beside the other outputs;
  // --save-map PATH: there instead.
  const std::vector<std::string> names =
      sim::runOutputNames(scenario, {.scene = !o.no_scene, .map_in_folder = o.save_map.empty()});
  const std::filesystem::path dir = outputDir(o.out_dir, scenario.name);
  const std::vector<std::filesystem::path> inputs = sim::inputFiles(scenario);
  checkOutputFolder(dir, "--out", names, inputs);
  sim::requireFolderFor(dir, sim::FolderKind::kRun, "--out");
  const std::filesystem::path map_path(o.save_map);
  if (!o.save_map.empty()) {
    std::vector<std::filesystem::path> taken = {dir};
    for (const std::string& name : names) taken.push_back(dir / name);
    sim::checkOutputFile(map_path, "--save-map", inputs, taken);
  }
  if (!o.quiet) std::cerr << "uavsim: flying " << scenario.name << " (" << scenario.file << ")\n";

  // A long flight (a fine MPC horizon, a fast range sensor, hours of flight time) says how far
  // it is after 5 s of wall time and every 10 s after, so that a user can tell a slow run from
  // a hung one.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  Clock::time_point next_note = start + std::chrono::seconds(5);
  const sim::FlightResult result = sim::fly(scenario, world, [&](double t_s) {
    if (o.quiet) return;
    const Clock::time_point now = Clock::now();
    if (now < next_note) return;
    next_note = now + std::chrono::seconds(10);
    const double wall_s = std::chrono::duration<double>(now - start).count();
    const double left_s = t_s > 0 ? wall_s * (scenario.sim.max_time_s - t_s) / t_s : 0.0;
    char line[160];
    std::snprintf(line, sizeof line,
                  "uavsim: %.1f s of at most %.1f s flown in %.0f s of wall time (at most about "
                  "%.0f s to go; Ctrl-C stops)\n",
                  t_s, scenario.sim.max_time_s, wall_s, left_s);
    std::cerr << line;
  });

  std::string command = "uavsim run " + sim::shellQuote(o.scenario_path);
  for (const std::string& s : o.sets) command += " --set " + sim::shellQuote(s);
  command += o.batch_run ? " --batch-run " + std::to_string(*o.batch_run)
                         : " --seed " + std::to_string(scenario.sim.seed);

  const std::vector<std::pair<std::string, std::string>> files =
      sim::runOutputs(result, scenario, command, names);
  sim::writeFilesAtomically(dir, files);
  if (!o.save_map.empty()) {
    sim::writeFilesAtomically(map_path.has_parent_path() ? map_path.parent_path() : ".",
                              {{map_path.filename().string(), result.map_bt}});
    std::cout << "wrote " << o.save_map << "\n";
  }
  std::cout << (result.success ? "success"
                               : std::string("failure: ") + sim::failureName(result.failure))
            << " after " << result.sim_time_s << " s simulated (real-time factor "
            << static_cast<long long>(result.real_time_factor) << ")\n";
  // Why, as the report says it: a no_path's reason is otherwise in report.html only.
  if (!result.success && !result.failure_detail.empty()) {
    std::cout << "  " << result.failure_detail << "\n";
  }
  for (const auto& [name, contents] : files) std::cout << "wrote " << (dir / name).string() << "\n";
  return 0;
}

int validateCommand(const std::vector<std::string>& files, const std::vector<std::string>& sets,
                    bool quiet, const sim::LoadOptions& load) {
  const std::vector<sim::Override> overrides = parseSets(sets);
  int exit_code = 0;
  for (const std::string& file : files) {
    try {
      if (sim::isWorldFile(file, load)) {
        // A scenario's keys would not be read here: refused rather than ignored.
        if (!overrides.empty()) {
          throw sim::LoadError("--set " + sets.front(), 0, 0,
                               "applies to scenario files, and " + file +
                                   " is a world file: validate a scenario that uses it");
        }
        sim::loadWorld(file, load);
      } else {
        sim::loadMission(file, overrides, load);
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
