#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/report/bootstrap.h"
#include "sim/report/rank_tests.h"

namespace uavsim::sim {

// One batch as the comparison reads it: plain copies of its runs.csv, in run order.
struct ComparedBatch {
  std::string folder;
  std::string scenario;       // its name
  std::string scenario_file;  // as the batch was given it
  std::uint64_t seed = 0;     // the base seed
  std::vector<std::int64_t> runs;
  std::vector<bool> success;                               // per run
  std::vector<std::vector<std::optional<double>>> values;  // per metric, per run
};

struct MetricColumn {
  std::string name;
  bool timing = false;  // measures the machine (docs/batch.md), not the flight
};

// One metric of both batches. Paired: the runs where both batches have a value, run i
// with run i; otherwise each batch's runs with a value.
struct MetricComparison {
  MetricColumn column;
  long long count_a = 0, count_b = 0;
  std::optional<double> median_a, median_b;
  std::optional<double> median_difference;  // median(B) - median(A)
  std::optional<BootstrapInterval> median_difference_ci95;
  std::optional<RankTestResult> test;  // Wilcoxon signed-rank when paired, else Mann-Whitney U
  std::vector<double> a, b;            // the values compared (aligned when paired)
};

// One input in which the two batches differ (their manifests and files), in words.
struct BatchDifference {
  std::string what;  // "--set trajectory.max_speed", "scenario file", "world file's contents", ...
  std::string a, b;  // each batch's value ("(not set)" for a --set only the other has)
};

struct BatchComparison {
  ComparedBatch a, b;  // values moved out into `metrics`
  std::string label_a = "A", label_b = "B";  // what the reports call them (--label)
  std::vector<BatchDifference> differences;  // empty: the same inputs
  std::string world, mission;
  bool paired = false;
  std::string pairing;  // why paired or not, in words
  long long successes_a = 0, successes_b = 0;
  std::pair<double, double> success_ci95_a, success_ci95_b;  // Wilson
  double success_difference = 0.0;                           // rate(B) - rate(A)
  std::pair<double, double> success_difference_ci95;         // Newcombe, method 10
  int resamples = 0;
  std::uint64_t bootstrap_seed = 0;
  std::vector<MetricComparison> metrics;
};

// Compares B against A: success rates (Wilson intervals, the difference with Newcombe's
// hybrid score interval), and per metric the medians, the difference of the medians
// with a percentile bootstrap interval (`resamples` draws, metric m seeded with
// streamSeed(bootstrap_seed, m)) and a two-sided rank test. `paired` requires the same
// runs in both. Throws std::invalid_argument for a batch without runs, value columns
// that are not one per metric and run, or paired batches with other runs.
// `progress(m, n)` is called before metric m of n is bootstrapped (a large --bootstrap on large
// batches takes minutes).
BatchComparison compareBatches(ComparedBatch a, ComparedBatch b,
                               const std::vector<MetricColumn>& metrics, bool paired,
                               std::string pairing, int resamples, std::uint64_t bootstrap_seed,
                               const std::function<void(std::size_t, std::size_t)>& progress = {});

// compare.json: the comparison's numbers (docs/batch.md, "Comparing batches").
nlohmann::ordered_json comparisonJson(const BatchComparison& comparison);

}  // namespace uavsim::sim
