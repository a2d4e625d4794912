#include "sim/report/compare_html.h"

#include <algorithm>
#include <sstream>

#include "sim/report/report_html.h"
#include "sim/report/svg_histogram.h"
#include "sim/report/svg_plot.h"
#include "sim/report/svg_scale.h"

namespace uavsim::sim {
namespace {

constexpr int kBins = 12;
constexpr double kSignificance = 0.05;  // marks a p-value in the table, nothing more

std::string num(double v, int digits = 4) { return escapeXml(formatNumber(v, digits)); }
std::string numOr(const std::optional<double>& v) { return v ? num(*v) : std::string("-"); }
std::string percent(double rate) { return num(100.0 * rate, 4) + " %"; }

// Counts of `values` in the bins of `edges` (the last bin holds its upper edge).
std::vector<double> countIn(const std::vector<double>& edges, const std::vector<double>& values) {
  std::vector<double> counts(edges.size() - 1, 0.0);
  for (double v : values) {
    auto bin = std::upper_bound(edges.begin(), edges.end(), v) - edges.begin() - 1;
    bin = std::clamp<std::ptrdiff_t>(bin, 0, static_cast<std::ptrdiff_t>(counts.size()) - 1);
    counts[static_cast<std::size_t>(bin)] += 1.0;
  }
  return counts;
}

std::string barsPlot(const std::string& id, const std::string& title, const std::string& x_label,
                     const std::vector<double>& edges, const std::vector<double>& counts,
                     double top, const std::string& colour) {
  SvgPlot plot(id, title, x_label, "runs", 400, 260);
  plot.setXDomain(edges.front(), edges.back());
  plot.setYDomain(0.0, top);
  SeriesStyle bars;
  bars.fill = colour;
  bars.opacity = 0.75;
  bars.stroke = "#ffffff";
  bars.width_px = 1;
  plot.addBars("", edges, counts, bars);
  return plot.render();
}

std::string distributions(const BatchComparison& c, std::size_t index) {
  const MetricComparison& m = c.metrics[index];
  std::vector<double> pooled = m.a;
  pooled.insert(pooled.end(), m.b.begin(), m.b.end());
  const Histogram h = histogram(pooled, kBins);
  if (h.edges.size() < 2) return "";
  const std::vector<double> ca = countIn(h.edges, m.a), cb = countIn(h.edges, m.b);
  const double top =
      std::max(*std::max_element(ca.begin(), ca.end()), *std::max_element(cb.begin(), cb.end()));
  const std::string id = "m" + std::to_string(index);
  std::ostringstream s;
  s << "<h3>" << escapeXml(m.column.name)
    << (m.column.timing ? " <small>(timing: measures the machine)</small>" : "")
    << "</h3><div class='pair'>"
    << barsPlot(id + "-a",
                c.label_a + ": " + c.a.scenario + ", median " + formatNumber(*m.median_a, 4),
                m.column.name, h.edges, ca, top, "#1f77b4")
    << barsPlot(id + "-b",
                c.label_b + ": " + c.b.scenario + ", median " + formatNumber(*m.median_b, 4),
                m.column.name, h.edges, cb, top, "#ff7f0e");
  if (c.paired) {
    std::vector<double> d;
    for (std::size_t i = 0; i < m.a.size(); ++i) d.push_back(m.b[i] - m.a[i]);
    const Histogram hd = histogram(d, kBins);
    if (hd.edges.size() >= 2) {
      s << barsPlot(id + "-d", c.label_b + " - " + c.label_a + ", run by run",
                    m.column.name + " difference", hd.edges, hd.counts,
                    *std::max_element(hd.counts.begin(), hd.counts.end()), "#7f7f7f");
    }
  }
  s << "</div>";
  return s.str();
}

}  // namespace

std::string compareHtml(const BatchComparison& c) {
  const double rate_a = static_cast<double>(c.successes_a) / static_cast<double>(c.a.runs.size());
  const double rate_b = static_cast<double>(c.successes_b) / static_cast<double>(c.b.runs.size());
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
    << "<meta name='viewport' content='width=device-width'><title>uavsim compare: "
    << escapeXml(c.label_a) << " vs " << escapeXml(c.label_b) << "</title><style>" << reportCss()
    << ".pair{display:flex;gap:10px;flex-wrap:wrap}.sig{font-weight:bold}"
    << "h3{margin:16px 0 2px;font-size:1em}</style></head><body><h1>uavsim compare: "
    << escapeXml(c.label_a) << " (" << escapeXml(c.a.scenario) << ") vs " << escapeXml(c.label_b)
    << " (" << escapeXml(c.b.scenario) << ")</h1>"
    << "<table class='header'><tr><th></th><th>" << escapeXml(c.label_a) << "</th><th>"
    << escapeXml(c.label_b) << "</th></tr>"
    << "<tr><th>folder</th><td><code>" << escapeXml(c.a.folder) << "</code></td><td><code>"
    << escapeXml(c.b.folder) << "</code></td></tr><tr><th>scenario</th><td>"
    << escapeXml(c.a.scenario) << " (" << escapeXml(c.a.scenario_file) << ")</td><td>"
    << escapeXml(c.b.scenario) << " (" << escapeXml(c.b.scenario_file) << ")</td></tr>"
    << "<tr><th>base seed</th><td class='n'>" << c.a.seed << "</td><td class='n'>" << c.b.seed
    << "</td></tr><tr><th>runs</th><td class='n'>" << c.a.runs.size() << "</td><td class='n'>"
    << c.b.runs.size() << "</td></tr><tr><th>world, mission</th><td colspan='2'>"
    << escapeXml(c.world) << ", " << escapeXml(c.mission) << "</td></tr><tr><th>runs paired</th>"
    << "<td colspan='2'>" << (c.paired ? "yes: " : "no: ") << escapeXml(c.pairing)
    << "</td></tr></table>";

  h << "<h2>What differs</h2>";
  if (c.differences.empty()) {
    h << "<p>Nothing: the same files, <code>--set</code>s, base seed, runs and build.</p>";
  } else {
    h << "<table class='differences'><tr><th></th><th>" << escapeXml(c.label_a) << "</th><th>"
      << escapeXml(c.label_b) << "</th></tr>";
    for (const BatchDifference& d : c.differences) {
      h << "<tr><th>" << escapeXml(d.what) << "</th><td><code>" << escapeXml(d.a)
        << "</code></td><td><code>" << escapeXml(d.b) << "</code></td></tr>";
    }
    h << "</table>";
  }

  h << "<h2>Success rate</h2><table class='success'><tr><th>" << escapeXml(c.label_a) << "</th><th>"
    << escapeXml(c.label_b) << "</th><th>" << escapeXml(c.label_b) << " - " << escapeXml(c.label_a)
    << " (95 % interval, Newcombe)</th></tr><tr><td class='n'>" << c.successes_a << " of "
    << c.a.runs.size() << " = " << percent(rate_a) << " (" << percent(c.success_ci95_a.first)
    << " to " << percent(c.success_ci95_a.second) << ")</td><td class='n'>" << c.successes_b
    << " of " << c.b.runs.size() << " = " << percent(rate_b) << " ("
    << percent(c.success_ci95_b.first) << " to " << percent(c.success_ci95_b.second)
    << ")</td><td class='n'>" << num(100.0 * c.success_difference, 4) << " points ("
    << num(100.0 * c.success_difference_ci95.first, 4) << " to "
    << num(100.0 * c.success_difference_ci95.second, 4) << ")</td></tr></table>";

  const std::string test_name = c.paired ? "Wilcoxon signed-rank" : "Mann-Whitney U";
  const std::string la = escapeXml(c.label_a), lb = escapeXml(c.label_b);
  h << "<h2>Metrics</h2><p>Medians over the runs "
    << (c.paired ? "where both batches have the value, run by run" : "that have the value") << "; "
    << lb << " - " << la << " with its 95 % percentile bootstrap interval (" << c.resamples
    << " resamples); two-sided " << test_name << " test. p-values under " << kSignificance
    << " in bold; with this many metrics some fall under it by chance.</p>";
  std::string without_values;
  // The flights' numbers, then apart the timing columns, which measure the machines.
  for (const bool timing : {false, true}) {
    if (timing) {
      h << "<h2>Timing</h2><p>These columns measure the machines the batches ran on (wall "
        << "time, planning time, real-time factor), not the flights: they differ between any "
        << "two batches, and a difference here says nothing of the planner or controller.</p>";
    }
    h << "<table class='" << (timing ? "timing" : "metrics") << "'><tr><th>metric</th><th>runs "
      << la << "</th><th>median " << la << "</th><th>runs " << lb << "</th><th>median " << lb
      << "</th><th>" << lb << " - " << la << "</th><th>95 % interval</th><th>"
      << (c.paired ? "V" : "U") << "</th><th>p</th></tr>";
    for (const MetricComparison& m : c.metrics) {
      if (m.column.timing != timing) continue;
      if (m.count_a == 0 && m.count_b == 0) {
        without_values += (without_values.empty() ? "" : ", ") + escapeXml(m.column.name);
        continue;
      }
      h << "<tr><td>" << escapeXml(m.column.name) << "</td><td class='n'>" << m.count_a
        << "</td><td class='n'>" << numOr(m.median_a) << "</td><td class='n'>" << m.count_b
        << "</td><td class='n'>" << numOr(m.median_b) << "</td><td class='n'>"
        << numOr(m.median_difference) << "</td><td class='n'>"
        << (m.median_difference_ci95
                ? num(m.median_difference_ci95->lo) + " to " + num(m.median_difference_ci95->hi)
                : std::string("-"))
        << "</td><td class='n'>" << (m.test ? num(m.test->statistic, 6) : std::string("-"))
        << "</td><td class='n" << (m.test && m.test->p_value < kSignificance ? " sig" : "") << "'>"
        << (m.test ? num(m.test->p_value, 3) + (m.test->exact ? " (exact)" : "") : std::string("-"))
        << "</td></tr>";
    }
    h << "</table>";
  }
  if (!without_values.empty()) h << "<p>No values in either batch: " << without_values << ".</p>";
  h << "<h2>Distributions, A beside B</h2>";
  for (std::size_t i = 0; i < c.metrics.size(); ++i) {
    const MetricComparison& m = c.metrics[i];
    if (m.a.empty() || m.b.empty()) continue;
    const auto [lo_a, hi_a] = std::minmax_element(m.a.begin(), m.a.end());
    const auto [lo_b, hi_b] = std::minmax_element(m.b.begin(), m.b.end());
    if (*lo_a == *hi_a && *lo_b == *hi_b && *lo_a == *lo_b) continue;  // one value throughout
    h << distributions(c, i);
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace uavsim::sim
