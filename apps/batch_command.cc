#include "apps/batch_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/command_support.h"
#include "sim/batch/batch_runner.h"
#include "sim/mission/mission_geometry.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"

namespace uavsim::apps {
namespace {

using Clock = std::chrono::steady_clock;

std::string duration(double s) {
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%dm%02ds", static_cast<int>(s / 60),
                  static_cast<int>(s) % 60);
  }
  return buffer;
}

// Runs done, rate, ETA and failures: a redrawn bar on a terminal, a line every few
// seconds (and at the end) otherwise.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool terminal) : terminal_(terminal) {}

  void update(const sim::BatchProgress& p) {
    const auto now = Clock::now();
    const bool last = p.done == p.total;
    if (!last && now - last_shown_ < (terminal_ ? std::chrono::milliseconds(100)
                                                : std::chrono::milliseconds(5000))) {
      return;
    }
    last_shown_ = now;
    const std::int64_t flown = p.done - p.resumed;
    const double rate = p.elapsed_s > 0 ? static_cast<double>(flown) / p.elapsed_s : 0.0;
    const double eta_s = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0.0;
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, "%lld/%lld runs, %.1f runs/s, ETA %s, %lld failed",
                  static_cast<long long>(p.done), static_cast<long long>(p.total), rate,
                  duration(eta_s).c_str(), static_cast<long long>(p.failures));
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = p.total > 0 ? static_cast<int>(kWidth * p.done / p.total) : kWidth;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] "
                << numbers << "\033[K" << (last ? "\n" : "") << std::flush;
    } else {
      std::cerr << "uavsim: " << numbers << "\n";
    }
  }

 private:
  bool terminal_;
  Clock::time_point last_shown_{};
};

}  // namespace

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  int k = -1, m = 0;
  try {
    std::size_t used_k = 0, used_m = 0;
    if (slash != std::string::npos) {
      k = std::stoi(text.substr(0, slash), &used_k);
      m = std::stoi(text.substr(slash + 1), &used_m);
      if (used_k != slash || used_m != text.size() - slash - 1) k = -1;
    }
  } catch (const std::exception&) {
    k = -1;
  }
  if (k < 0 || m < 1 || k >= m) {
    throw sim::LoadError("--shard " + text, 0, 0,
                         "expected K/M with 0 <= K < M (shard K of M), e.g. --shard 0/4");
  }
  return {k, m};
}

int batchCommand(const BatchCommandOptions& o) {
  sim::BatchOptions b;
  b.scenario_path = o.scenario_path;
  b.sets = parseSets(o.sets);
  b.load = o.load;
  if (o.runs) b.sets.push_back({"monte_carlo.runs", std::to_string(*o.runs)});
  if (o.seed) b.sets.push_back({"monte_carlo.seed", std::to_string(*o.seed)});
  b.jobs = o.jobs;
  b.overlay = !o.no_scene;
  std::tie(b.shard_index, b.shard_count) = parseShard(o.shard);
  // The default folder needs the scenario's name, the check its files; loading twice costs a
  // millisecond (the mission's geometry is checked once, by the batch, against the world model
  // its runs share).
  const sim::Scenario base = sim::loadScenario(o.scenario_path, b.sets, o.load);
  b.out_dir = o.out_dir.empty() ? outputDir("", base.name) : std::filesystem::path(o.out_dir);
  checkOutputFolder(b.out_dir, "--out", kBatchOutputFiles, sim::inputFiles(base));
  b.stop = &installStopHandlers();
  ProgressDisplay display(::isatty(STDERR_FILENO) == 1);
  const sim::BatchOutcome outcome = sim::runBatch(b, [&](const sim::BatchProgress& p) {
    if (!o.quiet) display.update(p);
  });
  const sim::BatchProgress& p = outcome.progress;
  if (outcome.stopped_by != 0) {
    std::cerr << "\nuavsim: stopped: " << p.done << " of " << p.total
              << " runs done; the same command resumes\n";
    return 128 + outcome.stopped_by;
  }
  if (!o.quiet) {
    std::cerr << "uavsim: " << p.done - p.resumed << " runs flown";
    if (p.resumed > 0) std::cerr << ", " << p.resumed << " found finished";
    std::cerr << ", " << p.failures << " of " << p.total << " failed, in " << outcome.wall_time_s
              << " s\n";
  }
  for (const char* f : {"runs.csv", "summary.json", "report.html"}) {
    std::cout << "wrote " << (b.out_dir / f).string() << "\n";
  }
  return 0;
}

}  // namespace uavsim::apps
