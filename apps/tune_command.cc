#include "apps/tune_command.h"

#include <fstream>
#include <iostream>

#include "apps/command_support.h"
#include "sim/report/svg_scale.h"
#include "sim/scenario/scenario.h"
#include "sim/tune/tuner.h"

namespace uavsim::apps {
namespace {

std::string value(const std::optional<double>& v) {
  return v ? sim::formatNumber(*v, 6) : std::string("null");
}

}  // namespace

int tuneCommand(const TuneCommandOptions& o) {
  sim::TuneOptions t;
  t.scenario_path = o.scenario_path;
  t.sets = parseSets(o.sets);
  t.load = o.load;
  t.params = o.params;
  t.objective = o.objective;
  t.constraints = o.constraints;
  t.runs = o.runs;
  t.budget = o.budget;
  t.jobs = o.jobs;
  t.seed = o.seed;
  t.algorithm = o.algorithm;
  t.check_runs = o.check_runs;
  const sim::Scenario scenario = sim::loadScenario(o.scenario_path, t.sets, o.load);
  t.out_dir = o.out_dir.empty() ? outputDir("", scenario.name) : std::filesystem::path(o.out_dir);
  checkOutputFolder(t.out_dir, "--out", {"tune.json", "tune.html", "best.set", "best.yaml", ".lock"},
                    sim::inputFiles(scenario));
  t.stop = &installStopHandlers();

  const sim::TuneOutcome outcome = sim::runTune(t, [&](const sim::TuneProgress& p) {
    if (o.quiet) return;
    std::cerr << "uavsim: candidate " << p.candidate << "/" << p.budget << " (" << p.params
              << "): objective " << value(p.objective) << (p.feasible ? "" : " (infeasible)")
              << "; best " << p.best << ": " << value(p.best_objective);
    if (p.resumed) {
      std::cerr << " [kept batch]\n";
    } else {
      std::cerr << " [" << sim::formatNumber(p.wall_time_s, 3) << " s]\n";
    }
  });
  if (outcome.stopped_by != 0) {
    std::cerr << "uavsim: stopped after " << outcome.candidates
              << " candidates; the same command resumes\n";
    return 128 + outcome.stopped_by;
  }
  if (!o.quiet) {
    std::cerr << "uavsim: " << outcome.candidates << " candidates (" << outcome.resumed
              << " from kept batches), stopped by " << outcome.stop_reason << "; best: candidate "
              << outcome.best
              << (outcome.best_feasible ? "" : " (no candidate met the constraints)") << "\n";
  }
  std::ifstream best(t.out_dir / "best.set");
  std::cout << best.rdbuf();
  for (const char* f : {"tune.json", "best.set", "best.yaml", "tune.html"}) {
    std::cout << "wrote " << (t.out_dir / f).string() << "\n";
  }
  if (outcome.checked) std::cout << "wrote " << (t.out_dir / "check/compare.html").string() << "\n";
  return 0;
}

}  // namespace uavsim::apps
