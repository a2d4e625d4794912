// The Python module's C++ part `uavsim._core` (pybind11; the package `uavsim` re-exports it):
// load and change scenarios with the file's validation, fly them, plan them, run batches, step
// a flight from Python (Env), and the cores of the gymnasium environments (uavsim.gym). C++
// works with the GIL released.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "apps/python/array_ring.h"
#include "apps/python/episode_choice.h"
#include "apps/python/fast_call.h"
#include "apps/python/gil_release.h"
#include "apps/python/gym_episode.h"
#include "apps/python/stepped_flight.h"
#include "apps/python/thread_pool.h"
#include "apps/python/tune_binding.h"
#include "control/gravity.h"
#include "planning/planner_factory.h"
#include "sim/batch/batch_folder.h"
#include "sim/batch/monte_carlo.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/flight/flight.h"
#include "sim/mission/mission_geometry.h"
#include "sim/mission/mission_planner.h"
#include "sim/physics/euler_angles.h"
#include "sim/physics/ray_caster.h"
#include "sim/report/detail_csv.h"
#include "sim/report/output_files.h"
#include "sim/report/plan_json.h"
#include "sim/report/run_outputs.h"
#include "sim/report/shell_quote.h"
#include "sim/report/summary_json.h"
#include "sim/report/trajectory_csv.h"
#include "sim/report/version.h"
#include "sim/sampling/sampling_planner.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"
#include "sim/world/world_range.h"

namespace py = pybind11;
using namespace uavsim;
using python::EpisodeChoice;
using python::GilRelease;

namespace {

// A string for the loader: NUL ends a C string (the message would stop there and the file
// system read another path), so it is refused, named with the NUL escaped.
std::string noNul(std::string text, const std::string& what) {
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    throw sim::LoadError(text.substr(0, std::min<std::size_t>(nul, 200)) + "\\0...", 0, 0,
                         what + " cannot hold a NUL character");
  }
  return text;
}

// A Python value as the text of a --set value: validated exactly like a value in the file.
// numpy's scalars count as the numbers they are (numpy.int64 as an int, numpy.bool_ as a bool).
std::string setText(const py::handle& value) {
  const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, numpy_bool)) {
    return py::bool_(py::reinterpret_borrow<py::object>(value)) ? "true" : "false";
  }
  if (PyIndex_Check(value.ptr())) {  // int, numpy's integers: anything with __index__
    const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (!index) throw py::error_already_set();
    return py::str(index);
  }
  if (py::isinstance<py::float_>(value) ||
      (!py::isinstance<py::str>(value) && PyObject_HasAttrString(value.ptr(), "__float__"))) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g",
                  py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
    return buffer;
  }
  if (py::isinstance<py::str>(value)) return noNul(value.cast<std::string>(), "a --set value");
  throw py::type_error("a --set value must be a bool, int, float or str, got " +
                       std::string(py::str(value.get_type())));
}

std::vector<sim::Override> setsOf(const py::dict& set) {
  std::vector<sim::Override> sets;
  for (const auto& [key, value] : set) {
    if (!py::isinstance<py::str>(key)) {
      throw py::type_error("a --set key must be a str (a dotted path), got " +
                           std::string(py::str(key.get_type())));
    }
    sets.push_back({noNul(key.cast<std::string>(), "a --set key"), setText(value)});
  }
  return sets;
}

py::object jsonToPython(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::tuple xyz(const Eigen::Vector3d& p) { return py::make_tuple(p.x(), p.y(), p.z()); }

// The keys of the dicts every step returns, made once (never freed: they outlive the
// interpreter's teardown order): making them per step cost a third of a hover's step.
struct InfoKeys {
  py::str t{"t"}, clearance_m{"clearance_m"}, collisions{"collisions"}, reference{"reference"},
      failure{"failure"}, success{"success"};
};
const InfoKeys& infoKeys() {
  static const InfoKeys* keys = new InfoKeys;
  return *keys;
}

// d[key] = value for a dict just made (PyDict_SetItem: no accessor, no generic lookup).
void setItem(const py::dict& d, const py::str& key, const py::handle& value) {
  if (PyDict_SetItem(d.ptr(), key.ptr(), value.ptr()) != 0) throw py::error_already_set();
}

py::array_t<double> doubles(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::array_t<double> doubles(const Eigen::Vector4d& v) { return py::array_t<double>(4, v.data()); }

// A sampled value as the Python value it stands for: a float for the uniform and normal
// variations; a choice as written (an int, a float, a bool or a str).
py::object sampledValue(const sim::Variation& v, const std::string& text) {
  if (v.kind != sim::Variation::Kind::kChoice) return py::float_(std::stod(text));
  const char* end = text.data() + text.size();
  long long i = 0;
  if (auto [p, ec] = std::from_chars(text.data(), end, i); ec == std::errc() && p == end) {
    return py::int_(i);
  }
  double d = 0.0;
  if (auto [p, ec] = std::from_chars(text.data(), end, d); ec == std::errc() && p == end) {
    return py::float_(d);
  }
  if (text == "true" || text == "false") return py::bool_(text == "true");
  return py::str(text);
}

py::dict sampledDict(const sim::MonteCarloParams& mc, const std::vector<sim::Override>& sampled) {
  py::dict d;
  for (std::size_t i = 0; i < sampled.size() && i < mc.variations.size(); ++i) {
    d[py::str(sampled[i].key)] = sampledValue(mc.variations[i], sampled[i].value);
  }
  return d;
}

// A scenario file with its --set values, loaded and validated; changed only through set(),
// which validates the new value as the file's loader does (LoadError otherwise). The file is
// read once: set(), the batches and the environments' episodes build on the text then read
// (an edit or a deletion of the file changes nothing). Its state (--set values, scenario) is
// replaced whole by set(), so a flight on another thread keeps the one it started with; a copy
// shares the state at the time. Pickled as its file and --set values (loaded again, so
// validated again, on unpickling).
class PyScenario {
 public:
  struct State {
    std::vector<sim::Override> sets;
    sim::Scenario scenario;  // as loaded, its mission resolved: what uavsim.run flies
    std::shared_ptr<const sim::WorldModel> world;  // its world's model, built once
    mutable std::mutex source_mutex;
    mutable std::shared_ptr<const sim::MonteCarloSource> source;  // built at first use
  };

  PyScenario(std::string path, std::vector<sim::Override> sets)
      : path_(noNul(std::move(path), "a path")) {
    GilRelease release;
    text_ = std::make_shared<const sim::ScenarioDocument>(path_, sets);
    state_.store(load(std::move(sets)));
  }
  PyScenario(const PyScenario& other)
      : path_(other.path_), text_(other.text_), state_(other.state()) {}

  void set(const std::string& key, const py::handle& value) {
    sim::Override change{noNul(key, "a --set key"), setText(value)};
    GilRelease release;
    // One set() at a time, so that two threads' changes both land.
    std::lock_guard<std::mutex> lock(*set_mutex_);
    std::vector<sim::Override> sets = state()->sets;
    std::erase_if(sets, [&](const sim::Override& o) { return o.key == change.key; });
    sets.push_back(std::move(change));
    state_.store(load(std::move(sets)));  // on a LoadError the state stays
  }

  std::shared_ptr<const State> state() const { return state_.load(); }
  const std::string& path() const { return path_; }
  py::dict setsDict() const {
    py::dict d;
    for (const sim::Override& o : state()->sets) d[py::str(o.key)] = o.value;
    return d;
  }
  // The command that reproduces a run of it from a shell.
  std::string command() const { return commandOf(*state()); }
  std::string commandOf(const State& st) const {
    std::string c = "uavsim run " + sim::shellQuote(path_);
    for (const sim::Override& o : st.sets) {
      c += " --set " + sim::shellQuote(o.key + "=" + o.value);
    }
    return c;
  }
  // Its batch's runs are built from this: the environments' episodes.
  std::shared_ptr<const sim::MonteCarloSource> source() const {
    const std::shared_ptr<const State> st = state();
    GilRelease release;
    std::lock_guard<std::mutex> lock(st->source_mutex);
    if (!st->source) st->source = std::make_shared<const sim::MonteCarloSource>(*text_, st->sets);
    return st->source;
  }

 private:
  std::shared_ptr<const State> load(std::vector<sim::Override> sets) const {
    auto st = std::make_shared<State>();
    const sim::ScenarioDocument document(*text_, sets);
    sim::CompiledMission mission = sim::compileMission(document.base(), document.missionKeys());
    st->scenario = std::move(mission.scenario);
    st->world = std::move(mission.world);
    st->sets = std::move(sets);
    return st;
  }

  std::string path_;
  std::shared_ptr<const sim::ScenarioDocument> text_;  // the file as read, with the first sets
  std::atomic<std::shared_ptr<const State>> state_;
  std::shared_ptr<std::mutex> set_mutex_ = std::make_shared<std::mutex>();
};

py::dict vehicleDict(const sim::Scenario& s) {
  const sim::VehicleParams& v = s.vehicle;
  py::dict d;
  d["preset"] = v.preset;
  d["mass_kg"] = v.mass_kg;
  d["gravity_mps2"] = control::kStandardGravity_mps2;
  d["hover_thrust_N"] = v.mass_kg * control::kStandardGravity_mps2;
  d["max_thrust_N"] = 4.0 * v.max_rotor_thrust_N;
  d["max_rotor_thrust_N"] = v.max_rotor_thrust_N;
  d["min_rotor_thrust_N"] = v.min_rotor_thrust_N;
  d["max_rotor_speed_radps"] = v.maxRotorSpeed_radps();
  d["arm_length_m"] = v.arm_length_m;
  d["collision_radius_m"] = v.collision_radius_m;
  return d;
}

py::object rangeSensorDict(const sim::Scenario& s) {
  if (!s.disturbances.sensors.range) return py::none();
  const sim::RangeSensorParams& r = *s.disturbances.sensors.range;
  py::dict d;
  d["type"] = r.type == sim::RangeSensorType::kLidar ? "lidar" : "depth";
  d["horizontal_beams"] = r.horizontal_beams;
  d["vertical_beams"] = r.vertical_beams;
  d["beams"] = r.beamCount();
  d["min_range_m"] = r.min_range_m;
  d["max_range_m"] = r.max_range_m;
  d["rate_hz"] = r.rate_hz;
  return d;
}

const char* missionName(sim::MissionType t) {
  switch (t) {
    case sim::MissionType::kGoto:
      return "goto";
    case sim::MissionType::kInspectLine:
      return "inspect_line";
    case sim::MissionType::kLand:
      return "land";
    case sim::MissionType::kWaypoints:
      return "waypoints";
    case sim::MissionType::kPatrol:
      return "patrol";
    case sim::MissionType::kInspectTower:
      return "inspect_tower";
  }
  return "?";
}

// One flight's outputs: summary (the keys of summary.json), trajectory, detail and clearance as
// dicts of numpy arrays (pandas.DataFrame(result.trajectory) takes them), write(out_dir).
class PyResult {
 public:
  PyResult(sim::FlightResult result, sim::Scenario scenario, std::string command)
      : result_(std::move(result)), scenario_(std::move(scenario)), command_(std::move(command)) {}

  py::object summary() const { return jsonToPython(sim::summaryJson(result_)); }

  py::dict trajectory() const {
    // trajectory.csv's columns, in its order (the contract's, then the extensions); NaN where
    // the file leaves a field empty.
    std::vector<std::string> names(std::begin(sim::kTrajectoryCsvColumns),
                                   std::end(sim::kTrajectoryCsvColumns));
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    return columns(names, result_.log, [&](const sim::LogRow& r, double* out) {
      for (const std::optional<double>& v : sim::trajectoryCsvValues(r)) *out++ = v.value_or(kNaN);
    });
  }

  // detail.csv's columns (sim.detail_log; empty arrays without it).
  py::dict detail() const {
    return columns(columnsOf(sim::kDetailCsvHeader), result_.detail,
                   [](const sim::DetailRow& r, double* out) {
                     const auto put = [&](const auto& v) {
                       for (int i = 0; i < v.size(); ++i) *out++ = v[i];
                     };
                     *out++ = r.t_s;
                     put(r.p_W);
                     put(r.v_W);
                     put(r.q_WB);
                     put(r.omega_B);
                     put(r.rotor_speed_radps);
                     put(r.rotor_accel_radps2);
                     put(r.thrust_factor);
                     put(r.wind_W);
                   });
  }

  py::dict clearance() const {
    py::list name, cls;
    std::vector<double> min_m, time_s, x, y, z;
    for (const sim::ObjectClearance& c : result_.clearance_per_object) {
      name.append(c.name);
      cls.append(c.object_class);
      min_m.push_back(c.min_m);
      time_s.push_back(c.time_s);
      x.push_back(c.p_W.x());
      y.push_back(c.p_W.y());
      z.push_back(c.p_W.z());
    }
    py::dict d;
    d["name"] = name;
    d["class"] = cls;
    d["min_m"] = doubles(min_m);
    d["time_s"] = doubles(time_s);
    d["x"] = doubles(x);
    d["y"] = doubles(y);
    d["z"] = doubles(z);
    return d;
  }

  std::vector<std::string> files(bool scene) const {
    return sim::runOutputNames(scenario_, {.scene = scene, .map_in_folder = true});
  }

  // What `uavsim run` writes, into out_dir, checked as `uavsim run --out` checks it: a folder
  // of another kind (a batch), a non-regular file or an input in the way is a LoadError.
  std::vector<std::string> write(const std::filesystem::path& out_dir, bool scene) const {
    const std::vector<std::string> names = files(scene);
    GilRelease release;
    sim::checkOutputFolder(out_dir, "out_dir", names, sim::inputFiles(scenario_));
    sim::requireFolderFor(out_dir, sim::FolderKind::kRun, "out_dir");
    sim::writeFilesAtomically(out_dir, sim::runOutputs(result_, scenario_, command_, names));
    return names;
  }

  const sim::FlightResult& result() const { return result_; }

 private:
  static std::vector<std::string> columnsOf(const char* header) {
    std::vector<std::string> names;
    std::stringstream line(header);
    for (std::string name; std::getline(line, name, ',');) names.push_back(name);
    return names;
  }

  template <typename Row, typename Fill>
  static py::dict columns(const std::vector<std::string>& names, const std::vector<Row>& rows,
                          Fill fill) {
    const std::size_t n = rows.size();
    std::vector<py::array_t<double>> arrays;
    for (std::size_t c = 0; c < names.size(); ++c) {
      arrays.emplace_back(static_cast<py::ssize_t>(n));
    }
    std::vector<double*> data;
    for (auto& a : arrays) data.push_back(a.mutable_data());
    std::vector<double> row(names.size());
    for (std::size_t i = 0; i < n; ++i) {
      fill(rows[i], row.data());
      for (std::size_t c = 0; c < names.size(); ++c) data[c][i] = row[c];
    }
    py::dict d;
    for (std::size_t c = 0; c < names.size(); ++c) d[py::str(names[c])] = arrays[c];
    return d;
  }

  sim::FlightResult result_;
  sim::Scenario scenario_;
  std::string command_;
};

// Flies with the GIL released, checking for Ctrl-C every few milliseconds of the flight.
PyResult runScenario(const PyScenario& s) {
  const std::shared_ptr<const PyScenario::State> st = s.state();
  sim::FlightResult r;
  try {
    GilRelease release;
    r = sim::fly(st->scenario, st->world, [&](double) {
      if (!release.signalsOk()) throw python::Interrupted();
    });
  } catch (const python::Interrupted&) {
    throw py::error_already_set();
  }
  return PyResult(std::move(r), st->scenario,
                  s.commandOf(*st) + " --seed " + std::to_string(st->scenario.sim.seed));
}

// The runs of a batch, flown on `jobs` threads, handed to Python as they finish (in the order
// they finish; each carries its run index). Iterating waits with the GIL released.
class PyBatch {
 public:
  struct Item {
    std::int64_t run = 0;
    std::uint64_t seed = 0;
    std::vector<sim::Override> sampled;
    std::optional<sim::FlightResult> result;
    sim::Scenario scenario;
    std::string error;
  };

  PyBatch(const PyScenario& s, std::int64_t runs, int jobs)
      : source_(s.source()), command_(s.command()), runs_(runs) {
    if (runs < 1 || runs > sim::InputLimits::kMaxRuns) {
      throw sim::LoadError("batch", 0, 0,
                           "runs must be 1 to " + std::to_string(sim::InputLimits::kMaxRuns) +
                               " (as monte_carlo.runs), got " + std::to_string(runs));
    }
    if (jobs < 0) {
      throw sim::LoadError("batch", 0, 0,
                           "jobs must be 0 (one per core) or more, got " + std::to_string(jobs));
    }
    // As the command line: no more threads than runs.
    const std::int64_t threads = std::min<std::int64_t>(
        runs, std::max(1, jobs > 0 ? jobs : static_cast<int>(std::thread::hardware_concurrency())));
    try {
      for (std::int64_t t = 0; t < threads; ++t) workers_.emplace_back([this] { work(); });
    } catch (const std::system_error& e) {
      // The system has no more threads to give: fly on those made, or refuse with none.
      if (workers_.empty()) {
        throw std::runtime_error(std::string("batch: cannot start a thread: ") + e.what());
      }
    }
  }
  ~PyBatch() {
    stop_ = true;
    GilRelease release;
    for (std::thread& t : workers_) t.join();
  }

  // The next finished run. The GIL is released before the batch's mutex is taken (and never
  // taken back while holding it): several Python threads may iterate one batch.
  py::object next() {
    Item item;
    bool have = false;
    try {
      GilRelease release;
      std::unique_lock<std::mutex> lock(mutex_);
      while (done_.empty() && delivered_ < runs_) {
        if (ready_.wait_for(lock, std::chrono::milliseconds(100)) == std::cv_status::timeout) {
          lock.unlock();
          if (!release.signalsOk()) throw python::Interrupted();  // Ctrl-C while waiting
          lock.lock();
        }
      }
      if (!done_.empty()) {
        item = std::move(done_.front());
        done_.pop_front();
        ++delivered_;
        have = true;
      }
    } catch (const python::Interrupted&) {
      throw py::error_already_set();
    }
    if (!have) throw py::stop_iteration();
    py::dict d;
    d["run"] = item.run;
    d["seed"] = item.seed;
    d["sampled"] = sampledDict(source_->base().monte_carlo, item.sampled);
    if (item.result) {
      d["result"] = PyResult(std::move(*item.result), std::move(item.scenario),
                             command_ + " --batch-run " + std::to_string(item.run));
      d["error"] = py::none();
    } else {
      d["result"] = py::none();
      d["error"] = item.error;
    }
    return d;
  }

 private:
  void work() {
    for (std::int64_t i = next_run_++; i < runs_ && !stop_; i = next_run_++) {
      Item item;
      item.run = i;
      item.seed = sim::runSeed(source_->base().monte_carlo.seed, i);
      try {
        sim::MonteCarloRun run = source_->run(i);
        item.sampled = run.sampled;
        // A batch dropped (its iteration interrupted, say) stops its flights at once.
        item.result = sim::fly(run.scenario, source_->worldModelOf(run), [this](double) {
          if (stop_) throw Stopped();
        });
        item.scenario = std::move(run.scenario);
      } catch (const Stopped&) {
        return;
      } catch (const std::exception& e) {
        item.error = e.what();
      }
      std::lock_guard<std::mutex> lock(mutex_);
      done_.push_back(std::move(item));
      ready_.notify_all();
    }
  }

  struct Stopped {};

  std::shared_ptr<const sim::MonteCarloSource> source_;
  std::string command_;
  std::int64_t runs_;
  std::atomic<std::int64_t> next_run_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Item> done_;
  std::int64_t delivered_ = 0;
  std::vector<std::thread> workers_;
};

// reset()'s options: {"batch_run": k} flies run k of the batch, {"sample": False} the scenario
// as loaded (uavsim.run's flight), {"set": {key: value}} --set values on top; otherwise a draw
// from the batch's distribution with run seed `seed`.
EpisodeChoice choiceOf(const py::object& options, std::uint64_t seed) {
  EpisodeChoice c;
  c.seed = seed;
  if (options.is_none()) return c;
  if (!py::isinstance<py::dict>(options)) {
    throw py::type_error("options must be a dict or None, got " +
                         std::string(py::str(options.get_type())));
  }
  const py::dict o = options.cast<py::dict>();
  for (const auto& [key, value] : o) {
    const std::string k = py::str(key);
    if (k != "batch_run" && k != "sample" && k != "set") {
      throw py::value_error("unknown reset option '" + k +
                            "': the options are batch_run, sample and set");
    }
  }
  if (o.contains("set") && !o["set"].is_none()) {
    if (!py::isinstance<py::dict>(o["set"])) {
      throw py::type_error("options[\"set\"] must be a dict of --set values");
    }
    c.extra = setsOf(o["set"].cast<py::dict>());
  }
  const bool sample = !o.contains("sample") || o["sample"].cast<bool>();
  if (o.contains("batch_run") && !o["batch_run"].is_none()) {
    if (!sample) throw py::value_error("options batch_run and sample=False exclude each other");
    if (!py::isinstance<py::int_>(o["batch_run"]) || py::isinstance<py::bool_>(o["batch_run"])) {
      throw py::type_error("options[\"batch_run\"] must be an int (a run index of the batch)");
    }
    c.kind = EpisodeChoice::Kind::kBatchRun;
    c.run = o["batch_run"].cast<std::int64_t>();
  } else if (!sample) {
    c.kind = EpisodeChoice::Kind::kAsLoaded;
  }
  return c;
}

py::dict resetInfo(const sim::MonteCarloSource& source, const sim::MonteCarloRun& run) {
  py::dict i;
  // A numpy.uint64: gymnasium's vector environments gather an int into an int64 array, which
  // half of the seeds overflow.
  i["seed"] = py::module_::import("numpy").attr("uint64")(run.seed);
  i["batch_run"] = run.index >= 0 ? py::cast(run.index) : py::none();
  i["sampled"] = sampledDict(source.base().monte_carlo, run.sampled);
  return i;
}

std::uint64_t seedOf(const py::handle& seed) {
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed)) {
    throw py::type_error("seed must be an int or None, got " +
                         std::string(py::str(seed.get_type())));
  }
  // Any Python int, as numpy does: its value modulo 2^64.
  return py::reinterpret_steal<py::object>(
             PyNumber_And(seed.ptr(), py::int_(std::numeric_limits<std::uint64_t>::max()).ptr()))
      .cast<std::uint64_t>();
}

// One caller at a time: an Env, a gymnasium environment's core or a vector environment's is
// stepped by one thread at a time. A second thread calling it while the first is inside (its
// work runs with the GIL released) raises RuntimeError rather than corrupt it.
class ExclusiveUse {
 public:
  ExclusiveUse() = default;
  ExclusiveUse(ExclusiveUse&&) noexcept {}  // a moved-to object is not in use
  ExclusiveUse& operator=(ExclusiveUse&&) = delete;

  class Guard {
   public:
    explicit Guard(std::atomic<bool>& busy) : busy_(busy) {}
    ~Guard() { busy_.store(false); }
    Guard(const Guard&) = delete;
    Guard& operator=(const Guard&) = delete;

   private:
    std::atomic<bool>& busy_;
  };

  // Throws std::runtime_error (RuntimeError) when another thread is inside.
  [[nodiscard]] Guard enter(const char* what) const {
    if (busy_.exchange(true)) {
      throw std::runtime_error(std::string(what) +
                               " is in use by another thread: call one environment from one "
                               "thread at a time (give each thread its own)");
    }
    return Guard(busy_);
  }

 private:
  mutable std::atomic<bool> busy_{false};
};

// A flight stepped from Python, one control period per step(): the physics is exactly the
// one `uavsim run` flies (the same Flight object). Actions (action=...):
//   "reference"      None: the planned reference, the reactive layer and the cascade
//   "position"       [x, y, z, yaw] (m, rad): a setpoint for the built-in cascade
//   "rates"          [collective_N, p, q, r] (N, rad/s): through the rate loop and mixer
//   "rotor_thrusts"  [T1, T2, T3, T4] (N): straight to the motors
// Observation (observation=...): "truth" or "estimate": p_W (3), v_W (3), q_WB as (w, x, y, z)
// (4), omega_B (3). Reward: minus the tracking error against the planned reference (m).
class PyEnv {
 public:
  PyEnv(const PyScenario& s, std::string action, std::string observation)
      : base_(s), action_(std::move(action)), observation_(std::move(observation)) {
    if (action_ == "reference") {
      kind_ = sim::ExternalCommand::Kind::kNone;
    } else if (action_ == "position") {
      kind_ = sim::ExternalCommand::Kind::kPosition;
    } else if (action_ == "rates") {
      kind_ = sim::ExternalCommand::Kind::kRates;
    } else if (action_ == "rotor_thrusts") {
      kind_ = sim::ExternalCommand::Kind::kRotorThrusts;
    } else {
      throw py::value_error("action must be reference, position, rates or rotor_thrusts, got '" +
                            action_ + "'");
    }
    if (observation_ != "truth" && observation_ != "estimate") {
      throw py::value_error("observation must be truth or estimate, got '" + observation_ + "'");
    }
    truth_ = observation_ == "truth";
  }

  py::tuple reset(const py::object& seed, const py::object& options) {
    const ExclusiveUse::Guard in_use = use_.enter("Env");
    if (!seed.is_none()) seeds_.seed(seedOf(seed));
    const EpisodeChoice choice = choiceOf(options, seeds_.next());
    const std::shared_ptr<const sim::MonteCarloSource> source = base_.source();
    flight_.reset();
    sim::MonteCarloRun run;
    {
      GilRelease release;
      run = python::episodeRun(*source, choice);
      flight_ = std::make_unique<python::SteppedFlight>(std::move(run.scenario),
                                                        python::episodeWorld(*source, choice, run));
    }
    py::dict i = info();
    for (const auto& [key, value] : resetInfo(*source, run)) i[key] = value;
    return py::make_tuple(observe(), i);
  }

  // The module binds it as a plain CPython method (envStep): a step is its hot path.
  py::tuple step(const py::handle& action) {
    const ExclusiveUse::Guard in_use = use_.enter("Env");
    if (!flight_) throw py::value_error("call reset() before step()");
    if (flight_->ended()) {
      throw std::logic_error("the episode has ended (terminated or truncated): call reset()");
    }
    const sim::ExternalCommand c = command(action);
    {
      GilRelease release;
      flight_->step(c);
    }
    const sim::FlightData& d = flight_->data();
    const double reward = -(d.x.p_W - d.ref.p_W).norm();
    bool terminated = false, truncated = false;
    if (flight_->ended()) {
      truncated = flight_->finalResult().failure == sim::Failure::kTimeout;
      terminated = !truncated;
    }
    return py::make_tuple(observe(), reward, terminated, truncated, info());
  }

  // The flight so far (its whole result once ended).
  PyResult result() const {
    const ExclusiveUse::Guard in_use = use_.enter("Env");
    if (!flight_) throw py::value_error("call reset() first");
    const sim::Scenario& s = flight_->scenario();
    return PyResult(flight_->result(), s,
                    base_.command() + " --seed " + std::to_string(s.sim.seed));
  }

  const PyScenario& scenario() const { return base_; }
  const std::string& action() const { return action_; }
  const std::string& observation() const { return observation_; }

 private:
  sim::ExternalCommand command(const py::handle& action) const {
    sim::ExternalCommand c;
    if (kind_ == sim::ExternalCommand::Kind::kNone) {
      if (!action.is_none()) throw py::value_error("action 'reference' takes None");
      return c;
    }
    std::array<double, 4> a{};
    const auto refuse = [&] {
      static const char* const kTakes[] = {
          "[x, y, z, yaw] (m, rad)", "[collective_N, p, q, r] (N, rad/s)", "[T1, T2, T3, T4] (N)"};
      const int which = kind_ == sim::ExternalCommand::Kind::kPosition ? 0
                        : kind_ == sim::ExternalCommand::Kind::kRates  ? 1
                                                                       : 2;
      return py::value_error("action '" + action_ + "' takes 4 finite numbers " + kTakes[which] +
                             ", got " + std::string(py::repr(action)));
    };
    if (const double* exact =
            python::exactArray<double>(action.ptr(), py::detail::npy_api::NPY_DOUBLE_, 4)) {
      std::copy(exact, exact + 4, a.begin());
    } else {
      if (action.is_none() || py::isinstance<py::str>(action)) throw refuse();
      std::vector<double> v;
      try {
        v = action.cast<std::vector<double>>();
      } catch (const py::cast_error&) {
        throw refuse();
      }
      if (v.size() != 4) throw refuse();
      std::copy(v.begin(), v.end(), a.begin());
    }
    if (!std::all_of(a.begin(), a.end(), [](double x) { return std::isfinite(x); })) {
      throw refuse();
    }
    c.kind = kind_;
    if (kind_ == sim::ExternalCommand::Kind::kPosition) {
      c.target.p_W = Eigen::Vector3d(a[0], a[1], a[2]);
      c.target.yaw_rad = a[3];
    } else if (kind_ == sim::ExternalCommand::Kind::kRates) {
      c.collective_N = a[0];
      c.omega_B_radps = Eigen::Vector3d(a[1], a[2], a[3]);
    } else {
      c.rotor_thrust_N = Eigen::Vector4d(a[0], a[1], a[2], a[3]);
    }
    return c;
  }

  py::array observe() const {
    const sim::FlightData& d = flight_->data();
    const Eigen::Vector3d p = truth_ ? d.x.p_W : d.estimate.p_W;
    const Eigen::Vector3d v = truth_ ? d.x.v_W : d.estimate.v_W;
    const Eigen::Quaterniond q = truth_ ? d.x.q_WB : d.estimate.q_WB;
    const Eigen::Vector3d w = truth_ ? d.x.omega_B : d.estimate.omega_B;
    double* o = nullptr;
    py::array obs = python::newArray(py::detail::npy_api::NPY_DOUBLE_, 13, 0, &o);
    const double values[] = {p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), q.w(),
                             q.x(), q.y(), q.z(), w.x(), w.y(), w.z()};
    std::copy(std::begin(values), std::end(values), o);
    return obs;
  }

  // O(1) until the end: the flight ends at its first failure, so before then there is none, no
  // collision and no success; the final result is built once.
  py::dict info() const {
    const InfoKeys& k = infoKeys();
    const sim::FlightData& d = flight_->data();
    py::dict i;
    setItem(i, k.t, py::float_(flight_->time_s()));
    setItem(i, k.clearance_m, d.clearance_m ? py::object(py::float_(*d.clearance_m)) : py::none());
    py::list collisions;
    bool success = false;
    py::object failure = py::none();
    if (flight_->ended()) {
      const sim::FlightResult& r = flight_->finalResult();
      for (const sim::CollisionEvent& e : r.collisions) {
        collisions.append(py::dict(py::arg("object") = e.object, py::arg("time_s") = e.time_s,
                                   py::arg("depth_m") = e.depth_m));
      }
      success = r.success;
      if (r.failure != sim::Failure::kNone) failure = py::str(sim::failureName(r.failure));
    }
    setItem(i, k.collisions, collisions);
    setItem(i, k.reference, xyz(d.ref.p_W));
    setItem(i, k.failure, failure);
    setItem(i, k.success, py::bool_(success));
    return i;
  }

  PyScenario base_;
  std::string action_;
  std::string observation_;
  sim::ExternalCommand::Kind kind_ = sim::ExternalCommand::Kind::kNone;  // of action_
  bool truth_ = true;                                                    // observation_
  python::SeedStream seeds_;
  std::unique_ptr<python::SteppedFlight> flight_;
  ExclusiveUse use_;
};

python::GymEpisode::Options gymOptions(const std::string& task, const std::string& action,
                                       const std::string& observation, double position_step_m,
                                       int action_repeat) {
  python::GymEpisode::Options o;
  if (task == "goto") {
    o.task = python::GymTask::kGoto;
  } else if (task == "hover") {
    o.task = python::GymTask::kHover;
  } else if (task == "landing") {
    o.task = python::GymTask::kLanding;
  } else if (task == "avoid") {
    o.task = python::GymTask::kAvoid;
  } else {
    throw py::value_error("task must be goto, hover, landing or avoid, got '" + task + "'");
  }
  if (action == "position") {
    o.action = python::GymAction::kPosition;
  } else if (action == "rates") {
    o.action = python::GymAction::kRates;
  } else if (action == "rotor_thrusts") {
    o.action = python::GymAction::kRotorThrusts;
  } else {
    throw py::value_error("action must be position, rates or rotor_thrusts, got '" + action + "'");
  }
  if (observation != "truth" && observation != "estimate") {
    throw py::value_error("observation must be truth or estimate, got '" + observation + "'");
  }
  o.estimate = observation == "estimate";
  if (!(position_step_m > 0.0) || !std::isfinite(position_step_m)) {
    throw py::value_error("position_step_m must be a positive number of metres");
  }
  o.position_step_m = position_step_m;
  if (action_repeat < 1) throw py::value_error("action_repeat must be 1 or more");
  o.action_repeat = action_repeat;
  return o;
}

py::dict stepInfo(const python::GymEpisode& e) {
  const InfoKeys& k = infoKeys();
  py::dict i;
  setItem(i, k.t, py::float_(e.flight().time_s()));
  setItem(i, k.success, py::bool_(e.success()));
  const char* f = e.failure();
  setItem(i, k.failure, f ? py::object(py::str(f)) : py::object(py::none()));
  return i;
}

// What a top view of a world is drawn from: per pixel, the height of the first surface a ray
// straight down meets and what it belongs to (an object's index, or -2 ground, -3 line, -4 pad,
// -1 nothing), north up, over the world's bounds in x and y.
py::dict topView(const sim::World& world, int width_px, int height_px) {
  if (width_px < 1 || height_px < 1 || width_px > 4096 || height_px > 4096) {
    throw py::value_error("a top view is 1 to 4096 pixels a side");
  }
  py::array_t<float> height({height_px, width_px});
  py::array_t<int> tag({height_px, width_px});
  float* h = height.mutable_data();
  int* t = tag.mutable_data();
  {
    GilRelease release;
    sim::RangeSensorParams axis_only;  // conductors seen by the ray's axis (drawn as lines)
    axis_only.beam_divergence_rad = 0.0;
    const sim::RayCaster caster = sim::worldCaster(world, axis_only);
    const sim::Bounds& b = world.bounds;
    const double top_z = b.max_W.z() + 1.0;
    const double length_m = top_z - b.min_W.z() + 2.0;
    const Eigen::Vector3d down(0.0, 0.0, -1.0);
    for (int r = 0; r < height_px; ++r) {
      for (int c = 0; c < width_px; ++c) {
        const double x = b.min_W.x() + (c + 0.5) * (b.max_W.x() - b.min_W.x()) / width_px;
        const double y = b.max_W.y() - (r + 0.5) * (b.max_W.y() - b.min_W.y()) / height_px;
        const sim::RayHit hit = caster.cast(Eigen::Vector3d(x, y, top_z), down, length_m);
        const std::size_t i = static_cast<std::size_t>(r) * width_px + c;
        const bool found = std::isfinite(hit.range_m);
        h[i] = found ? static_cast<float>(top_z - hit.range_m)
                     : std::numeric_limits<float>::quiet_NaN();
        t[i] = found ? hit.tag : -1;
      }
    }
  }
  py::list classes, lines;
  for (const sim::WorldObject& o : world.objects)
    classes.append(sim::objectClassName(o.object_class));
  for (const sim::PowerLine& l : world.power_lines) {
    for (const std::vector<Eigen::Vector3d>& conductor : l.conductor_points_W) {
      py::list points;
      for (const Eigen::Vector3d& p : conductor) points.append(xyz(p));
      lines.append(points);
    }
  }
  py::list pads;  // flush with the ground a ray may meet either: drawn from their geometry
  for (const sim::LandingPad& p : world.landing_pads) {
    pads.append(py::make_tuple(p.position_W.x(), p.position_W.y(), p.size_m.x(), p.size_m.y()));
  }
  py::dict d;
  d["height"] = height;
  d["tag"] = tag;
  d["classes"] = classes;
  d["lines"] = lines;
  d["pads"] = pads;
  d["bounds"] = py::make_tuple(xyz(world.bounds.min_W), xyz(world.bounds.max_W));
  return d;
}

// Actions as a float array of `shape` (numpy's conversion), or ValueError saying what an
// action is and what was given (pybind11's own cast error named no argument).
py::array_t<float, py::array::c_style | py::array::forcecast> actionArray(
    const py::handle& action, const std::vector<py::ssize_t>& shape, const std::string& what) {
  using Array = py::array_t<float, py::array::c_style | py::array::forcecast>;
  Array a;
  if (!action.is_none() && !py::isinstance<py::str>(action) && !py::isinstance<py::bytes>(action)) {
    a = Array::ensure(action);  // a null array, the error cleared, when numpy cannot convert it
  }
  std::string got;
  if (a) {
    bool same = static_cast<std::size_t>(a.ndim()) == shape.size();
    for (std::size_t i = 0; same && i < shape.size(); ++i) same = a.shape(i) == shape[i];
    if (same) return a;
    got = "an array of shape " + std::string(py::str(a.attr("shape")));
  } else {
    std::string r = py::repr(action);
    if (r.size() > 200) r = r.substr(0, 200) + "...";
    got = r + " (" + std::string(py::str(action.get_type().attr("__name__"))) + ")";
  }
  throw py::value_error(what + ", got " + got);
}

// The C++ side of one uavsim.gym environment: a GymEpisode on the scenario's batch
// distribution. The Python class owns the randomness (np_random) and hands the episode seed.
class PyGymCore {
 public:
  PyGymCore(const PyScenario& s, const std::string& task, const std::string& action,
            const std::string& observation, double position_step_m, int action_repeat)
      : base_(s),
        source_(s.source()),
        episode_(gymOptions(task, action, observation, position_step_m, action_repeat),
                 source_->base()) {}

  py::tuple reset(std::uint64_t episode_seed, const py::object& options) {
    const ExclusiveUse::Guard in_use = use_.enter("This environment");
    const EpisodeChoice choice = choiceOf(options, episode_seed);
    sim::MonteCarloRun run;
    {
      GilRelease release;
      run = python::episodeRun(*source_, choice);
      episode_.reset(std::move(run.scenario), python::episodeWorld(*source_, choice, run));
    }
    py::dict i = stepInfo(episode_);
    for (const auto& [key, value] : resetInfo(*source_, run)) i[key] = value;
    return py::make_tuple(observe(), i);
  }

  // The module binds it as a plain CPython method (gymStep): a step is its hot path.
  py::tuple step(const py::handle& action_in) {
    const ExclusiveUse::Guard in_use = use_.enter("This environment");
    // A policy's float32 array as it is; anything else through numpy's conversion.
    const float* action =
        python::exactArray<float>(action_in.ptr(), py::detail::npy_api::NPY_FLOAT_, 4);
    std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>> converted;
    if (action == nullptr) {
      converted = actionArray(action_in, {4}, "an action is 4 numbers in [-1, 1]");
      action = converted->data();
    }
    {
      GilRelease release;
      episode_.step(action);
    }
    return py::make_tuple(observe(), episode_.reward(), episode_.terminated(), episode_.truncated(),
                          stepInfo(episode_));
  }

  py::array observe() const {
    float* o = nullptr;
    py::array obs = python::newArray(py::detail::npy_api::NPY_FLOAT_,
                                     static_cast<py::ssize_t>(episode_.layout().size()), 0, &o);
    episode_.observe(o);
    return obs;
  }

  const python::GymEpisode& episode() const { return episode_; }
  python::GymEpisode& episode() { return episode_; }
  const PyScenario& scenario() const { return base_; }
  const python::SteppedFlight& flight() const {
    if (!episode_.started()) throw py::value_error("call reset() first");
    return episode_.flight();
  }
  PyResult result() const {
    const ExclusiveUse::Guard in_use = use_.enter("This environment");
    const sim::Scenario& s = flight().scenario();
    return PyResult(flight().result(), s,
                    base_.command() + " --seed " + std::to_string(s.sim.seed));
  }
  // For what reads the episode between steps (the renderer's state and top view).
  const ExclusiveUse& use() const { return use_; }

 private:
  PyScenario base_;
  std::shared_ptr<const sim::MonteCarloSource> source_;
  python::GymEpisode episode_;
  ExclusiveUse use_;
};

// N gymnasium episodes stepped at once on a thread pool, the GIL released: the core of
// uavsim.gym's vector environments. A finished episode is reset at the next step (gymnasium's
// next-step autoreset), with a seed drawn for it by draw_seed(rngs[i]) (the environment's
// random generators, handed to reset()). Per-environment infos become the vector's by
// merge_infos(list, num_envs). copy false: reset and step return one observation array,
// written in place at every step (gymnasium's SyncVectorEnv(copy=False)); true: a new one each.
class PyVectorCore {
 public:
  PyVectorCore(const PyScenario& s, int num_envs, const std::string& task,
               const std::string& action, const std::string& observation, double position_step_m,
               int action_repeat, int threads, py::object draw_seed, py::object merge_infos,
               bool copy)
      : base_(s),
        source_(s.source()),
        draw_seed_(std::move(draw_seed)),
        merge_infos_(std::move(merge_infos)),
        copy_(copy),
        reward_ring_(py::detail::npy_api::NPY_DOUBLE_, num_envs, 0),
        terminated_ring_(py::detail::npy_api::NPY_BOOL_, num_envs, 0),
        truncated_ring_(py::detail::npy_api::NPY_BOOL_, num_envs, 0) {
    if (num_envs < 1 || num_envs > 4096) throw py::value_error("num_envs must be 1 to 4096");
    if (threads < 0) throw py::value_error("threads must be 0 (one per core) or more");
    const python::GymEpisode::Options o =
        gymOptions(task, action, observation, position_step_m, action_repeat);
    for (int i = 0; i < num_envs; ++i) {
      episodes_.push_back(std::make_unique<python::GymEpisode>(o, source_->base()));
    }
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    pool_ = std::make_unique<python::ThreadPool>(std::min(num_envs, threads > 0 ? threads : cores));
    const std::size_t n = static_cast<std::size_t>(num_envs);
    extra_.resize(n);
    slots_.resize(n);
    obs_stride_ = (static_cast<std::size_t>(width()) + kLineFloats - 1) / kLineFloats * kLineFloats;
    obs_.assign(n * obs_stride_ + kLineFloats, 0.0f);
    const std::size_t misaligned = reinterpret_cast<std::uintptr_t>(obs_.data()) % 64;
    obs_base_ = obs_.data() + (misaligned == 0 ? 0 : (64 - misaligned) / sizeof(float));
    obs_ring_.emplace(py::detail::npy_api::NPY_FLOAT_, static_cast<py::ssize_t>(n), width());
    if (!copy_) {
      shared_obs_ = python::newArray(py::detail::npy_api::NPY_FLOAT_, static_cast<py::ssize_t>(n),
                                     width(), &shared_obs_data_);
      std::fill_n(shared_obs_data_, n * static_cast<std::size_t>(width()), 0.0f);
    }
  }

  std::size_t size() const { return episodes_.size(); }
  const python::GymEpisode& episode(std::size_t i) const { return *episodes_.at(i); }

  // seeds: one episode seed per environment; options: None or a list of one options dict (or
  // None) per environment; rngs: one generator per environment for its autoresets' seeds.
  py::tuple reset(
      const py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>& seeds,
      const py::list& options, const py::list& rngs) {
    const ExclusiveUse::Guard in_use = use_.enter("This vector environment");
    const std::size_t n = size();
    if (seeds.ndim() != 1 || static_cast<std::size_t>(seeds.shape(0)) != n || options.size() != n ||
        rngs.size() != n) {
      throw py::value_error("reset takes one seed, options entry and generator per environment");
    }
    std::vector<EpisodeChoice> choices;
    for (std::size_t i = 0; i < n; ++i) {
      choices.push_back(choiceOf(options[i], seeds.at(i)));
      extra_[i] = choices.back().extra;  // kept for its autoresets
    }
    std::vector<sim::MonteCarloRun> runs(n);
    {
      GilRelease release;
      // Each flight built on the thread that steps it (its chunk's).
      pool_->run(
          n,
          [&](std::size_t i) {
            runs[i] = python::episodeRun(*source_, choices[i]);
            episodes_[i]->reset(std::move(runs[i].scenario),
                                python::episodeWorld(*source_, choices[i], runs[i]));
            slots_[i].ended = 0;
          },
          python::ThreadPool::Placement::kOwners);
    }
    rngs_ = rngs;
    py::list infos;
    for (std::size_t i = 0; i < n; ++i) infos.append(resetInfo(*source_, runs[i]));
    if (copy_) return py::make_tuple(observations(), infos);
    for (std::size_t i = 0; i < n; ++i) {
      episodes_[i]->observe(shared_obs_data_ + static_cast<std::size_t>(width()) * i);
    }
    return py::make_tuple(shared_obs_, infos);
  }

  // actions (N, 4). The environments whose episode ended at the last step are reset instead of
  // stepped (next-step autoreset). Returns (obs, rewards, terminated, truncated, infos): infos
  // empty unless an episode ended or began at this step, then merge_infos' of one dict (or
  // None) per environment. The module binds it as a plain CPython method (vectorStep).
  py::tuple step(const py::handle& actions_in) {
    const ExclusiveUse::Guard in_use = use_.enter("This vector environment");
    const std::size_t n = size();
    const py::ssize_t rows = static_cast<py::ssize_t>(n);
    const float* a =
        python::exactArray<float>(actions_in.ptr(), py::detail::npy_api::NPY_FLOAT_, rows, 4);
    std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>> converted;
    if (a == nullptr) {
      converted =
          actionArray(actions_in, {rows, 4},
                      "actions are " + std::to_string(n) + " x 4 numbers in [-1, 1] (num_envs, 4)");
      a = converted->data();
    }
    const bool resets =
        std::any_of(slots_.begin(), slots_.end(), [](const Slot& o) { return o.ended != 0; });
    began_.assign(resets ? n : 0, std::nullopt);
    if (resets) {
      if (rngs_.size() != n) throw std::logic_error("call reset() before step()");
      for (std::size_t i = 0; i < n; ++i) {
        if (slots_[i].ended) slots_[i].seed = draw_seed_(rngs_[i]).cast<std::uint64_t>();
      }
    }
    const std::size_t k = static_cast<std::size_t>(width());
    job_.episodes = episodes_.data();
    job_.slots = slots_.data();
    job_.extra = extra_.data();
    job_.source = source_.get();
    job_.began = resets ? began_.data() : nullptr;
    job_.actions = a;
    // copy false: straight into the one array (its rows not on lines of their own)
    job_.obs = copy_ ? obs_base_ : shared_obs_data_;
    job_.obs_stride = copy_ ? obs_stride_ : k;
    // The other threads step while this one makes the outputs and their tuple (numpy needs
    // the GIL): with the flights shared evenly, all this thread does is on the step's path.
    pool_->start(n, job_);
    float* obs_out = nullptr;
    double* reward_out = nullptr;
    bool* terminated_out = nullptr;
    bool* truncated_out = nullptr;
    py::tuple out;
    try {
      out = py::reinterpret_steal<py::tuple>(PyTuple_New(5));  // infos set once known
      if (!out) throw py::error_already_set();
      const auto put = [&](Py_ssize_t i, py::object a) {
        PyTuple_SET_ITEM(out.ptr(), i, a.release().ptr());
      };
      put(0, copy_ ? obs_ring_->next(&obs_out) : shared_obs_);
      put(1, reward_ring_.next(&reward_out));
      put(2, terminated_ring_.next(&terminated_out));
      put(3, truncated_ring_.next(&truncated_out));
    } catch (...) {
      try {  // the job refers to this frame: it ends first
        GilRelease release;
        pool_->finish();
      } catch (...) {
      }
      throw;
    }
    {
      GilRelease release;
      pool_->finish();
    }
    bool any_ended = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (copy_) {
        const float* o = obs_base_ + obs_stride_ * i;
        std::copy(o, o + k, obs_out + k * i);
      }
      const Slot& slot = slots_[i];
      reward_out[i] = slot.reward;
      terminated_out[i] = slot.terminated != 0;
      truncated_out[i] = slot.truncated != 0;
      any_ended = any_ended || slot.ended != 0;
    }
    py::object infos;
    if (resets || any_ended) {
      py::list list;
      for (std::size_t i = 0; i < n; ++i) {
        if (resets && began_[i]) {
          py::dict d = stepInfo(*episodes_[i]);
          for (const auto& [key, value] : resetInfo(*source_, *began_[i])) d[key] = value;
          list.append(d);
        } else if (slots_[i].ended) {
          list.append(stepInfo(*episodes_[i]));
        } else {
          list.append(py::none());
        }
      }
      infos = merge_infos_(list, n);
    } else {
      infos = py::reinterpret_steal<py::object>(PyDict_New());
      if (!infos) throw py::error_already_set();
    }
    PyTuple_SET_ITEM(out.ptr(), 4, infos.release().ptr());
    return out;
  }

  py::array_t<float> observations() const {
    py::array_t<float> obs({static_cast<py::ssize_t>(size()), width()});
    for (std::size_t i = 0; i < size(); ++i) {
      episodes_[i]->observe(obs.mutable_data() + static_cast<std::size_t>(width()) * i);
    }
    return obs;
  }

  int threads() const { return pool_->threads(); }
  double helpedShare() const { return pool_->helpedShare(); }
  // The output arrays the steps made (the rest were handed out again).
  std::size_t arraysMade() const {
    return obs_ring_->made() + reward_ring_.made() + terminated_ring_.made() +
           truncated_ring_.made();
  }
  const PyScenario& scenario() const { return base_; }

 private:
  py::ssize_t width() const { return static_cast<py::ssize_t>(episodes_.front()->layout().size()); }

  PyScenario base_;
  std::shared_ptr<const sim::MonteCarloSource> source_;
  py::object draw_seed_;
  py::object merge_infos_;
  bool copy_ = true;
  py::object shared_obs_;  // copy false: the one observation array, and its data
  float* shared_obs_data_ = nullptr;
  // A step's new arrays (copy true: a new observation array each step, as gymnasium's).
  std::optional<python::ArrayRing> obs_ring_;
  python::ArrayRing reward_ring_;
  python::ArrayRing terminated_ring_;
  python::ArrayRing truncated_ring_;
  py::list rngs_;
  std::vector<std::unique_ptr<python::GymEpisode>> episodes_;
  std::vector<std::vector<sim::Override>> extra_;
  // A step's outputs, written by the threads (per environment, each on cache lines of its
  // own: two threads writing one line pass it back and forth), copied to numpy's arrays.
  struct alignas(64) Slot {
    double reward = 0.0;
    std::uint64_t seed = 0;  // of its autoreset
    char terminated = 0;
    char truncated = 0;
    char ended = 0;  // its episode ended, to be reset at the next step
  };
  static constexpr std::size_t kLineFloats = 64 / sizeof(float);
  std::vector<Slot> slots_;
  std::vector<float> obs_;     // the observations, from obs_base_ (64-byte aligned) on
  float* obs_base_ = nullptr;  // environment i's at obs_base_ + obs_stride_ * i
  std::size_t obs_stride_ = 0;
  std::vector<std::optional<sim::MonteCarloRun>> began_;  // a step's autoresets' runs
  // What the threads read during a step, on cache lines of its own: a job on this thread's
  // stack shared lines with what it writes meanwhile, and each read of one cost a transfer.
  struct alignas(64) StepJob {
    const std::unique_ptr<python::GymEpisode>* episodes = nullptr;
    Slot* slots = nullptr;
    const std::vector<sim::Override>* extra = nullptr;
    const sim::MonteCarloSource* source = nullptr;
    std::optional<sim::MonteCarloRun>* began = nullptr;  // null: no autoreset this step
    const float* actions = nullptr;
    float* obs = nullptr;
    std::size_t obs_stride = 0;

    void operator()(std::size_t i) const {
      python::GymEpisode& e = *episodes[i];
      Slot& out = slots[i];
      if (out.ended) {
        EpisodeChoice c;
        c.seed = out.seed;
        c.extra = extra[i];
        began[i] = python::episodeRun(*source, c);
        e.reset(std::move(began[i]->scenario), python::episodeWorld(*source, c, *began[i]));
        out.reward = 0.0;
      } else {
        e.step(actions + 4 * i);
        out.reward = e.reward();
      }
      e.observe(obs + obs_stride * i);
      out.terminated = e.terminated();
      out.truncated = e.truncated();
      out.ended = e.ended();
    }
  };
  StepJob job_;
  std::unique_ptr<python::ThreadPool> pool_;
  ExclusiveUse use_;

 public:
  const ExclusiveUse& use() const { return use_; }
};

py::dict layoutDict(const python::GymEpisode& e) {
  const python::ObservationLayout& l = e.layout();
  py::dict d;
  d["names"] = l.names;
  d["scale"] = doubles(l.scale);
  d["low"] = doubles(l.low);
  d["high"] = doubles(l.high);
  return d;
}

py::dict actionDict(const python::GymEpisode& e) {
  const python::ActionScale& a = e.scale();
  py::dict d;
  d["names"] = std::vector<std::string>(a.names.begin(), a.names.end());
  d["low"] = doubles(a.low);
  d["high"] = doubles(a.high);
  return d;
}

// The state of an episode's vehicle for drawing: true position, yaw, and the episode's plan.
py::dict vehicleState(const python::SteppedFlight& f) {
  const sim::FlightData& d = f.data();
  py::dict v;
  v["p"] = xyz(d.x.p_W);
  v["yaw"] = sim::yawOf(d.x.q_WB);
  v["t"] = f.time_s();
  return v;
}

py::dict episodeGeometry(const python::SteppedFlight& f) {
  const sim::Scenario& s = f.scenario();
  py::dict g;
  g["start"] = xyz(s.mission.start_W);
  g["goal"] = xyz(sim::missionGoal(s));
  py::list path;
  for (const Eigen::Vector3d& p : f.plan().path_W) path.append(xyz(p));
  g["path"] = path;
  g["radius_m"] = s.vehicle.collision_radius_m;
  return g;
}

// Env.step, _GymCore.step and _VectorCore.step as plain CPython methods (fast_call.h: a step's C++
// costs about what pybind11's dispatcher would add).
PyObject* envStep(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  return python::translated([&] {
    PyObject* action = python::oneArgument("step", "action", args, nargs, kwnames);
    return python::selfOf<PyEnv>(self).step(action ? action : Py_None);
  });
}

PyObject* gymStep(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  return python::translated([&] {
    PyObject* action = python::oneArgument("step", "action", args, nargs, kwnames);
    if (action == nullptr) throw py::type_error("step() needs its action");
    return python::selfOf<PyGymCore>(self).step(action);
  });
}

PyObject* vectorStep(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  return python::translated([&] {
    PyObject* actions = python::oneArgument("step", "actions", args, nargs, kwnames);
    if (actions == nullptr) throw py::type_error("step() needs its actions");
    return python::selfOf<PyVectorCore>(self).step(actions);
  });
}

// Through void(*)(void): CPython's documented cast of a METH_FASTCALL function.
PyMethodDef kEnvStep = {
    "step", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(envStep)),
    METH_FASTCALL | METH_KEYWORDS,
    "step($self, /, action=None)\n--\n\nOne control period; returns (observation, reward, "
    "terminated, truncated, info). Raises ValueError for an action that is not 4 finite "
    "numbers, RuntimeError after the end"};
PyMethodDef kGymStep = {
    "step", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(gymStep)),
    METH_FASTCALL | METH_KEYWORDS,
    "step($self, /, action)\n--\n\nOne step of the episode: (observation, reward, "
    "terminated, truncated, info)"};
PyMethodDef kVectorStep = {
    "step", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(vectorStep)),
    METH_FASTCALL | METH_KEYWORDS,
    "step($self, /, actions)\n--\n\nOne step of every environment: (observations, rewards, "
    "terminated, truncated, infos)"};

}  // namespace

PYBIND11_MODULE(_core, m) {
  // numpy's C API, looked up once here under the import's lock: looked up at first use, two
  // threads using it at once deadlocked (one held the GIL waiting for the other's static).
  py::module_::import("numpy");
  py::array_t<double> first_array(0);
  // The threads coming back from C++ at interpreter exit never take the GIL again (GilRelease).
  py::module_::import("atexit").attr("register")(
      py::cpp_function([] { python::onInterpreterExit(); }));
  m.doc() =
      "uavsim's C++ core (imported by the package uavsim, which re-exports it): scenarios, "
      "flights, plans, batches, Env, and the cores of uavsim.gym";
  m.attr("__version__") = uavsim::version();
  m.attr("git_commit") = uavsim::gitCommit();
  py::register_exception<sim::LoadError>(m, "LoadError", PyExc_ValueError).attr("__doc__") =
      "A scenario, --set value or option the loader refuses, located as the command line "
      "says it: FILE:LINE:COL: error: KEY: what is expected";
  py::register_exception<python::NoPathError>(m, "NoPathError", PyExc_ValueError).attr("__doc__") =
      "The planner found no path for an episode's scenario";
  uavsim::python::addTune(m);

  py::class_<PyScenario>(m, "Scenario",
                         "A scenario file with --set values, loaded and validated by the "
                         "command line's loader. Pickles as its file and --set values.")
      .def("set", &PyScenario::set, py::arg("key"), py::arg("value"),
           "Changes a scalar by its dotted path, validated like the file (LoadError otherwise; "
           "the scenario is then unchanged). The file is not read again: its text as loaded is")
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.state()->scenario.name; }, "scenario.name")
      .def_property_readonly("file", &PyScenario::path, "The scenario file, as given")
      .def_property_readonly("sets", &PyScenario::setsDict,
                             "The --set values, {key: text}, in the order given")
      .def_property_readonly(
          "world", [](const PyScenario& s) { return s.state()->scenario.world.name; }, "world.name")
      .def_property(
          "seed", [](const PyScenario& s) { return s.state()->scenario.sim.seed; },
          [](PyScenario& s, const py::int_& v) { s.set("sim.seed", v); }, "sim.seed")
      .def_property(
          "max_time_s", [](const PyScenario& s) { return s.state()->scenario.sim.max_time_s; },
          [](PyScenario& s, double v) { s.set("sim.max_time", py::float_(v)); }, "sim.max_time (s)")
      .def_property(
          "max_speed_mps",
          [](const PyScenario& s) { return s.state()->scenario.trajectory.max_speed_mps; },
          [](PyScenario& s, double v) { s.set("trajectory.max_speed", py::float_(v)); },
          "trajectory.max_speed (m/s)")
      .def_property_readonly(
          "planner",
          [](const PyScenario& s) {
            return std::string(sim::plannerInfo(s.state()->scenario.planner.type).name);
          },
          "planner.type, as the file spells it")
      .def_property_readonly(
          "mission",
          [](const PyScenario& s) { return missionName(s.state()->scenario.mission.type); },
          "mission.type: goto, inspect_line or land")
      .def_property_readonly(
          "start", [](const PyScenario& s) { return xyz(s.state()->scenario.mission.start_W); },
          "mission.start (m)")
      .def_property_readonly(
          "goal", [](const PyScenario& s) { return xyz(sim::missionGoal(s.state()->scenario)); },
          "Where the planner plans to (m): the goal, or a landing's approach point")
      .def_property_readonly(
          "bounds",
          [](const PyScenario& s) {
            const sim::Bounds b = s.state()->scenario.world.bounds;
            return py::make_tuple(xyz(b.min_W), xyz(b.max_W));
          },
          "The world's bounds, ((x, y, z) min, (x, y, z) max) in m")
      .def_property_readonly(
          "physics_hz", [](const PyScenario& s) { return s.state()->scenario.sim.physics_hz; },
          "sim.physics_hz")
      .def_property_readonly(
          "control_hz", [](const PyScenario& s) { return s.state()->scenario.sim.control_hz; },
          "sim.control_hz: one Env step is one control period")
      .def_property_readonly(
          "vehicle", [](const PyScenario& s) { return vehicleDict(s.state()->scenario); },
          "The vehicle's constants for scaling: mass_kg, gravity_mps2, hover_thrust_N, "
          "max_thrust_N (all rotors), max_rotor_thrust_N, min_rotor_thrust_N, "
          "max_rotor_speed_radps, arm_length_m, collision_radius_m, preset")
      .def_property_readonly(
          "range_sensor", [](const PyScenario& s) { return rangeSensorDict(s.state()->scenario); },
          "disturbances.sensors.range (type, beams, ranges, rate), or None")
      .def_property_readonly(
          "batch_runs", [](const PyScenario& s) { return s.state()->scenario.monte_carlo.runs; },
          "monte_carlo.runs")
      .def(py::pickle(
          [](const PyScenario& s) {
            py::list sets;
            for (const sim::Override& o : s.state()->sets)
              sets.append(py::make_tuple(o.key, o.value));
            return py::make_tuple(s.path(), sets);
          },
          [](const py::tuple& t) {
            if (t.size() != 2) throw std::runtime_error("not a pickled uavsim.Scenario");
            std::vector<sim::Override> sets;
            for (const py::handle& kv : t[1].cast<py::list>()) {
              const py::tuple pair = kv.cast<py::tuple>();
              sets.push_back({pair[0].cast<std::string>(), pair[1].cast<std::string>()});
            }
            return PyScenario(t[0].cast<std::string>(), std::move(sets));
          }))
      .def("__repr__", [](const PyScenario& s) {
        return "<uavsim.Scenario " + s.state()->scenario.name + " (" + s.command() + ")>";
      });

  py::class_<PyResult>(m, "Result", "One flight's outputs, the numbers `uavsim run` writes")
      .def_property_readonly("summary", &PyResult::summary, "dict: the keys of summary.json")
      .def_property_readonly(
          "trajectory", &PyResult::trajectory,
          "dict of numpy arrays at log_hz: trajectory.csv's columns in its order (NaN: no "
          "value), then the quaternion qw, qx, qy, qz, the body rates wx, wy, wz (rad/s) and "
          "the rotor speeds rotor_1..rotor_4 (rad/s)")
      .def_property_readonly("detail", &PyResult::detail,
                             "dict of numpy arrays: detail.csv's columns, one row per physics "
                             "step (sim.detail_log; empty without it)")
      .def_property_readonly("clearance", &PyResult::clearance,
                             "dict of columns, one row per object: clearance.csv")
      .def_property_readonly(
          "success", [](const PyResult& r) { return r.result().success; }, "summary success")
      .def_property_readonly(
          "failure",
          [](const PyResult& r) -> py::object {
            if (r.result().failure == sim::Failure::kNone) return py::none();
            return py::str(sim::failureName(r.result().failure));
          },
          "summary failure: None or the contract's name")
      .def("files", &PyResult::files, py::arg("scene") = true,
           "The files write() writes, as `uavsim run` (with --no-scene: scene=False)")
      .def("write", &PyResult::write, py::arg("out_dir"), py::arg("scene") = true,
           "Writes what `uavsim run` writes into out_dir (summary.json, trajectory.csv, "
           "clearance.csv, scene.glb, report.html, and detail.csv and map.bt when the scenario "
           "asks for them); returns their names");

  py::class_<PyBatch>(m, "Batch", "The runs of a batch, yielded as they finish")
      .def("__iter__", [](PyBatch& b) -> PyBatch& { return b; })
      .def("__next__", &PyBatch::next);

  py::class_<PyEnv>(m, "Env",
                    "A flight stepped one control period per step(), in physical units; "
                    "uavsim.gym has the gymnasium environments")
      .def(py::init<const PyScenario&, std::string, std::string>(), py::arg("scenario"),
           py::arg("action") = "reference", py::arg("observation") = "truth")
      .def("reset", &PyEnv::reset, py::kw_only(), py::arg("seed") = py::none(),
           py::arg("options") = py::none(),
           "Begins an episode; returns (observation, info). Without a seed, each reset draws a "
           "new episode from the scenario's monte_carlo distribution; seed restarts the draws. "
           "options: batch_run=k flies run k of the batch exactly, sample=False the scenario "
           "as loaded (uavsim.run's flight), set={key: value} --set values on top")
      .def("result", &PyEnv::result, "The flight so far as a Result (whole once ended)")
      .def(py::pickle(
          [](const PyEnv& e) {
            return py::make_tuple(py::cast(e.scenario()), e.action(), e.observation());
          },
          [](const py::tuple& t) {
            if (t.size() != 3) throw std::runtime_error("not a pickled uavsim.Env");
            return PyEnv(t[0].cast<const PyScenario&>(), t[1].cast<std::string>(),
                         t[2].cast<std::string>());
          }));

  py::class_<PyGymCore>(m, "_GymCore", "The C++ side of one uavsim.gym environment")
      .def(py::init<const PyScenario&, const std::string&, const std::string&, const std::string&,
                    double, int>(),
           py::arg("scenario"), py::arg("task"), py::arg("action"), py::arg("observation"),
           py::arg("position_step_m"), py::arg("action_repeat"))
      .def("reset", &PyGymCore::reset, py::arg("episode_seed"), py::arg("options"))
      .def("observe", &PyGymCore::observe)
      .def("result", &PyGymCore::result)
      .def_property_readonly("observation_layout",
                             [](const PyGymCore& c) { return layoutDict(c.episode()); })
      .def_property_readonly("action_layout",
                             [](const PyGymCore& c) { return actionDict(c.episode()); })
      .def_property_readonly("scenario", &PyGymCore::scenario)
      .def_property_readonly("episode_scenario_vehicle",
                             [](const PyGymCore& c) { return vehicleDict(c.flight().scenario()); })
      .def("vehicle_state",
           [](const PyGymCore& c) {
             const ExclusiveUse::Guard in_use = c.use().enter("This environment");
             return vehicleState(c.flight());
           })
      .def("episode_geometry",
           [](const PyGymCore& c) {
             const ExclusiveUse::Guard in_use = c.use().enter("This environment");
             return episodeGeometry(c.flight());
           })
      .def(
          "top_view",
          [](const PyGymCore& c, int width, int height) {
            const ExclusiveUse::Guard in_use = c.use().enter("This environment");
            return topView(c.flight().scenario().world, width, height);
          },
          py::arg("width"), py::arg("height"));

  python::addMethod(m.attr("Env"), &kEnvStep);
  python::addMethod(m.attr("_GymCore"), &kGymStep);

  py::class_<PyVectorCore>(m, "_VectorCore",
                           "The C++ side of a uavsim.gym vector environment: N episodes "
                           "stepped on threads with the GIL released")
      .def(py::init<const PyScenario&, int, const std::string&, const std::string&,
                    const std::string&, double, int, int, py::object, py::object, bool>(),
           py::arg("scenario"), py::arg("num_envs"), py::arg("task"), py::arg("action"),
           py::arg("observation"), py::arg("position_step_m"), py::arg("action_repeat"),
           py::arg("threads"), py::arg("draw_seed"), py::arg("merge_infos"), py::arg("copy") = true)
      .def("reset", &PyVectorCore::reset, py::arg("seeds"), py::arg("options"), py::arg("rngs"))
      .def_property_readonly("threads", &PyVectorCore::threads)
      .def_property_readonly("helped_share", &PyVectorCore::helpedShare)
      .def_property_readonly("arrays_made", &PyVectorCore::arraysMade)
      .def_property_readonly("scenario", &PyVectorCore::scenario)
      .def_property_readonly("observation_layout",
                             [](const PyVectorCore& c) { return layoutDict(c.episode(0)); })
      .def_property_readonly("action_layout",
                             [](const PyVectorCore& c) { return actionDict(c.episode(0)); })
      .def(
          "vehicle_state",
          [](const PyVectorCore& c, std::size_t i) {
            const ExclusiveUse::Guard in_use = c.use().enter("This vector environment");
            return vehicleState(c.episode(i).flight());
          },
          py::arg("index"))
      .def(
          "episode_geometry",
          [](const PyVectorCore& c, std::size_t i) {
            const ExclusiveUse::Guard in_use = c.use().enter("This vector environment");
            return episodeGeometry(c.episode(i).flight());
          },
          py::arg("index"))
      .def(
          "top_view",
          [](const PyVectorCore& c, std::size_t i, int width, int height) {
            const ExclusiveUse::Guard in_use = c.use().enter("This vector environment");
            return topView(c.episode(i).flight().scenario().world, width, height);
          },
          py::arg("index"), py::arg("width"), py::arg("height"));

  python::addMethod(m.attr("_VectorCore"), &kVectorStep);

  m.def(
      "load_scenario",
      [](const py::object& path, const py::dict& set) {
        // str, bytes or any os.PathLike (pathlib.Path), as open() takes them.
        const py::object fs = py::module_::import("os").attr("fsdecode")(
            py::module_::import("os").attr("fspath")(path));
        return PyScenario(fs.cast<std::string>(), setsOf(set));
      },
      py::arg("path"), py::arg("set") = py::dict(),
      "Loads and validates a scenario file with --set values (LoadError with the located "
      "message otherwise)");
  m.def("run", &runScenario, py::arg("scenario"), "Flies the scenario as `uavsim run` does");
  m.def("_clearance_geometries_built", &sim::ClearanceMonitor::Geometry::built,
        "The worlds' clearance geometries (FCL BVHs) built in this process so far");
  m.def(
      "plan",
      [](const PyScenario& s) {
        const std::shared_ptr<const PyScenario::State> st = s.state();
        nlohmann::ordered_json j;
        {
          GilRelease release;
          j = sim::planJson(sim::planMission(st->scenario), st->scenario.sim.seed);
        }
        return jsonToPython(j);
      },
      py::arg("scenario"), "Plans the mission: the content of plan.json");
  m.def(
      "batch",
      [](const PyScenario& s, std::int64_t runs, int jobs) {
        return std::make_unique<PyBatch>(s, runs, jobs);
      },
      py::arg("scenario"), py::arg("runs"), py::arg("jobs") = 0,
      "Flies runs 0..runs-1 of the scenario's batch on `jobs` threads, yielding each as it "
      "finishes: {run, seed, sampled, result, error} (sampled: {path: value}, floats for the "
      "uniform and normal variations)");
}
