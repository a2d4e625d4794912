#include "sim/batch/batch_runner.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "sim/batch/batch_folder.h"
#include "sim/batch/batch_manifest.h"
#include "sim/batch/monte_carlo.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/flight/flight.h"
#include "sim/mission/mission_geometry.h"
#include "sim/report/output_files.h"
#include "sim/report/scene_glb.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

// Appends whole lines to a file, each durable before the call returns.
class DurableAppender {
 public:
  explicit DurableAppender(const std::filesystem::path& file)
      : fd_(::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC)) {
    if (fd_ < 0) {
      throw std::runtime_error("cannot open '" + file.string() + "': " + std::strerror(errno));
    }
  }
  ~DurableAppender() { ::close(fd_); }
  DurableAppender(const DurableAppender&) = delete;
  DurableAppender& operator=(const DurableAppender&) = delete;

  void append(const std::string& line) {
    std::size_t written = 0;
    while (written < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0)
        throw std::runtime_error(std::string("cannot append to runs.csv: ") + std::strerror(errno));
      written += static_cast<std::size_t>(n);
    }
    ::fdatasync(fd_);
  }

 private:
  int fd_;
};

// An advisory lock on OUT/.lock for as long as the batch writes the folder, so that two
// batches on one --out do not fly the same runs. The kernel drops it when the process dies.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / ".lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw std::runtime_error("cannot open '" + file.string() + "': " + std::strerror(errno));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      if (error == EWOULDBLOCK) {
        throw LoadError("--out " + dir.string(), 0, 0,
                        "another uavsim batch is writing this folder (it holds the lock on " +
                            file.string() + "); wait for it, or give another --out");
      }
      throw std::runtime_error("cannot lock '" + file.string() + "': " + std::strerror(error));
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// The report's 3D overlay: each path thinned to a point every 2 m, at most 1000 of them
// (failures first, then by run), so 10,000 runs of a kilometre stay a few megabytes.
constexpr double kOverlaySpacing_m = 2.0;
constexpr std::size_t kOverlayMaxPaths = 1000;

std::vector<Eigen::Vector3d> overlayPath(const FlightResult& result) {
  std::vector<Eigen::Vector3d> p_W;
  for (const LogRow& row : result.log) p_W.push_back(row.p_W);
  return decimatePath(p_W, kOverlaySpacing_m);
}

std::string overlayGlb(const World& world, std::vector<BatchScenePath> paths) {
  std::sort(paths.begin(), paths.end(), [](const BatchScenePath& a, const BatchScenePath& b) {
    return a.success != b.success ? !a.success : a.run < b.run;
  });
  if (paths.size() > kOverlayMaxPaths) paths.resize(kOverlayMaxPaths);
  return batchSceneGlb(world, paths);
}

BatchVehicle batchVehicle(const std::string& value, const VehicleParams& v) {
  BatchVehicle b;
  b.value = value;
  b.preset = v.preset;
  b.mass_kg = v.mass_kg;
  b.arm_length_m = v.arm_length_m;
  b.rotor_radius_m = v.rotor_radius_m;
  b.max_rotor_thrust_N = v.max_rotor_thrust_N;
  if (v.battery) {
    b.battery_cells = v.battery->cells;
    b.battery_capacity_mah = 1000.0 * v.battery->capacity_Ah;
  }
  return b;
}

// The base's vehicle, or each a choice of vehicle.preset gives (a variation of another
// vehicle field draws per run: the base's value is listed).
std::vector<BatchVehicle> batchVehicles(const MonteCarloSource& source) {
  const Scenario& base = source.base();
  for (const Variation& v : base.monte_carlo.variations) {
    if (v.kind != Variation::Kind::kChoice || v.path != "vehicle.preset") continue;
    std::vector<BatchVehicle> vehicles;
    for (const std::string& value : v.choices) {
      vehicles.push_back(batchVehicle(value, source.scenario({{v.path, value}}).vehicle));
    }
    return vehicles;
  }
  return {batchVehicle(base.vehicle.preset, base.vehicle)};
}

}  // namespace

BatchOutcome runBatch(const BatchOptions& o,
                      const std::function<void(const BatchProgress&)>& progress) {
  namespace fs = std::filesystem;
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count) {
    throw LoadError("--shard", 0, 0, "expected K/M with 0 <= K < M, e.g. --shard 0/4");
  }
  if (o.jobs < 0) throw LoadError("--jobs", 0, 0, "expected a number of threads >= 1");
  const MonteCarloSource source(o.scenario_path, o.sets, o.load);
  const Scenario& base = source.base();
  const RunsCsvLayout layout = runsCsvLayout(base.monte_carlo);

  BatchManifest wanted;
  wanted.scenario = base.name;
  wanted.scenario_file = o.scenario_path;
  setScenarioPaths(wanted, o.scenario_path, o.out_dir);
  wanted.world = base.world.name;
  wanted.min_clearance_m = base.success.min_clearance_m;
  for (const Override& s : o.sets) wanted.sets.push_back(s.key + "=" + s.value);
  wanted.content_hash = batchContentHash(base, o.sets);
  wanted.seed = base.monte_carlo.seed;
  wanted.runs = base.monte_carlo.runs;
  wanted.shard_index = o.shard_index;
  wanted.shard_count = o.shard_count;
  wanted.columns = layout.header();
  wanted.vehicles = batchVehicles(source);

  // One kind of result per folder, one batch at a time, nothing left by a killed writer.
  requireFolderFor(o.out_dir, FolderKind::kShard, "--out");
  {
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if (!fs::is_directory(o.out_dir, ec)) {
      throw std::runtime_error("cannot create output folder '" + o.out_dir.string() + "'");
    }
  }
  const FolderLock lock(o.out_dir);
  removeStaleTemporaries(o.out_dir);

  // Resume what the folder holds, or start it.
  std::vector<RunsCsvRow> rows;
  if (fs::exists(o.out_dir / "manifest.json")) {
    BatchFolder folder = readBatchFolder(o.out_dir, layout);
    requireSameBatch(folder.manifest, wanted, o.out_dir.string(), true);
    rows = std::move(folder.rows);
  } else if (fs::exists(o.out_dir / "runs.csv")) {
    throw LoadError(o.out_dir.string(), 0, 0,
                    "holds a runs.csv but no manifest.json: give another --out");
  }
  // The runs found, and nothing else (no cut-short line), before appending.
  std::string csv = layout.header() + "\n";
  for (const RunsCsvRow& r : rows) csv += runsCsvLine(r) + "\n";
  writeFilesAtomically(o.out_dir, {{"manifest.json", wanted.toJson()}, {"runs.csv", csv}});

  std::set<std::int64_t> finished;
  for (const RunsCsvRow& r : rows) finished.insert(r.run);
  std::vector<std::int64_t> pending;
  for (std::int64_t i = o.shard_index; i < wanted.runs; i += o.shard_count) {
    if (!finished.count(i)) pending.push_back(i);
  }

  BatchOutcome outcome;
  BatchProgress& p = outcome.progress;
  p.total = wanted.shardRuns();
  p.resumed = p.done = static_cast<std::int64_t>(rows.size());
  for (const RunsCsvRow& r : rows) p.failures += !r.success;

  // The model of the scenario's world (clearance BVHs, grids, range scene, each built once),
  // shared by the runs that fly in it (MonteCarloSource::worldModelOf).
  outcome.shared_world_data = o.share_world_data && source.runsShareWorld() && !pending.empty();

  DurableAppender appender(o.out_dir / "runs.csv");
  std::mutex mutex;
  std::vector<BatchScenePath> paths;  // for the report's 3D overlay
  std::atomic<std::size_t> next{0};
  std::exception_ptr write_error;
  const auto t0 = Clock::now();
  const auto worker = [&] {
    for (std::size_t k = next++; k < pending.size(); k = next++) {
      if (o.stop && o.stop->load() != 0) return;
      const std::int64_t i = pending[k];
      RunsCsvRow row;
      try {
        MonteCarloRun run = source.run(i);
        run.scenario.sim.save_map = false;  // a batch writes no run's map.bt: none serialised
        const FlightResult result =
            fly(run.scenario, o.share_world_data ? source.worldModelOf(run) : nullptr);
        row = runsCsvRow(layout, i, run.seed, result, run.sampled);
        if (o.overlay) {
          BatchScenePath path{static_cast<int>(i), result.success, overlayPath(result)};
          std::lock_guard<std::mutex> lock(mutex);
          paths.push_back(std::move(path));
        }
      } catch (const std::exception& e) {
        std::vector<Override> sampled;
        try {
          sampled = sampleVariations(base.monte_carlo, runSeed(wanted.seed, i));
        } catch (const std::exception&) {
        }
        row = runsCsvErrorRow(layout, i, runSeed(wanted.seed, i), sampled, e.what());
      }
      const std::string line = runsCsvLine(row);
      std::lock_guard<std::mutex> lock(mutex);
      if (write_error) return;
      try {
        // What a resume reads must be what was flown.
        if (!parseRunsCsvRow(layout, line)) {
          throw std::logic_error("runs.csv row does not read back: " + line);
        }
        appender.append(line + "\n");
      } catch (...) {
        write_error = std::current_exception();
        return;
      }
      const bool success = row.success;
      rows.push_back(std::move(row));
      ++p.done;
      p.failures += !success;
      p.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
      if (progress) progress(p);
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs =
      std::min<std::size_t>(o.jobs > 0 ? static_cast<std::size_t>(o.jobs) : cores,
                            std::max<std::size_t>(1, pending.size()));
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (write_error) std::rethrow_exception(write_error);
  outcome.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  // Stopped: the rows are in runs.csv, and the same command resumes from them.
  if (o.stop && o.stop->load() != 0 && p.done < p.total) {
    outcome.stopped_by = o.stop->load();
    return outcome;
  }

  writeBatchOutputs(o.out_dir, wanted, layout, std::move(rows),
                    o.overlay ? overlayGlb(base.world, std::move(paths)) : std::string());
  return outcome;
}

}  // namespace uavsim::sim
