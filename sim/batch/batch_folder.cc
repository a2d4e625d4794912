#include "sim/batch/batch_folder.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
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
  std::ifstream in(csv, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t pos = text.find('\n');
  if (pos == std::string::npos) {
    f.clean = text.empty();
    return f;  // not even a complete header: nothing finished
  }
  if (text.substr(0, pos) != f.manifest.columns) {
    throw LoadError(csv.string(), 1, 1,
                    "the header is not the one of manifest.json; the folder was edited or "
                    "written by another build");
  }
  std::set<std::int64_t> seen;
  for (std::size_t start = pos + 1; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {  // the last line, cut short
      f.clean = false;
      break;
    }
    const std::optional<RunsCsvRow> row = parseRunsCsvRow(layout, text.substr(start, end - start));
    start = end + 1;
    if (!row || row->run >= f.manifest.runs || !f.manifest.inShard(row->run) ||
        row->seed != runSeed(f.manifest.seed, row->run) || !seen.insert(row->run).second) {
      f.clean = false;
      continue;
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
