#include "sim/tune/tuner.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <sstream>

#include "sim/batch/batch_compare.h"
#include "sim/batch/batch_folder.h"
#include "sim/batch/batch_manifest.h"
#include "sim/batch/batch_runner.h"
#include "sim/mission/mission_geometry.h"
#include "sim/report/output_files.h"
#include "sim/report/version.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"
#include "sim/tune/summary_expression.h"
#include "sim/tune/tune_html.h"
#include "sim/tune/tune_parameter.h"

namespace uavsim::sim {
namespace {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

struct Algorithm {
  const char* name;
  nlopt::algorithm id;
  bool constraints;
};

const Algorithm kAlgorithms[] = {
    {"bobyqa", nlopt::LN_BOBYQA, false},         {"cobyla", nlopt::LN_COBYLA, true},
    {"neldermead", nlopt::LN_NELDERMEAD, false}, {"sbplx", nlopt::LN_SBPLX, false},
    {"crs2", nlopt::GN_CRS2_LM, false},          {"isres", nlopt::GN_ISRES, true}};

// The local methods stop when a step in the unit cube is below this: a thousandth of a
// percent of each parameter's range, far below what the runs' noise resolves.
constexpr double kUnitTolerance = 1e-5;
// Their first steps: a tenth of each range.
constexpr double kInitialUnitStep = 0.1;
// The check's base seed follows the tuning's runs: run i of the check flies the seed of run
// N + i of the tuning's sequence (docs/batch.md, "Seeds"), so no check run is a tuning run.
constexpr std::uint64_t kSeedStride = 0x9e3779b97f4a7c15ULL;

// The shortest text that reads back as the very double.
std::string exactText(double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

std::string candidateFolder(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "candidates/%04d", index);
  return name;
}

// An advisory lock on OUT/.lock while the tune writes its folder (the kernel drops it when
// the process dies), so that two tunes on one --out do not fly the same candidates.
class TuneLock {
 public:
  explicit TuneLock(const fs::path& dir) {
    const fs::path file = dir / ".lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw std::runtime_error("cannot open '" + file.string() + "': " + std::strerror(errno));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw LoadError("--out " + dir.string(), 0, 0,
                      "another uavsim tune is writing this folder (it holds the lock on " +
                          file.string() + "); wait for it, or give another --out");
    }
  }
  ~TuneLock() { ::close(fd_); }
  TuneLock(const TuneLock&) = delete;
  TuneLock& operator=(const TuneLock&) = delete;

 private:
  int fd_ = -1;
};

struct Candidate {
  std::vector<double> unit;    // the optimiser's point
  std::vector<double> values;  // per parameter
  std::optional<double> objective;
  std::vector<std::optional<double>> violations;  // per constraint, <= 0 is met
  double objective_seen = 0.0;                    // what the optimiser was given
  std::vector<double> violations_seen;
  bool feasible = true;
  bool resumed = false;
  double wall_time_s = 0.0;
};

// A batch the tune flies or finds finished in its folder.
struct KeptBatch {
  json summary;
  bool resumed = false;
  double wall_time_s = 0.0;
};

struct Stopped {
  int signal;
};

class Tuner {
 public:
  Tuner(const TuneOptions& options, const std::function<void(const TuneProgress&)>& progress)
      : o_(options), progress_(progress) {}

  TuneOutcome run();

 private:
  void validate();
  std::vector<Override> candidateSets(const std::vector<double>& values,
                                      const std::vector<Override>& base) const;
  KeptBatch flyOrRead(const fs::path& folder, const std::vector<Override>& sets) const;
  const Candidate& candidateAt(const double* unit);
  void evaluate(Candidate& c, const json& summary, int index) const;
  int best() const;
  json inputsJson() const;
  json tuneJson(bool finished) const;
  void writeTuneJson(bool finished) const;
  void check();
  std::string bestSetLines() const;
  std::string bestFragment() const;

  static double objectiveCallback(unsigned n, const double* u, double* grad, void* data);

  const TuneOptions& o_;
  std::function<void(const TuneProgress&)> progress_;
  std::unique_ptr<ScenarioDocument> document_;
  std::string scenario_name_;
  std::vector<TuneParameter> params_;
  std::vector<double> start_values_;
  std::vector<double> start_units_;  // start_values_ in the unit cube
  std::vector<std::string> start_from_;
  std::unique_ptr<SummaryExpression> objective_;
  std::vector<SummaryConstraint> constraints_;
  const Algorithm* algorithm_ = nullptr;
  std::uint64_t seed_ = 0;
  std::vector<Override> base_sets_;   // --set, then --runs and --seed
  std::vector<Override> check_sets_;  // --set, then --check-runs and the fresh seed
  std::uint64_t check_seed_ = 0;

  std::vector<Candidate> candidates_;
  std::map<std::vector<double>, std::size_t> by_unit_;
  std::exception_ptr error_;
  nlopt::opt* opt_ = nullptr;
  std::string stop_reason_;
  int stopped_by_ = 0;
  std::optional<json> check_;
  TuneOutcome outcome_;
};

void Tuner::validate() {
  if (o_.budget < 1 || o_.budget > InputLimits::kMaxTuneBudget) {
    throw LoadError("--budget " + std::to_string(o_.budget), 0, 0,
                    "expected a number of candidates in [1, " +
                        std::to_string(InputLimits::kMaxTuneBudget) + "]");
  }
  if (o_.runs < 1 || o_.runs > InputLimits::kMaxRuns) {
    throw LoadError("--runs " + std::to_string(o_.runs), 0, 0,
                    "expected the runs of each candidate in [1, " +
                        std::to_string(InputLimits::kMaxRuns) + "]");
  }
  if (o_.check_runs < 0 || o_.check_runs > InputLimits::kMaxRuns) {
    throw LoadError("--check-runs " + std::to_string(o_.check_runs), 0, 0,
                    "expected the fresh runs of the check in [0, " +
                        std::to_string(InputLimits::kMaxRuns) + "] (0: no check)");
  }
  if (o_.jobs < 0) throw LoadError("--jobs", 0, 0, "expected a number of threads >= 1");
  if (o_.params.empty()) {
    throw LoadError("uavsim tune", 0, 0,
                    "expected at least one --param KEY=LO:HI[:log] (a --set path to tune)");
  }
  for (const std::string& text : o_.params) {
    TuneParameter p = parseTuneParameter(text);
    for (const TuneParameter& other : params_) {
      for (const std::string& key : p.keys) {
        if (std::find(other.keys.begin(), other.keys.end(), key) != other.keys.end()) {
          throw LoadError(p.text, 0, 0, key + " is tuned by " + other.text + " already");
        }
      }
    }
    for (const std::string& key : p.keys) {
      const std::string bare = key.rfind("scenario.", 0) == 0 ? key.substr(9) : key;
      if (bare == "sim.seed" || bare.rfind("monte_carlo.", 0) == 0) {
        throw LoadError(p.text, 0, 0,
                        key +
                            " is no parameter to tune: every candidate flies the same runs "
                            "(--runs, --seed) and seeds; tune the vehicle, controller, "
                            "planner, trajectory or mission");
      }
    }
    params_.push_back(std::move(p));
  }

  // The scenario every candidate flies, and the seed they share.
  base_sets_ = o_.sets;
  base_sets_.push_back(
      {"monte_carlo.runs", std::to_string(o_.runs), "--runs " + std::to_string(o_.runs)});
  {
    const ScenarioDocument first(o_.scenario_path, base_sets_, o_.load);
    seed_ = o_.seed ? *o_.seed : first.base().monte_carlo.seed;
  }
  base_sets_.push_back(
      {"monte_carlo.seed", std::to_string(seed_), "--seed " + std::to_string(seed_)});
  document_ = std::make_unique<ScenarioDocument>(o_.scenario_path, base_sets_, o_.load);
  const Scenario& base = document_->base();
  scenario_name_ = base.name;
  for (const TuneParameter& p : params_) {
    for (const Variation& v : base.monte_carlo.variations) {
      for (const std::string& key : p.keys) {
        const std::string bare = key.rfind("scenario.", 0) == 0 ? key.substr(9) : key;
        if (bare == v.path || "scenario." + bare == v.path) {
          v.where.fail("varies " + v.path + ", which " + p.text +
                       " tunes: a run's draw would replace the candidate's value");
        }
      }
    }
  }

  // Where each parameter starts: the scenario's value (with --set), else the middle.
  const ClearanceMonitor::Geometry geometry(base.world);
  for (const TuneParameter& p : params_) {
    std::optional<double> start;
    for (const std::string& key : p.keys) {
      const std::optional<std::string> text = document_->scalar(key);
      if (!text) continue;
      double v = 0.0;
      const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
      if (ec == std::errc() && end == text->data() + text->size() && std::isfinite(v)) {
        start = v;
        break;
      }
    }
    if (start && *start >= p.lo && *start <= p.hi) {
      start_values_.push_back(*start);
      start_from_.push_back("scenario");
    } else if (start) {
      start_values_.push_back(std::clamp(*start, p.lo, p.hi));
      start_from_.push_back("scenario, clamped into the bounds (it has " + exactText(*start) + ")");
    } else {
      start_values_.push_back(p.value(0.5));
      start_from_.push_back("the middle of the bounds (the scenario writes no number there)");
    }
    // Every value of the range must fly: its ends and its start (as a variation's are checked).
    for (const double value : {p.lo, p.hi, start_values_.back()}) {
      std::vector<Override> sets;
      for (const std::string& key : p.keys) sets.push_back({key, exactText(value)});
      try {
        MissionKeys keys;
        Scenario s = document_->instantiate(sets, &keys);
        resolveMissionGeometry(s, keys, geometry);
      } catch (const LoadError& e) {
        throw LoadError(p.text, 0, 0,
                        "the scenario refuses the value " + exactText(value) +
                            " this parameter takes, so its candidates could not fly: " + e.what());
      }
    }
  }

  const std::vector<std::string> keys = summaryKeys(runsCsvLayout(base.monte_carlo));
  objective_ =
      std::make_unique<SummaryExpression>(o_.objective, "--objective " + o_.objective, keys);
  for (const std::string& text : o_.constraints) {
    constraints_.emplace_back(text, "--constraint " + text, keys);
  }

  const std::string name =
      o_.algorithm.empty() ? (constraints_.empty() ? "bobyqa" : "cobyla") : o_.algorithm;
  for (const Algorithm& a : kAlgorithms) {
    if (name == a.name) algorithm_ = &a;
  }
  std::string names;
  for (const std::string& n : tuneAlgorithms()) names += (names.empty() ? "" : ", ") + n;
  if (!algorithm_) {
    throw LoadError("--algorithm " + name, 0, 0, "expected one of " + names);
  }
  if (!constraints_.empty() && !algorithm_->constraints) {
    throw LoadError("--algorithm " + name, 0, 0,
                    "takes no constraints; with --constraint use cobyla (local) or isres (global)");
  }
  check_seed_ = seed_ + kSeedStride * static_cast<std::uint64_t>(o_.runs);
  check_sets_ = o_.sets;
  check_sets_.push_back({"monte_carlo.runs", std::to_string(o_.check_runs),
                         "--check-runs " + std::to_string(o_.check_runs)});
  check_sets_.push_back({"monte_carlo.seed", std::to_string(check_seed_), "the check's seed"});
}

std::vector<Override> Tuner::candidateSets(const std::vector<double>& values,
                                           const std::vector<Override>& base) const {
  std::vector<Override> sets = base;
  for (std::size_t i = 0; i < params_.size(); ++i) {
    for (const std::string& key : params_[i].keys) sets.push_back({key, exactText(values[i])});
  }
  return sets;
}

KeptBatch Tuner::flyOrRead(const fs::path& folder, const std::vector<Override>& sets) const {
  KeptBatch kept;
  const fs::path dir = o_.out_dir / folder;
  std::vector<std::string> wanted;
  for (const Override& s : sets) wanted.push_back(s.key + "=" + s.value);
  if (fs::exists(dir / "manifest.json")) {
    const BatchManifest m = BatchManifest::read(dir / "manifest.json");
    if (m.sets != wanted) {
      throw LoadError((o_.out_dir / "tune.json").string(), 0, 0,
                      "the kept batch " + dir.string() +
                          " holds other parameters than this tune gives it now, so it cannot be "
                          "resumed (another build, or edited files); give another --out");
    }
    if (fs::exists(dir / "summary.json")) {
      std::ifstream in(dir / "summary.json");
      kept.summary = json::parse(in, nullptr, false);
      kept.resumed = !kept.summary.is_discarded();
    }
  }
  if (!kept.resumed) {
    BatchOptions b;
    b.scenario_path = o_.scenario_path;
    b.sets = sets;
    b.load = o_.load;
    b.jobs = o_.jobs;
    b.out_dir = dir;
    b.overlay = false;  // candidates are numbers; their report needs no 3D view
    b.stop = o_.stop;
    const BatchOutcome outcome = runBatch(b);
    if (outcome.stopped_by != 0) throw Stopped{outcome.stopped_by};
    kept.wall_time_s = outcome.wall_time_s;
    std::ifstream in(dir / "summary.json");
    kept.summary = json::parse(in);
  }
  return kept;
}

void Tuner::evaluate(Candidate& c, const json& summary, int index) const {
  const SummaryValues values = summaryValues(summary);
  c.objective = objective_->evaluate(values);
  // A value the summary does not have (a null metric) is worse than any seen.
  const auto penalty = [&](const std::function<std::optional<double>(const Candidate&)>& of) {
    std::optional<double> lo, hi;
    for (const Candidate& seen : candidates_) {
      if (const std::optional<double> v = of(seen)) {
        lo = std::min(lo.value_or(*v), *v);
        hi = std::max(hi.value_or(*v), *v);
      }
    }
    return hi ? std::optional<double>(*hi + (*hi - *lo) + 1.0) : std::nullopt;
  };
  const auto undefined = [&](const std::string& flag, const std::vector<std::string>& names) {
    std::string null;
    for (const std::string& n : names) {
      const auto it = values.find(n);
      if (it == values.end() || !it->second) null += (null.empty() ? "" : ", ") + n;
    }
    return LoadError(flag, 0, 0,
                     "has no value at the start (" + candidateFolder(index) + "/summary.json): " +
                         (null.empty() ? "it is not a finite number"
                                       : null + " is null there (no run reports it)") +
                         "; name summary keys this scenario's runs report");
  };
  if (c.objective) {
    c.objective_seen = *c.objective;
  } else if (const auto p = penalty([](const Candidate& s) { return s.objective; })) {
    c.objective_seen = *p;
  } else {
    throw undefined("--objective " + o_.objective, objective_->names());
  }
  c.feasible = true;
  for (std::size_t k = 0; k < constraints_.size(); ++k) {
    const std::optional<double> v = constraints_[k].violation(values);
    c.violations.push_back(v);
    if (v) {
      c.violations_seen.push_back(*v);
    } else if (const auto p = penalty([k](const Candidate& s) { return s.violations[k]; })) {
      c.violations_seen.push_back(std::max(*p, 1.0));
    } else {
      throw undefined("--constraint " + constraints_[k].text(), constraints_[k].names());
    }
    c.feasible = c.feasible && v && *v <= 0.0;
  }
}

const Candidate& Tuner::candidateAt(const double* unit) {
  std::vector<double> u(unit, unit + params_.size());
  if (const auto it = by_unit_.find(u); it != by_unit_.end()) return candidates_[it->second];
  if (static_cast<int>(candidates_.size()) >= o_.budget) {
    stop_reason_ = "budget";
    opt_->force_stop();
    return candidates_.back();
  }
  if (o_.stop && o_.stop->load() != 0) throw Stopped{o_.stop->load()};
  const int index = static_cast<int>(candidates_.size());
  Candidate c;
  c.unit = u;
  for (std::size_t i = 0; i < params_.size(); ++i) {
    // A coordinate at the start is the scenario's own value, not its round trip through the
    // unit cube (4.5 would come back as 4.499999999999999).
    c.values.push_back(u[i] == start_units_[i] ? start_values_[i] : params_[i].value(u[i]));
  }
  const KeptBatch kept = flyOrRead(candidateFolder(index), candidateSets(c.values, base_sets_));
  c.resumed = kept.resumed;
  c.wall_time_s = kept.wall_time_s;
  evaluate(c, kept.summary, index);
  candidates_.push_back(std::move(c));
  by_unit_[u] = candidates_.size() - 1;
  writeTuneJson(false);
  if (progress_) {
    const Candidate& last = candidates_.back();
    TuneProgress p;
    p.candidate = index;
    p.budget = o_.budget;
    p.resumed = last.resumed;
    for (std::size_t i = 0; i < params_.size(); ++i) {
      p.params += (i ? ", " : "") + params_[i].name() + "=" + exactText(last.values[i]);
    }
    p.objective = last.objective;
    p.feasible = last.feasible;
    p.best = best();
    p.best_objective = candidates_[static_cast<std::size_t>(p.best)].objective;
    p.wall_time_s = last.wall_time_s;
    progress_(p);
  }
  return candidates_.back();
}

double Tuner::objectiveCallback(unsigned, const double* u, double*, void* data) {
  auto* t = static_cast<Tuner*>(data);
  if (t->error_) return 0.0;
  try {
    return t->candidateAt(u).objective_seen;
  } catch (...) {
    t->error_ = std::current_exception();
    t->opt_->force_stop();
    return 0.0;
  }
}

struct ConstraintRef {
  Tuner* tuner;
  std::size_t index;
};

int Tuner::best() const {
  // Feasible and lowest; with none feasible, the least violation. Ties: the earliest.
  int best = 0;
  const auto score = [](const Candidate& c) {
    double v = 0.0;
    for (double g : c.violations_seen) v += std::max(0.0, g);
    return v;
  };
  for (std::size_t i = 1; i < candidates_.size(); ++i) {
    const Candidate &c = candidates_[i], &b = candidates_[static_cast<std::size_t>(best)];
    const bool better = c.feasible != b.feasible ? c.feasible
                                                 : (c.feasible ? c.objective_seen < b.objective_seen
                                                               : score(c) < score(b));
    if (better) best = static_cast<int>(i);
  }
  return best;
}

json Tuner::inputsJson() const {
  json j;
  j["scenario_file"] = o_.scenario_path;
  json sets = json::array();
  for (const Override& s : o_.sets) sets.push_back(s.key + "=" + s.value);
  j["sets"] = sets;
  j["content_hash"] = batchContentHash(document_->base(), o_.sets);
  json params = json::array();
  for (std::size_t i = 0; i < params_.size(); ++i) {
    const TuneParameter& p = params_[i];
    params.push_back({{"name", p.name()},
                      {"keys", p.keys},
                      {"lo", p.lo},
                      {"hi", p.hi},
                      {"scale", p.log ? "log" : "linear"},
                      {"start", start_values_[i]},
                      {"start_from", start_from_[i]}});
  }
  j["params"] = params;
  j["objective"] = o_.objective;
  j["constraints"] = o_.constraints;
  j["runs"] = o_.runs;
  j["seed"] = seed_;
  j["algorithm"] = algorithm_->name;
  j["check_runs"] = o_.check_runs;
  return j;
}

json Tuner::tuneJson(bool finished) const {
  json j;
  j["format"] = "uavsim-tune-1";
  j["uavsim"] = {{"version", version()}, {"git_commit", gitCommit()}};
  j["scenario"] = scenario_name_;
  j["inputs"] = inputsJson();
  j["budget"] = o_.budget;
  j["finished"] = finished;
  j["stop_reason"] = finished ? json(stop_reason_) : json(nullptr);
  json list = json::array();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Candidate& c = candidates_[i];
    json params = json::object();
    for (std::size_t k = 0; k < params_.size(); ++k) params[params_[k].name()] = c.values[k];
    json constraints = json::array();
    for (const auto& v : c.violations) constraints.push_back(v ? json(*v) : json(nullptr));
    list.push_back({{"index", i},
                    {"params", params},
                    {"objective", c.objective ? json(*c.objective) : json(nullptr)},
                    {"constraints", constraints},
                    {"feasible", c.feasible},
                    {"batch", candidateFolder(static_cast<int>(i))}});
  }
  j["candidates"] = list;
  j["best"] = candidates_.empty() ? json(nullptr) : json(best());
  j["check"] = check_ ? *check_ : json(nullptr);
  return j;
}

void Tuner::writeTuneJson(bool finished) const {
  writeFilesAtomically(o_.out_dir, {{"tune.json", tuneJson(finished).dump(2) + "\n"}});
}

std::string Tuner::bestSetLines() const {
  const Candidate& b = candidates_[static_cast<std::size_t>(best())];
  std::string lines;
  for (std::size_t i = 0; i < params_.size(); ++i) {
    for (const std::string& key : params_[i].keys) {
      lines += "--set " + key + "=" + exactText(b.values[i]) + "\n";
    }
  }
  return lines;
}

std::string Tuner::bestFragment() const {
  const int index = best();
  const Candidate& b = candidates_[static_cast<std::size_t>(index)];
  std::vector<Override> values;
  for (std::size_t i = 0; i < params_.size(); ++i) {
    for (const std::string& key : params_[i].keys) values.push_back({key, exactText(b.values[i])});
  }
  std::string text = "# uavsim tune: candidate " + std::to_string(index) + " of " +
                     (o_.out_dir / "tune.json").string() + "; paste below 'scenario:' of " +
                     o_.scenario_path + " (replacing these keys there)\n";
  std::istringstream lines(document_->fragment(values));
  for (std::string line; std::getline(lines, line);) text += "  " + line + "\n";
  return text;
}

void Tuner::check() {
  const int index = best();
  if (o_.check_runs == 0 || index == 0) return;
  const Candidate& start = candidates_.front();
  const Candidate& b = candidates_[static_cast<std::size_t>(index)];
  const KeptBatch a = flyOrRead("check/start", candidateSets(start.values, check_sets_));
  // Named by the candidate, so that a resume with a larger budget and another best keeps both.
  char best_folder[32];
  std::snprintf(best_folder, sizeof best_folder, "check/best_%04d", index);
  const KeptBatch z = flyOrRead(best_folder, candidateSets(b.values, check_sets_));
  const BatchComparison comparison =
      compareBatchFolders(o_.out_dir / "check/start", o_.out_dir / best_folder, CompareOptions{});
  writeComparison(o_.out_dir / "check", comparison);

  json j;
  j["seed"] = check_seed_;
  j["runs"] = o_.check_runs;
  j["compare"] = "check/compare.json";
  const auto side = [&](const KeptBatch& kept, const char* folder) {
    const SummaryValues values = summaryValues(kept.summary);
    const std::optional<double> objective = objective_->evaluate(values);
    json constraints = json::array();
    for (const SummaryConstraint& c : constraints_) {
      const std::optional<double> v = c.violation(values);
      constraints.push_back(v ? json(*v) : json(nullptr));
    }
    return json{{"batch", folder},
                {"objective", objective ? json(*objective) : json(nullptr)},
                {"constraints", constraints},
                {"success_rate", kept.summary["success_rate"]}};
  };
  j["start"] = side(a, "check/start");
  j["best"] = side(z, best_folder);
  // The comparison of the metrics the objective and constraints name.
  std::vector<std::string> columns;
  std::vector<std::string> names = objective_->names();
  for (const SummaryConstraint& c : constraints_) {
    for (const std::string& n : c.names()) names.push_back(n);
  }
  for (const std::string& n : names) {
    if (n.rfind("metrics.", 0) != 0) continue;
    const std::string column = n.substr(8, n.rfind('.') - 8);
    if (std::find(columns.begin(), columns.end(), column) == columns.end()) {
      columns.push_back(column);
    }
  }
  json metrics = json::object();
  const json compared = comparisonJson(comparison);
  for (const std::string& column : columns) {
    if (compared["metrics"].contains(column)) metrics[column] = compared["metrics"][column];
  }
  j["metrics"] = metrics;
  j["success_rate_difference"] = compared["success_rate_difference"];
  j["paired"] = comparison.paired;
  check_ = j;
  outcome_.checked = true;
}

TuneOutcome Tuner::run() {
  validate();
  // One kind of result per folder: a tune's folder is no batch and no run.
  const FolderKind kind = folderKind(o_.out_dir);
  if (kind != FolderKind::kEmpty) {
    throw LoadError("--out " + o_.out_dir.string(), 0, 0,
                    std::string("holds ") + folderKindName(kind) +
                        "; a tune writes a folder of its own: give another --out");
  }
  std::error_code ec;
  fs::create_directories(o_.out_dir, ec);
  if (!fs::is_directory(o_.out_dir, ec)) {
    throw std::runtime_error("cannot create output folder '" + o_.out_dir.string() + "'");
  }
  const TuneLock lock(o_.out_dir);
  removeStaleTemporaries(o_.out_dir);
  if (fs::exists(o_.out_dir / "tune.json")) {
    std::ifstream in(o_.out_dir / "tune.json");
    const json kept = json::parse(in, nullptr, false);
    const json wanted = inputsJson();
    if (kept.is_discarded() || !kept.contains("inputs")) {
      throw LoadError((o_.out_dir / "tune.json").string(), 0, 0,
                      "is no tune.json this build reads; give another --out");
    }
    for (const auto& [key, value] : wanted.items()) {
      if (kept["inputs"].value(key, json(nullptr)) != value) {
        throw LoadError((o_.out_dir / "tune.json").string(), 0, 0,
                        "holds another tune: its " + key + " is " +
                            kept["inputs"].value(key, json(nullptr)).dump() + ", this one's " +
                            value.dump() + "; give another --out, or the same inputs to resume");
      }
    }
  }

  const std::size_t n = params_.size();
  nlopt::srand(seed_);
  nlopt::opt opt(algorithm_->id, static_cast<unsigned>(n));
  opt_ = &opt;
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(objectiveCallback, this);
  std::vector<ConstraintRef> refs;
  for (std::size_t k = 0; k < constraints_.size(); ++k) refs.push_back({this, k});
  for (ConstraintRef& r : refs) {
    opt.add_inequality_constraint(
        [](unsigned, const double* u, double*, void* data) {
          auto* ref = static_cast<ConstraintRef*>(data);
          Tuner* t = ref->tuner;
          if (t->error_) return 0.0;
          try {
            return t->candidateAt(u).violations_seen[ref->index];
          } catch (...) {
            t->error_ = std::current_exception();
            t->opt_->force_stop();
            return 0.0;
          }
        },
        &r, 0.0);
  }
  opt.set_xtol_abs(kUnitTolerance);
  opt.set_initial_step(kInitialUnitStep);
  for (std::size_t i = 0; i < n; ++i) start_units_.push_back(params_[i].unit(start_values_[i]));
  std::vector<double> u = start_units_;

  try {
    candidateAt(u.data());  // the start is candidate 0, whatever the algorithm draws first
    if (o_.budget > 1) {
      double f = 0.0;
      try {
        opt.optimize(u, f);
        stop_reason_ = "converged";
      } catch (const nlopt::forced_stop&) {
      } catch (const nlopt::roundoff_limited&) {
        stop_reason_ = "roundoff";
      }
      if (error_) std::rethrow_exception(error_);
    } else {
      stop_reason_ = "budget";
    }
  } catch (const Stopped& s) {
    outcome_.stopped_by = s.signal;
    outcome_.candidates = static_cast<int>(candidates_.size());
    return outcome_;
  }
  if (stop_reason_.empty()) stop_reason_ = "budget";

  try {
    check();
  } catch (const Stopped& s) {
    outcome_.stopped_by = s.signal;
    outcome_.candidates = static_cast<int>(candidates_.size());
    return outcome_;
  }
  const json tune = tuneJson(true);
  writeFilesAtomically(o_.out_dir, {{"best.set", bestSetLines()},
                                    {"best.yaml", bestFragment()},
                                    {"tune.html", tuneHtml(tune, o_.out_dir)},
                                    {"tune.json", tune.dump(2) + "\n"}});
  outcome_.candidates = static_cast<int>(candidates_.size());
  for (const Candidate& c : candidates_) outcome_.resumed += c.resumed ? 1 : 0;
  outcome_.best = best();
  outcome_.best_feasible = candidates_[static_cast<std::size_t>(outcome_.best)].feasible;
  outcome_.stop_reason = stop_reason_;
  return outcome_;
}

}  // namespace

const std::vector<std::string>& tuneAlgorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Algorithm& a : kAlgorithms) v.push_back(a.name);
    return v;
  }();
  return names;
}

TuneOutcome runTune(const TuneOptions& options,
                    const std::function<void(const TuneProgress&)>& progress) {
  Tuner tuner(options, progress);
  return tuner.run();
}

}  // namespace uavsim::sim
