#include "sim/report/batch_comparison.h"

#include <stdexcept>

#include "sim/base/random_streams.h"
#include "sim/report/monte_carlo_stats.h"

namespace uavsim::sim {
namespace {

void requireShape(const ComparedBatch& batch, std::size_t metric_count) {
  if (batch.runs.empty()) throw std::invalid_argument("compare: " + batch.folder + " has no runs");
  if (batch.success.size() != batch.runs.size() || batch.values.size() != metric_count) {
    throw std::invalid_argument("compare: " + batch.folder +
                                " has not one value per run and metric");
  }
  for (const auto& column : batch.values) {
    if (column.size() != batch.runs.size()) {
      throw std::invalid_argument("compare: " + batch.folder + " has not one value per run");
    }
  }
}

long long successes(const ComparedBatch& batch) {
  long long n = 0;
  for (bool s : batch.success) n += s ? 1 : 0;
  return n;
}

nlohmann::ordered_json optionalNumber(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json side(const ComparedBatch& batch, long long wins,
                            const std::pair<double, double>& ci) {
  nlohmann::ordered_json j;
  j["folder"] = batch.folder;
  j["scenario"] = batch.scenario;
  j["scenario_file"] = batch.scenario_file;
  j["seed"] = batch.seed;
  j["runs"] = batch.runs.size();
  j["successes"] = wins;
  j["success_rate"] = static_cast<double>(wins) / static_cast<double>(batch.runs.size());
  j["success_rate_ci95"] = {ci.first, ci.second};
  return j;
}

}  // namespace

BatchComparison compareBatches(ComparedBatch a, ComparedBatch b,
                               const std::vector<MetricColumn>& metrics, bool paired,
                               std::string pairing, int resamples, std::uint64_t bootstrap_seed,
                               const std::function<void(std::size_t, std::size_t)>& progress) {
  requireShape(a, metrics.size());
  requireShape(b, metrics.size());
  if (paired && a.runs != b.runs) {
    throw std::invalid_argument("compare: paired batches must hold the same runs");
  }
  BatchComparison c;
  c.paired = paired;
  c.pairing = std::move(pairing);
  c.resamples = resamples;
  c.bootstrap_seed = bootstrap_seed;
  c.successes_a = successes(a);
  c.successes_b = successes(b);
  const long long n_a = static_cast<long long>(a.runs.size());
  const long long n_b = static_cast<long long>(b.runs.size());
  c.success_ci95_a = wilsonInterval(c.successes_a, n_a);
  c.success_ci95_b = wilsonInterval(c.successes_b, n_b);
  c.success_difference = static_cast<double>(c.successes_b) / static_cast<double>(n_b) -
                         static_cast<double>(c.successes_a) / static_cast<double>(n_a);
  c.success_difference_ci95 = newcombeDifferenceInterval(c.successes_b, n_b, c.successes_a, n_a);

  for (std::size_t m = 0; m < metrics.size(); ++m) {
    if (progress) progress(m, metrics.size());
    MetricComparison mc;
    mc.column = metrics[m];
    const auto& va = a.values[m];
    const auto& vb = b.values[m];
    if (paired) {
      for (std::size_t i = 0; i < va.size(); ++i) {
        if (va[i] && vb[i]) mc.a.push_back(*va[i]), mc.b.push_back(*vb[i]);
      }
    } else {
      for (const auto& v : va) {
        if (v) mc.a.push_back(*v);
      }
      for (const auto& v : vb) {
        if (v) mc.b.push_back(*v);
      }
    }
    mc.count_a = static_cast<long long>(mc.a.size());
    mc.count_b = static_cast<long long>(mc.b.size());
    if (!mc.a.empty()) mc.median_a = median(mc.a);
    if (!mc.b.empty()) mc.median_b = median(mc.b);
    if (!mc.a.empty() && !mc.b.empty()) {
      mc.median_difference = *mc.median_b - *mc.median_a;
      mc.median_difference_ci95 = bootstrapMedianDifference(
          mc.a, mc.b, paired, resamples, streamSeed(bootstrap_seed, metrics[m].name));
      mc.test = paired ? wilcoxonSignedRank(mc.a, mc.b) : mannWhitneyU(mc.a, mc.b);
    }
    c.metrics.push_back(std::move(mc));
  }
  a.values.clear();
  b.values.clear();
  c.a = std::move(a);
  c.b = std::move(b);
  return c;
}

nlohmann::ordered_json comparisonJson(const BatchComparison& c) {
  nlohmann::ordered_json j;
  j["format"] = "uavsim-compare-1";
  j["a"] = side(c.a, c.successes_a, c.success_ci95_a);
  j["b"] = side(c.b, c.successes_b, c.success_ci95_b);
  j["labels"] = {{"a", c.label_a}, {"b", c.label_b}};
  nlohmann::ordered_json differences = nlohmann::ordered_json::array();
  for (const BatchDifference& d : c.differences) {
    differences.push_back({{"what", d.what}, {"a", d.a}, {"b", d.b}});
  }
  j["differences"] = std::move(differences);
  j["family"] = {{"world", c.world}, {"mission", c.mission}};
  j["paired"] = c.paired;
  j["pairing"] = c.pairing;
  j["success_rate_difference"] = {
      {"b_minus_a", c.success_difference},
      {"ci95", {c.success_difference_ci95.first, c.success_difference_ci95.second}},
      {"method", "Newcombe (1998) method 10: hybrid score interval from the Wilson intervals"}};
  j["bootstrap"] = {{"resamples", c.resamples},
                    {"seed", c.bootstrap_seed},
                    {"interval", "percentile, 95 %, of median(B) - median(A)"}};
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const MetricComparison& m : c.metrics) {
    nlohmann::ordered_json e;
    e["timing"] = m.column.timing;
    e["a"] = {{"count", m.count_a}, {"median", optionalNumber(m.median_a)}};
    e["b"] = {{"count", m.count_b}, {"median", optionalNumber(m.median_b)}};
    e["median_difference"] = optionalNumber(m.median_difference);
    e["median_difference_ci95"] =
        m.median_difference_ci95
            ? nlohmann::ordered_json{m.median_difference_ci95->lo, m.median_difference_ci95->hi}
            : nlohmann::ordered_json(nullptr);
    if (m.test) {
      e["test"] = {{"name", c.paired ? "wilcoxon_signed_rank" : "mann_whitney_u"},
                   {"statistic", m.test->statistic},
                   {"z", m.test->z},
                   {"exact", m.test->exact},
                   {"n", m.test->n},
                   {"p_value", m.test->p_value}};
    } else {
      e["test"] = nullptr;
    }
    metrics[m.column.name] = std::move(e);
  }
  j["metrics"] = std::move(metrics);
  return j;
}

}  // namespace uavsim::sim
