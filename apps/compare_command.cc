#include "apps/compare_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "apps/command_support.h"
#include "sim/batch/batch_compare.h"
#include "sim/batch/batch_folder.h"
#include "sim/report/svg_scale.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"

namespace uavsim::apps {
namespace {

std::string pct(double rate) { return sim::formatNumber(100.0 * rate, 4); }

}  // namespace

int compareCommand(const CompareCommandOptions& o) {
  sim::CompareOptions options;
  options.resamples = o.resamples;
  options.bootstrap_seed = o.bootstrap_seed;
  for (const std::string& label : o.labels) {
    const std::size_t eq = label.find('=');
    const std::string side = label.substr(0, eq);
    const std::string name = eq == std::string::npos ? "" : label.substr(eq + 1);
    const bool printable = std::none_of(name.begin(), name.end(), [](char ch) {
      return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f;
    });
    if ((side != "A" && side != "B") || name.empty() ||
        name.size() > sim::InputLimits::kMaxNameBytes || !printable) {
      throw sim::LoadError("--label " + label, 0, 0,
                           "expected A=NAME or B=NAME, NAME 1 to " +
                               std::to_string(sim::InputLimits::kMaxNameBytes) +
                               " bytes without control characters (what the outputs call batch "
                               "A or B)");
    }
    (side == "A" ? options.label_a : options.label_b) = name;
  }
  // A large --bootstrap on large batches takes minutes: every 10 s of it says how far it is.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  Clock::time_point next_note = start + std::chrono::seconds(10);
  options.progress = [&](std::size_t m, std::size_t n) {
    const Clock::time_point now = Clock::now();
    if (o.quiet || now < next_note) return;
    next_note = now + std::chrono::seconds(10);
    std::cerr << "uavsim: compare: bootstrapping metric " << m + 1 << " of " << n << " ("
              << o.resamples << " resamples), "
              << static_cast<long long>(std::chrono::duration<double>(now - start).count())
              << " s so far (Ctrl-C stops)\n";
  };
  const std::filesystem::path out = o.out_dir.empty() ? "out/compare" : o.out_dir;
  std::vector<std::filesystem::path> inputs;
  for (const std::filesystem::path d : {o.a_dir, o.b_dir}) {
    for (const char* f : {"manifest.json", "runs.csv"}) inputs.push_back(d / f);
  }
  checkOutputFolder(out, "--out", {"compare.json", "compare.html"}, inputs);
  sim::requireFolderFor(out, sim::FolderKind::kComparison, "--out");
  const sim::BatchComparison c = sim::compareBatchFolders(o.a_dir, o.b_dir, options);
  const std::string& la = c.label_a;
  const std::string& lb = c.label_b;
  sim::writeComparison(out, c);
  if (!o.quiet) {
    std::cerr << "uavsim: compared " << c.b.runs.size() << " runs of " << o.b_dir << " against "
              << c.a.runs.size() << " of " << o.a_dir
              << (c.paired ? ", paired run by run" : ", as independent samples") << "\n";
  }
  const double rate_a = static_cast<double>(c.successes_a) / static_cast<double>(c.a.runs.size());
  const double rate_b = static_cast<double>(c.successes_b) / static_cast<double>(c.b.runs.size());
  if (c.differences.empty()) std::cout << "differs: nothing (the same inputs and build)\n";
  for (const sim::BatchDifference& d : c.differences) {
    std::cout << "differs: " << d.what << ": " << la << " " << d.a << ", " << lb << " " << d.b
              << "\n";
  }
  std::cout << "success: " << la << " " << pct(rate_a) << " %, " << lb << " " << pct(rate_b)
            << " %, " << lb << " - " << la << " " << pct(c.success_difference) << " points (95 % "
            << pct(c.success_difference_ci95.first) << " to "
            << pct(c.success_difference_ci95.second) << ")\n";
  for (const sim::MetricComparison& m : c.metrics) {
    if (!m.test || m.test->p_value >= 0.05 || m.column.timing) continue;
    std::cout << m.column.name << ": median " << la << " " << sim::formatNumber(*m.median_a, 4)
              << ", " << lb << " " << sim::formatNumber(*m.median_b, 4) << ", " << lb << " - " << la
              << " " << sim::formatNumber(*m.median_difference, 4) << " (95 % "
              << sim::formatNumber(m.median_difference_ci95->lo, 4) << " to "
              << sim::formatNumber(m.median_difference_ci95->hi, 4) << "), p "
              << sim::formatNumber(m.test->p_value, 3) << "\n";
  }
  for (const char* f : {"compare.json", "compare.html"}) {
    std::cout << "wrote " << (out / f).string() << "\n";
  }
  return 0;
}

}  // namespace uavsim::apps
