// The uavsim command line (SCENARIO_FORMAT.md): exit 0 when the command did its
// work, 2 for bad input or usage, 1 for an internal failure.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "apps/run_command.h"
#include "sim/load_error.h"

int main(int argc, char** argv) {
  CLI::App app{"uavsim: a simulation testbed for UAV obstacle avoidance"};
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("--quiet,-q", quiet, "No progress messages on stderr");

  uavsim::apps::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Fly one scenario");
  run_cmd->add_option("scenario", run.scenario_path, "Scenario YAML file")->required();
  run_cmd->add_option("--out", run.out_dir, "Output folder (default out/<scenario name>/)");
  run_cmd->add_option("--seed", run.seed, "Seed of the run (overrides sim.seed)");
  run_cmd->add_option("--set", run.sets, "Override a scalar: KEY=VALUE (dotted path)");
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress messages on stderr");

  std::vector<std::string> validate_files, validate_sets;
  CLI::App* validate_cmd = app.add_subcommand("validate", "Load and check files, nothing else");
  validate_cmd->add_option("files", validate_files, "Scenario or world YAML files")->required();
  validate_cmd->add_option("--set", validate_sets, "Override a scalar: KEY=VALUE");
  bool validate_quiet = false;
  validate_cmd->add_flag("--quiet,-q", validate_quiet, "Print only errors");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    if (run_cmd->parsed()) {
      run.has_seed = run_cmd->count("--seed") > 0;
      run.quiet = run.quiet || quiet;
      return uavsim::apps::runCommand(run);
    }
    if (validate_cmd->parsed()) {
      return uavsim::apps::validateCommand(validate_files, validate_sets, validate_quiet || quiet);
    }
  } catch (const uavsim::sim::LoadError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "uavsim: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
