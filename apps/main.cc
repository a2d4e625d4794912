// The uavsim command line (SCENARIO_FORMAT.md): exit 0 when the command did its
// work, 2 for bad input or usage, 1 for an internal failure.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "apps/batch_command.h"
#include "apps/bench_planner_command.h"
#include "apps/bench_scenario_command.h"
#include "apps/command_support.h"
#include "apps/compare_command.h"
#include "apps/import_osm_command.h"
#include "apps/keys_command.h"
#include "apps/merge_command.h"
#include "apps/plan_command.h"
#include "apps/run_command.h"
#include "apps/tune_command.h"
#include "sim/report/version.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"

int main(int argc, char** argv) {
  CLI::App app{"uavsim: a simulation testbed for UAV obstacle avoidance"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("uavsim ") + uavsim::version() + " (git " +
                                        uavsim::gitCommit() + ")");
  bool quiet = false;
  app.add_flag("--quiet,-q", quiet, "No progress messages on stderr");

  // CLI11 reads 0x10 as 16 and 010 as 8: a count on the command line is decimal digits (010
  // is 10).
  const CLI::Validator decimal(
      [](std::string& text) {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
          return c >= '0' && c <= '9';
        });
        if (!digits) return "expected a decimal integer, got '" + text + "'";
        text.erase(0, std::min(text.find_first_not_of('0'), text.size() - 1));
        return std::string();
      },
      "INT");

  uavsim::apps::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Fly one scenario");
  run_cmd->add_option("scenario", run.scenario_path, "Scenario YAML file")->required();
  run_cmd->add_option("--out", run.out_dir, "Output folder (default out/<scenario name>/)");
  std::string run_seed, batch_seed_text, compare_seed;
  run_cmd->add_option("--seed", run_seed, "Seed of the run (overrides sim.seed), 0 to 2^64 - 1")
      ->type_name("UINT");
  run_cmd->add_option("--set", run.sets, "Override a scalar: KEY=VALUE (dotted path)");
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress messages on stderr");
  run_cmd->add_flag("--no-scene", run.no_scene, "Write no scene.glb and no 3D view in report.html");
  run_cmd
      ->add_option("--save-map", run.save_map,
                   "Write the final online map (OctoMap .bt) to PATH (needs a range sensor)")
      ->check(CLI::Validator(
          [](std::string& path) {
            return path.empty() ? std::string("expected a file path, got an empty string") : "";
          },
          "PATH"));
  run_cmd->footer(uavsim::apps::runHelpFooter());
  long long batch_run = -1;
  run_cmd->add_option("--batch-run", batch_run, "Replay run K of the scenario's batch")
      ->transform(decimal)
      ->check(CLI::Range(0LL, std::numeric_limits<long long>::max()));

  uavsim::apps::BatchCommandOptions batch;
  long long batch_runs = 0;
  CLI::App* batch_cmd = app.add_subcommand("batch", "Fly a Monte Carlo batch of a scenario");
  batch_cmd->add_option("scenario", batch.scenario_path, "Scenario YAML file")->required();
  batch_cmd->add_option("--runs", batch_runs, "Runs of the batch (overrides monte_carlo.runs)")
      ->transform(decimal)
      ->check(CLI::Range(1LL, std::numeric_limits<long long>::max()));
  batch_cmd->add_option("--seed", batch_seed_text, "Base seed (overrides monte_carlo.seed)")
      ->type_name("UINT");
  batch_cmd->add_option("--jobs,-j", batch.jobs, "Threads (default: one per core)")
      ->transform(decimal)
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  batch_cmd->add_option("--shard", batch.shard, "Run only shard K of M: runs i with i mod M == K");
  batch_cmd->add_option("--out", batch.out_dir, "Output folder (default out/<scenario name>/)");
  batch_cmd->add_option("--set", batch.sets, "Override a scalar: KEY=VALUE (dotted path)");
  batch_cmd->add_flag("--quiet,-q", batch.quiet, "No progress on stderr");
  batch_cmd->add_flag("--no-scene", batch.no_scene,
                      "No 3D overlay of the flown paths in report.html");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  bool merge_quiet = false;
  CLI::App* merge_cmd = app.add_subcommand("merge", "Join the shard folders of one batch");
  merge_cmd->add_option("dirs", merge_dirs, "Shard output folders")->required();
  merge_cmd->add_option("--out", merge_out, "Output folder")->required();
  merge_cmd->add_flag("--quiet,-q", merge_quiet, "No progress on stderr");

  uavsim::apps::CompareCommandOptions compare;
  CLI::App* compare_cmd =
      app.add_subcommand("compare", "Compare two batches of one scenario family (B against A)");
  compare_cmd->add_option("a", compare.a_dir, "Batch output folder A")->required();
  compare_cmd->add_option("b", compare.b_dir, "Batch output folder B")->required();
  compare_cmd->add_option("--out", compare.out_dir, "Output folder (default out/compare/)");
  compare_cmd->add_option("--bootstrap", compare.resamples, "Bootstrap resamples (default 2000)")
      ->transform(decimal)
      ->check(CLI::Range(1, uavsim::sim::InputLimits::kMaxBootstrapResamples));
  compare_cmd->add_option("--seed", compare_seed, "Seed of the bootstrap (default 1)")
      ->type_name("UINT");
  compare_cmd->add_option("--label", compare.labels,
                          "A=NAME or B=NAME: what the outputs call batch A or B (repeatable)");
  compare_cmd->add_flag("--quiet,-q", compare.quiet, "No progress on stderr");

  std::vector<std::string> validate_files, validate_sets;
  CLI::App* validate_cmd = app.add_subcommand("validate", "Load and check files, nothing else");
  validate_cmd->add_option("files", validate_files, "Scenario or world YAML files")->required();
  validate_cmd->add_option("--set", validate_sets, "Override a scalar: KEY=VALUE");
  bool validate_quiet = false;
  validate_cmd->add_flag("--quiet,-q", validate_quiet, "Print only errors");

  uavsim::apps::PlanOptions plan;
  CLI::App* plan_cmd = app.add_subcommand("plan", "Plan a scenario's mission, no flight");
  plan_cmd->add_option("scenario", plan.scenario_path, "Scenario YAML file")->required();
  plan_cmd->add_option("--out", plan.out_dir, "Output folder (default out/<scenario name>/)");
  plan_cmd->add_option("--set", plan.sets, "Override a scalar: KEY=VALUE (dotted path)");
  plan_cmd->add_flag("--quiet,-q", plan.quiet, "No progress messages on stderr");

  uavsim::apps::BenchPlannerOptions bench;
  uavsim::apps::BenchScenarioOptions bench_scenario;
  std::string bench_planners;
  double bench_time_limit = 0.0;
  CLI::App* bench_cmd = app.add_subcommand(
      "bench-planner",
      "Solve a Moving AI 3D benchmark (cells 1:1), or benchmark planners on a scenario");
  bench_cmd->add_option("--map", bench.map_path, "Moving AI .3dmap file");
  bench_cmd->add_option("--scen", bench.scen_path, "Moving AI .3dmap.3dscen file");
  bench_cmd->add_option("--planner", bench.planner, "Planner (astar)");
  bench_cmd->add_option("--search", bench.search, "The grid search: jps (default) or astar")
      ->check(CLI::IsMember({"jps", "astar"}));
  bench_cmd->add_option("--limit", bench.limit, "Solve only the first N problems (0: all)")
      ->transform(decimal)
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  bench_cmd->add_option("--scenario", bench_scenario.scenario_path,
                        "Scenario YAML: writes an OMPL benchmark log instead");
  bench_cmd->add_option("--planners", bench_planners,
                        "With --scenario: comma-separated planner types (astar,rrt_star,...)");
  bench_cmd->add_option("--runs", bench_scenario.runs, "With --scenario: runs per planner")
      ->transform(decimal)
      ->check(CLI::Range(1, uavsim::sim::InputLimits::kMaxBenchRuns));
  bench_cmd->add_option("--time-limit", bench_time_limit,
                        "With --scenario: planner.ompl.time_limit, seconds");
  bench_cmd->add_option("--set", bench_scenario.sets,
                        "With --scenario: override a scalar: KEY=VALUE (dotted path)");
  bench_cmd->add_option("--out", bench.out_dir, "Output folder");
  bench_cmd->add_flag("--quiet,-q", bench.quiet, "No progress messages on stderr");

  std::string help_topic;
  CLI::App* help_cmd = app.add_subcommand("help", "Print the help of uavsim, or of COMMAND");
  help_cmd->add_option("command", help_topic, "A command (run, batch, ...)");
  uavsim::apps::ImportOsmOptions import_osm;
  CLI::App* import_osm_cmd = uavsim::apps::addImportOsmCommand(app, import_osm);
  uavsim::apps::TuneCommandOptions tune;
  std::string tune_seed;
  CLI::App* tune_cmd = app.add_subcommand(
      "tune", "Tune scenario parameters by Monte Carlo optimisation (NLopt; docs/tune.md)");
  tune_cmd->add_option("scenario", tune.scenario_path, "Scenario YAML file")->required();
  tune_cmd
      ->add_option("--param", tune.params, "A parameter: KEY=LO:HI or KEY=LO:HI:log (--set path)")
      ->required();
  tune_cmd
      ->add_option("--objective", tune.objective,
                   "Minimised: an expression over batch summary keys (metrics.KEY.STAT, ...)")
      ->required();
  tune_cmd->add_option("--constraint", tune.constraints, "LHS <= RHS or LHS >= RHS over the keys");
  tune_cmd->add_option("--runs", tune.runs, "Runs of each candidate's batch")->required();
  tune_cmd->add_option("--budget", tune.budget, "Candidates at most")->required();
  tune_cmd->add_option("--jobs,-j", tune.jobs, "Threads of each batch (default: one per core)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  tune_cmd->add_option("--seed", tune_seed,
                       "Base seed of every candidate (default monte_carlo.seed)");
  tune_cmd->add_option("--algorithm", tune.algorithm,
                       "bobyqa (default), cobyla (default with constraints), neldermead, sbplx, "
                       "crs2, isres");
  tune_cmd->add_option("--check-runs", tune.check_runs,
                       "Fresh runs of the start and the best (default 200; 0: no check)");
  tune_cmd->add_option("--out", tune.out_dir, "Output folder (default out/<scenario name>/)");
  tune_cmd->add_option("--set", tune.sets, "Override a scalar: KEY=VALUE (dotted path)");
  tune_cmd->add_flag("--quiet,-q", tune.quiet, "No progress on stderr");
  std::string keys_prefix;
  bool keys_json = false;
  CLI::App* keys_cmd = app.add_subcommand(
      "keys", "List every scenario and world key: type, unit, default, limits (docs/format.md)");
  keys_cmd->add_option("prefix", keys_prefix, "Only keys whose dotted path starts with this");
  keys_cmd->add_flag("--json", keys_json, "The key tables as JSON");

  // The first word that is not an option names the command.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == word;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "uavsim: unknown command '" << word << "' (commands: " << names
                << "; uavsim --help)\n";
      return 2;
    }
    break;
  }
  bool allow_large = false;
  for (CLI::App* c :
       {run_cmd, batch_cmd, validate_cmd, plan_cmd, bench_cmd, tune_cmd, import_osm_cmd}) {
    c->add_flag("--allow-large", allow_large,
                "Lift the input limits (grid cells, triangles, voxels, ...; README, \"Limits\")");
  }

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

  if (help_cmd->parsed()) {
    // As --help prints them (App::help() would print the help command's own, now parsed).
    if (help_topic.empty()) {
      std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
      return 0;
    }
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == help_topic && sub != help_cmd) {
        std::cout << sub->help(app.get_name());
        return 0;
      }
    }
    std::cerr << "uavsim help: error: no command '" << help_topic << "' (uavsim help lists them)\n";
    return 2;
  }

  // What the command was doing when memory ran out, for the message.
  std::string doing = "starting";
  try {
    // Each command's loads take the allowance; nothing else in the process does.
    const uavsim::sim::LoadOptions load{allow_large};
    run.load = batch.load = plan.load = bench.load = bench_scenario.load = tune.load =
        import_osm.load = load;
    // `--out ""` would write into the current folder.
    for (CLI::App* c :
         {run_cmd, batch_cmd, merge_cmd, compare_cmd, plan_cmd, bench_cmd, tune_cmd}) {
      if (c->parsed() && c->count("--out") > 0 &&
          c->get_option("--out")->as<std::string>().empty()) {
        throw uavsim::sim::LoadError("--out", 0, 0, "expected a folder, got an empty string");
      }
    }
    doing = "running the command";
    for (CLI::App* c : app.get_subcommands()) doing = "running '" + c->get_name() + "'";
    if (run_cmd->parsed()) {
      run.has_seed = run_cmd->count("--seed") > 0;
      if (run.has_seed) run.seed = uavsim::apps::parseUnsigned("--seed", run_seed);
      run.quiet = run.quiet || quiet;
      if (run_cmd->count("--batch-run") > 0) run.batch_run = batch_run;
      return uavsim::apps::runCommand(run);
    }
    if (batch_cmd->parsed()) {
      batch.quiet = batch.quiet || quiet;
      if (batch_cmd->count("--runs") > 0) batch.runs = batch_runs;
      if (batch_cmd->count("--seed") > 0) {
        batch.seed = uavsim::apps::parseUnsigned("--seed", batch_seed_text);
      }
      return uavsim::apps::batchCommand(batch);
    }
    if (merge_cmd->parsed()) {
      return uavsim::apps::mergeCommand(merge_dirs, merge_out, merge_quiet || quiet);
    }
    if (compare_cmd->parsed()) {
      compare.quiet = compare.quiet || quiet;
      if (compare_cmd->count("--seed") > 0) {
        compare.bootstrap_seed = uavsim::apps::parseUnsigned("--seed", compare_seed);
      }
      return uavsim::apps::compareCommand(compare);
    }
    if (plan_cmd->parsed()) {
      plan.quiet = plan.quiet || quiet;
      return uavsim::apps::planCommand(plan);
    }
    if (bench_cmd->parsed()) {
      bench.quiet = bench.quiet || quiet;
      // Each mode's options belong to it alone: one given to the other mode would be ignored.
      const bool on_scenario = !bench_scenario.scenario_path.empty();
      for (const char* flag :
           on_scenario
               ? std::vector<const char*>{"--map", "--scen", "--planner", "--limit"}
               : std::vector<const char*>{"--planners", "--runs", "--time-limit", "--set"}) {
        if (bench_cmd->count(flag) > 0) {
          std::cerr << "uavsim bench-planner: error: " << flag << " is read only "
                    << (on_scenario ? "without --scenario (a Moving AI benchmark)"
                                    : "with --scenario")
                    << "\n";
          return 2;
        }
      }
      if (on_scenario) {
        std::stringstream names(bench_planners);
        for (std::string name; std::getline(names, name, ',');) {
          if (name.empty()) {
            std::cerr << "uavsim bench-planner: error: --planners '" << bench_planners
                      << "' has an empty name (expected comma-separated planner types)\n";
            return 2;
          }
          if (std::find(bench_scenario.planners.begin(), bench_scenario.planners.end(), name) !=
              bench_scenario.planners.end()) {
            std::cerr << "uavsim bench-planner: error: --planners names '" << name << "' twice\n";
            return 2;
          }
          bench_scenario.planners.push_back(name);
        }
        if (bench_cmd->count("--planners") > 0 &&
            (bench_scenario.planners.empty() || bench_planners.back() == ',')) {
          std::cerr << "uavsim bench-planner: error: --planners '" << bench_planners
                    << "' has an empty name (expected comma-separated planner types)\n";
          return 2;
        }
        if (bench_cmd->count("--time-limit") > 0) bench_scenario.time_limit_s = bench_time_limit;
        bench_scenario.out_dir = bench.out_dir;
        bench_scenario.quiet = bench.quiet;
        return uavsim::apps::benchScenarioCommand(bench_scenario);
      }
      if (bench.map_path.empty() || bench.scen_path.empty()) {
        std::cerr << "uavsim bench-planner: error: give --map and --scen, or --scenario\n";
        return 2;
      }
      return uavsim::apps::benchPlannerCommand(bench);
    }
    if (import_osm_cmd->parsed()) {
      import_osm.quiet = import_osm.quiet || quiet;
      import_osm.command_line = "uavsim";
      for (int i = 1; i < argc; ++i) import_osm.command_line += std::string(" ") + argv[i];
      return uavsim::apps::importOsmCommand(import_osm);
    }
    if (tune_cmd->parsed()) {
      tune.quiet = tune.quiet || quiet;
      if (tune_cmd->count("--seed") > 0)
        tune.seed = uavsim::apps::parseUnsigned("--seed", tune_seed);
      return uavsim::apps::tuneCommand(tune);
    }
    if (keys_cmd->parsed()) return uavsim::apps::keysCommand(keys_prefix, keys_json);
    if (validate_cmd->parsed()) {
      return uavsim::apps::validateCommand(validate_files, validate_sets, validate_quiet || quiet,
                                           load);
    }
  } catch (const uavsim::sim::LoadError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // Never a signal: the input limits should prevent this; --allow-large may not.
    std::cerr << "uavsim: internal error: out of memory (std::bad_alloc) while " << doing
              << "; the inputs need more memory than this process may use\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "uavsim: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
