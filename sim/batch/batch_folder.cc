#include "sim/batch/batch_folder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/batch/batch_summary.h"
#include "sim/batch/monte_carlo.h"
#include "sim/report/batch_report_html.h"
#include "sim/report/output_files.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim {

FolderKind folderKind(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return FolderKind::kEmpty;
  if (fs::exists(dir / "manifest.json", ec)) {
    try {
      return BatchManifest::read(dir / "manifest.json").shard_count > 1 ? FolderKind::kShard
                                                                        : FolderKind::kBatch;
    } catch (const std::exception&) {
      return FolderKind::kOther;
    }
  }
  if (fs::exists(dir / "runs.csv", ec)) return FolderKind::kOther;
  if (fs::exists(dir / "trajectory.csv", ec) || fs::exists(dir / "plan.json", ec)) {
    return FolderKind::kRun;
  }
  if (fs::exists(dir / "compare.json", ec)) return FolderKind::kComparison;
  if (fs::exists(dir / "planner_bench.json", ec) || fs::exists(dir / "planner_bench.log", ec)) {
    return FolderKind::kBenchmark;
  }
  return FolderKind::kEmpty;
}

const char* folderKindName(FolderKind kind) {
  switch (kind) {
    case FolderKind::kEmpty:
      return "an empty folder";
    case FolderKind::kRun:
      return "the output of one run or plan (trajectory.csv or plan.json)";
    case FolderKind::kBatch:
      return "a batch (manifest.json)";
    case FolderKind::kShard:
      return "a shard of a batch (manifest.json with shard_count > 1)";
    case FolderKind::kOther:
      return "a manifest.json that cannot be read, or a runs.csv without one";
    case FolderKind::kComparison:
      return "a comparison of two batches (compare.json)";
    case FolderKind::kBenchmark:
      return "a planner benchmark (planner_bench.json or planner_bench.log)";
  }
  return "";
}

void requireFolderFor(const std::filesystem::path& dir, FolderKind wanted,
                      const std::string& flag) {
  const FolderKind kind = folderKind(dir);
  if (kind == FolderKind::kEmpty || kind == wanted) return;
  // A batch writes into its own shard folder (batch --shard); only merge refuses shards.
  if (wanted == FolderKind::kShard && kind == FolderKind::kBatch) return;
  const char* what = wanted == FolderKind::kRun          ? "a run"
                     : wanted == FolderKind::kComparison ? "a comparison"
                     : wanted == FolderKind::kBenchmark  ? "a planner benchmark"
                                                         : "a batch";
  throw LoadError(flag + " " + dir.string(), 0, 0,
                  std::string("holds ") + folderKindName(kind) + "; writing " + what +
                      " there would overwrite it: give another --out");
}

int removeStaleTemporaries(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos &&
        e.is_regular_file(ec)) {
      removed += fs::remove(e.path(), ec) ? 1 : 0;
    }
  }
  return removed;
}

std::uintmax_t runsCsvRowBytesBound(const RunsCsvLayout& layout) {
  // What runsCsvLine() can write: numbers of 17 digits, strings the loader bounds (quoted, their
  // quotes doubled) and a failure's detail in words.
  constexpr std::uintmax_t kNumber = 32, kSample = 2 * 4096 + 2, kName = 2 * 128 + 2;
  constexpr std::uintmax_t kDetail = 64 * 1024;
  return 2 * kNumber + 64 + kNumber * layout.metrics.size() + kSample * layout.samples.size() +
         kName + kDetail + layout.columnCount();
}

BatchFolder readBatchFolder(const std::filesystem::path& dir, const RunsCsvLayout& layout) {
  namespace fs = std::filesystem;
  const fs::path manifest_file = dir / "manifest.json";
  if (!fs::exists(manifest_file)) {
    throw LoadError(dir.string(), 0, 0, "is not a batch output folder (it has no manifest.json)");
  }
  BatchFolder f;
  f.manifest = BatchManifest::read(manifest_file);
  const fs::path csv = dir / "runs.csv";
  if (!fs::exists(csv)) return f;
  const std::string file = csv.string();
  // Bounded before it is read: no more than the manifest's runs can fill (a cut-short row too).
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(csv, ec);
  const std::uintmax_t row_bound = runsCsvRowBytesBound(layout);
  const std::uintmax_t bound = f.manifest.columns.size() + 1 +
                               static_cast<std::uintmax_t>(f.manifest.shardRuns() + 1) * row_bound;
  if (ec || bytes > bound) {
    throw LoadError(file, 0, 0,
                    ec ? "cannot tell its size (" + ec.message() + ")"
                       : "is " + std::to_string(bytes) + " bytes, more than the " +
                             std::to_string(f.manifest.shardRuns()) +
                             " runs of manifest.json can fill (at most " + std::to_string(bound) +
                             "): it is not this batch's runs.csv");
  }
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw LoadError(file, 0, 0, "cannot be read");
  std::string line;
  if (!std::getline(in, line) || in.eof()) {
    f.clean = line.empty();
    return f;  // not even a complete header: nothing finished
  }
  if (line != f.manifest.columns) {
    throw LoadError(file, 1, 1,
                    "the header is not the one of manifest.json; the folder was edited or "
                    "written by another build");
  }
  // Every complete line is a run of this batch, once, or the file was edited: said where, never
  // dropped (a resume would rewrite the file without it, a comparison count it as unfinished).
  std::map<std::int64_t, int> line_of_run;
  for (int number = 2; std::getline(in, line); ++number) {
    if (in.eof()) {  // the last line, without its line end: cut short by a kill
      f.clean = false;
      break;
    }
    const auto bad = [&](const std::string& why) {
      throw LoadError(file, number, 1,
                      why +
                          "; runs.csv was edited or damaged: restore it, or delete the line to "
                          "fly that run again");
    };
    const std::optional<RunsCsvRow> row = parseRunsCsvRow(layout, line);
    if (!row) {
      bad("not a row of this batch: expected its " + std::to_string(layout.columnCount()) +
          " columns, each a value of its kind");
    }
    if (row->run >= f.manifest.runs || !f.manifest.inShard(row->run)) {
      bad("run " + std::to_string(row->run) + " is not a run of this batch" +
          (f.manifest.shard_count > 1 ? " shard" : "") + " (" + std::to_string(f.manifest.runs) +
          " runs)");
    }
    if (row->seed != runSeed(f.manifest.seed, row->run)) {
      bad("run " + std::to_string(row->run) + " has seed " + std::to_string(row->seed) +
          ", not its seed " + std::to_string(runSeed(f.manifest.seed, row->run)));
    }
    if (row->success != row->failure.empty()) {
      bad(row->success ? "success is true with failure '" + row->failure + "'"
                       : "success is false without a failure");
    }
    for (std::size_t m = 0; m < row->metrics.size(); ++m) {
      // No flight gives such a number; the reports' scales would overflow on it.
      if (row->metrics[m] && std::fabs(*row->metrics[m]) > kMaxRunsCsvMagnitude) {
        char value[32];
        std::snprintf(value, sizeof value, "%.17g", *row->metrics[m]);
        bad(layout.metrics[m] + " is " + value + ", beyond what a flight measures (|x| <= 1e100)");
      }
    }
    if (const auto [at, added] = line_of_run.emplace(row->run, number); !added) {
      bad("run " + std::to_string(row->run) + " again (first at line " +
          std::to_string(at->second) + ")");
    }
    f.rows.push_back(*row);
  }
  return f;
}

namespace {

BatchReportInput reportInput(const BatchManifest& m, const RunsCsvLayout& layout,
                             const std::vector<RunsCsvRow>& rows) {
  BatchReportInput in;
  in.scenario = m.scenario;
  in.scenario_file = m.scenario_file;
  in.world = m.world;
  in.command = batchCommandLine(m);
  in.min_clearance_threshold_m = m.min_clearance_m;
  in.sample_paths = layout.samples;
  in.vehicles = m.vehicles;
  in.metric_names = layout.metrics;
  for (const std::string& m : layout.metrics) {
    if (isTimingColumn(m)) in.timing_metrics.push_back(m);
  }
  for (const RunsCsvRow& r : rows) {
    BatchRunMetrics b;
    b.run = static_cast<int>(r.run);
    b.seed = r.seed;
    b.success = r.success;
    b.failure = r.failure;
    b.tracking_rmse_m = r.metric(layout, "tracking.rmse_m").value_or(0.0);
    b.tracking_max_m = r.metric(layout, "tracking.max_m").value_or(0.0);
    b.min_clearance_m = r.metric(layout, "clearance.min_m");
    b.min_clearance_object = r.min_clearance_object;
    b.energy_wh = r.metric(layout, "flight.energy_wh").value_or(0.0);
    const std::optional<double> x = r.metric(layout, "landing.offset_x_m");
    const std::optional<double> y = r.metric(layout, "landing.offset_y_m");
    if (x && y) b.touchdown_error_m = Eigen::Vector2d(*x, *y);
    b.replay_command = replayCommand(m, r.run);
    b.samples = r.samples;
    b.metrics = r.metrics;
    in.runs.push_back(std::move(b));
  }
  return in;
}

}  // namespace

void writeBatchOutputs(const std::filesystem::path& dir, const BatchManifest& manifest,
                       const RunsCsvLayout& layout, std::vector<RunsCsvRow> rows,
                       const std::string& overlay_glb) {
  std::sort(rows.begin(), rows.end(),
            [](const RunsCsvRow& a, const RunsCsvRow& b) { return a.run < b.run; });
  std::string csv = layout.header() + "\n";
  for (const RunsCsvRow& r : rows) csv += runsCsvLine(r) + "\n";
  const nlohmann::ordered_json summary = batchSummaryJson(manifest, layout, rows);
  BatchReportInput report = reportInput(manifest, layout, rows);
  report.overlay_glb = overlay_glb;
  writeFilesAtomically(dir, {{"manifest.json", manifest.toJson()},
                             {"runs.csv", csv},
                             {"summary.json", summary.dump(2) + "\n"},
                             {"report.html", batchReportHtml(report)}});
}

}  // namespace uavsim::sim
