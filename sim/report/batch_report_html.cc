#include "sim/report/batch_report_html.h"

#include "sim/report/monte_carlo_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/report/report_html.h"
#include "sim/report/svg_histogram.h"
#include "sim/report/svg_plot.h"
#include "sim/report/svg_scale.h"
#include "sim/report/version.h"
#include "sim/report/viewer_html.h"

namespace uavsim::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kWorstRuns = 10;

std::string num(double v, int digits = 4) { return escapeXml(formatNumber(v, digits)); }

std::string histogramPlot(const std::string& id, const std::string& title,
                          const std::string& x_label, const std::vector<double>& values,
                          std::optional<double> threshold, const std::string& threshold_label) {
  SvgPlot plot(id, title, x_label, "runs", 595, 280);
  const Histogram h = histogram(values, 12);
  SeriesStyle bars;
  bars.fill = "#1f77b4";
  bars.opacity = 0.75;
  bars.stroke = "#ffffff";
  bars.width_px = 1;
  if (!h.counts.empty()) plot.addBars("", h.edges, h.counts, bars);
  if (threshold) {
    SeriesStyle t;
    t.stroke = "#d62728";
    t.width_px = 1.5;
    t.dash = "6 3";
    const double top = h.counts.empty() ? 1.0 : *std::max_element(h.counts.begin(), h.counts.end());
    plot.addLine(threshold_label, {*threshold, *threshold}, {0.0, top}, t);
  }
  return plot.render();
}

constexpr int kSensitivityBins = 8;

std::optional<double> numberIn(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Outcome against the value of one varied parameter, or, for a choice, a table of the
// success rate per value.
std::string sensitivity(const BatchReportInput& in, std::size_t s) {
  const std::string& path = in.sample_paths[s];
  std::vector<double> x_ok, y_ok, x_fail, y_fail, all;
  std::vector<std::string> t_ok, t_fail;
  std::map<std::string, std::pair<int, int>> by_choice;  // value: successes, runs
  bool numeric = true;
  for (const BatchRunMetrics& r : in.runs) {
    if (s >= r.samples.size() || r.samples[s].empty()) continue;
    auto& [wins, runs] = by_choice[r.samples[s]];
    ++runs;
    wins += r.success ? 1 : 0;
    const std::optional<double> v = numberIn(r.samples[s]);
    if (!v) {
      numeric = false;
      continue;
    }
    // A fixed jitter by run index spreads the points of one outcome over a band.
    const double jitter = 0.06 * (std::fmod(0.6180339887498949 * r.run, 1.0) - 0.5);
    const std::string title = "run " + std::to_string(r.run) + ": " + path + " = " +
                              formatNumber(*v, 6) + ", " + (r.success ? "success" : r.failure);
    (r.success ? x_ok : x_fail).push_back(*v);
    (r.success ? y_ok : y_fail).push_back((r.success ? 1.0 : 0.0) + jitter);
    (r.success ? t_ok : t_fail).push_back(title);
    all.push_back(*v);
  }
  std::ostringstream h;
  h << "<h3>" << escapeXml(path) << "</h3>";
  if (!numeric || all.empty()) {
    h << "<table class='choices'><tr><th>" << escapeXml(path)
      << "</th><th>runs</th><th>successes</th><th>success rate (95 % Wilson interval)</th></tr>";
    for (const auto& [value, counts] : by_choice) {
      const Interval ci = wilsonInterval95(counts.first, counts.second);
      h << "<tr><td>" << escapeXml(value) << "</td><td class='n'>" << counts.second
        << "</td><td class='n'>" << counts.first << "</td><td class='n'>"
        << num(100.0 * counts.first / counts.second, 4) << " % (" << num(100 * ci.lo, 4) << " to "
        << num(100 * ci.hi, 4) << " %)</td></tr>";
    }
    return h.str() + "</table>";
  }
  SvgPlot plot("sens-" + std::to_string(s), "Outcome against " + path, path + " (sampled)",
               "success (1), failure (0); success rate", 1200, 300);
  plot.setYDomain(-0.1, 1.1);
  SeriesStyle ok;
  ok.fill = "#2a7d2a";
  ok.opacity = 0.5;
  ok.stroke = "none";
  SeriesStyle bad = ok;
  bad.fill = "#b22222";
  bad.opacity = 0.8;
  plot.addMarkers("success", x_ok, y_ok, MarkerShape::kCircle, 5, ok, t_ok);
  plot.addMarkers("failure", x_fail, y_fail, MarkerShape::kCircle, 6, bad, t_fail);
  const Histogram bins = histogram(all, kSensitivityBins);
  if (bins.edges.size() >= 2) {
    std::vector<int> wins(bins.counts.size(), 0), runs(bins.counts.size(), 0);
    const auto binOf = [&](double v) {
      auto b = std::upper_bound(bins.edges.begin(), bins.edges.end(), v) - bins.edges.begin() - 1;
      return static_cast<std::size_t>(
          std::clamp<std::ptrdiff_t>(b, 0, static_cast<std::ptrdiff_t>(runs.size()) - 1));
    };
    for (double v : x_ok) ++wins[binOf(v)], ++runs[binOf(v)];
    for (double v : x_fail) ++runs[binOf(v)];
    std::vector<double> centre, rate;
    SeriesStyle interval;
    interval.stroke = "#1f77b4";
    interval.width_px = 2;
    for (std::size_t b = 0; b < runs.size(); ++b) {
      if (runs[b] == 0) continue;
      const double c = 0.5 * (bins.edges[b] + bins.edges[b + 1]);
      const Interval ci = wilsonInterval95(wins[b], runs[b]);
      plot.addLine(centre.empty() ? "95 % Wilson interval per bin" : "", {c, c}, {ci.lo, ci.hi},
                   interval);
      centre.push_back(c);
      rate.push_back(static_cast<double>(wins[b]) / runs[b]);
    }
    SeriesStyle line;
    line.stroke = "#1f77b4";
    line.width_px = 1.5;
    line.dash = "5 3";
    plot.addLine("", centre, rate, line);
    SeriesStyle dots;
    dots.fill = "#1f77b4";
    dots.stroke = "#ffffff";
    dots.width_px = 1;
    std::vector<std::string> titles;
    for (std::size_t b = 0; b < runs.size(); ++b) {
      if (runs[b] == 0) continue;
      titles.push_back(formatNumber(bins.edges[b], 4) + " to " +
                       formatNumber(bins.edges[b + 1], 4) + ": " + std::to_string(wins[b]) +
                       " of " + std::to_string(runs[b]));
    }
    plot.addMarkers("binned success rate", centre, rate, MarkerShape::kDiamond, 10, dots, titles);
  }
  return h.str() + plot.render();
}

}  // namespace

Interval wilsonInterval95(int successes, int n) {
  if (n < 0 || successes < 0 || successes > n) {
    throw std::invalid_argument("wilsonInterval95: need 0 <= successes <= n, got " +
                                std::to_string(successes) + " of " + std::to_string(n));
  }
  if (n == 0) return {0.0, 1.0};
  const auto [lo, hi] = wilsonInterval(successes, n);
  return {lo, hi};
}

std::string batchReportHtml(const BatchReportInput& in) {
  const int n = static_cast<int>(in.runs.size());
  int successes = 0;
  std::map<std::string, int> failures;
  std::vector<double> rmse, max_error, clearance, energy;
  std::vector<double> tx, ty;
  std::vector<std::string> tt;
  for (const BatchRunMetrics& r : in.runs) {
    if (r.success) {
      ++successes;
    } else {
      ++failures[r.failure.empty() ? "unknown" : r.failure];
    }
    rmse.push_back(r.tracking_rmse_m);
    max_error.push_back(r.tracking_max_m);
    clearance.push_back(r.min_clearance_m.value_or(kNaN));
    energy.push_back(r.energy_wh);
    if (r.touchdown_error_m) {
      tx.push_back(r.touchdown_error_m->x()), ty.push_back(r.touchdown_error_m->y());
      tt.push_back("run " + std::to_string(r.run) + ": " +
                   formatNumber(r.touchdown_error_m->norm(), 3) + " m");
    }
  }
  const Interval ci = wilsonInterval95(successes, n);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
    << "<meta name='viewport' content='width=device-width'><title>uavsim batch: "
    << escapeXml(in.scenario) << "</title><style>" << reportCss()
    << ".pair{display:flex;gap:10px;flex-wrap:wrap}</style></head><body><h1>uavsim batch: "
    << escapeXml(in.scenario) << "</h1><table class='header'><tr><th>scenario</th><td>"
    << escapeXml(in.scenario) << " (" << escapeXml(in.scenario_file) << ")</td></tr>"
    << "<tr><th>world</th><td>" << escapeXml(in.world) << "</td></tr><tr><th>runs</th><td>" << n
    << "</td></tr><tr><th>success rate</th><td class='" << (successes == n ? "ok" : "fail") << "'>"
    << successes << " of " << n << " = "
    << (n > 0 ? num(100.0 * successes / n, 4) : std::string("-")) << " % (95 % Wilson interval "
    << num(100 * ci.lo, 4) << " to " << num(100 * ci.hi, 4) << " %)</td></tr>"
    << "<tr><th>reproduce</th><td><code>" << escapeXml(in.command) << "</code></td></tr>"
    << "<tr><th>uavsim</th><td>" << escapeXml(version()) << " (" << escapeXml(gitCommit())
    << ")</td></tr></table>";

  h << "<h2>Failures by reason</h2>";
  if (failures.empty()) {
    h << "<p>None.</p>";
  } else {
    h << "<table class='failures'><tr><th>reason</th><th>runs</th><th>share</th></tr>";
    std::vector<std::pair<std::string, int>> sorted(failures.begin(), failures.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [reason, count] : sorted) {
      h << "<tr><td>" << escapeXml(reason) << "</td><td class='n'>" << count
        << "</td><td class='n'>" << num(100.0 * count / n, 3) << " %</td></tr>";
    }
    h << "</table>";
  }

  h << "<h2>Distributions over the runs</h2><div class='pair'>"
    << histogramPlot("hist-rmse", "Tracking RMSE", "tracking RMSE (m)", rmse, std::nullopt, "")
    << histogramPlot("hist-max", "Maximum tracking error", "max tracking error (m)", max_error,
                     std::nullopt, "")
    << histogramPlot(
           "hist-clearance", "Minimum clearance", "minimum clearance (m)", clearance,
           in.min_clearance_threshold_m,
           "success.min_clearance " + formatNumber(in.min_clearance_threshold_m, 3) + " m")
    << histogramPlot("hist-energy", "Energy", "energy (Wh)", energy, std::nullopt, "") << "</div>";
  if (!in.overlay_glb.empty()) {
    h << viewerSection("Flown paths in 3D (failures in red)", in.overlay_glb, false);
  }

  if (!tx.empty()) {
    SvgPlot plot("touchdown", "Touchdown error from the pad centre", "x error, east (m)",
                 "y error, north (m)", 700, 560);
    plot.setEqualAspect(true);
    // Centred on the pad, with room around the farthest touchdown.
    double reach = 0.01;
    for (std::size_t i = 0; i < tx.size(); ++i)
      reach = std::max({reach, std::fabs(tx[i]), std::fabs(ty[i])});
    plot.setXDomain(-1.15 * reach, 1.15 * reach);
    plot.setYDomain(-1.15 * reach, 1.15 * reach);
    SeriesStyle dots;
    dots.fill = "#1f77b4";
    dots.opacity = 0.7;
    dots.stroke = "#ffffff";
    dots.width_px = 0.5;
    plot.addMarkers("touchdown", tx, ty, MarkerShape::kCircle, 7, dots, tt);
    SeriesStyle centre;
    centre.stroke = "#d62728";
    centre.width_px = 2;
    plot.addMarkers("pad centre", {0.0}, {0.0}, MarkerShape::kCross, 12, centre);
    h << "<h2>Landing</h2>" << plot.render();
  }

  if (!in.sample_paths.empty()) {
    h << "<h2>Sensitivity to the varied parameters</h2><p>Each run is a point at the value it "
      << "drew: up for a success, down for a failure (spread a little so they do not hide each "
      << "other); the diamonds are the success rate of the runs in each bin of the value, with "
      << "its 95 % Wilson interval.</p>";
    for (std::size_t s = 0; s < in.sample_paths.size(); ++s) h << sensitivity(in, s);
  }

  // Failures first, then the closest passes: the runs worth replaying.
  std::vector<const BatchRunMetrics*> worst;
  for (const BatchRunMetrics& r : in.runs) worst.push_back(&r);
  std::stable_sort(
      worst.begin(), worst.end(), [](const BatchRunMetrics* a, const BatchRunMetrics* b) {
        if (a->success != b->success) return !a->success;
        const double ca = a->min_clearance_m.value_or(std::numeric_limits<double>::infinity());
        const double cb = b->min_clearance_m.value_or(std::numeric_limits<double>::infinity());
        return ca < cb;
      });
  if (worst.size() > kWorstRuns) worst.resize(kWorstRuns);
  h << "<h2>Worst runs</h2><table class='worst'><tr><th>run</th><th>seed</th><th>outcome</th>"
    << "<th>tracking RMSE (m)</th><th>max error (m)</th><th>min clearance (m)</th>"
    << "<th>energy (Wh)</th>";
  // Long dotted paths may break after a dot, so the value columns stay narrow.
  for (const std::string& p : in.sample_paths) {
    std::string header;
    for (char c : escapeXml(p)) header += c == '.' ? std::string(".<wbr>") : std::string(1, c);
    h << "<th>" << header << "</th>";
  }
  h << "<th>replay</th></tr>";
  for (const BatchRunMetrics* r : worst) {
    h << "<tr><td class='n'>" << r->run << "</td><td class='n'>" << r->seed << "</td><td class='"
      << (r->success ? "ok'>success" : "fail'>" + escapeXml(r->failure)) << "</td><td class='n'>"
      << num(r->tracking_rmse_m) << "</td><td class='n'>" << num(r->tracking_max_m)
      << "</td><td class='n'>"
      << (r->min_clearance_m
              ? num(*r->min_clearance_m) + " (" + escapeXml(r->min_clearance_object) + ")"
              : std::string("-"))
      << "</td><td class='n'>" << num(r->energy_wh) << "</td>";
    for (std::size_t s = 0; s < in.sample_paths.size(); ++s) {
      const std::string value = s < r->samples.size() ? r->samples[s] : std::string();
      const std::optional<double> v = numberIn(value);
      h << "<td class='n'>" << (v ? num(*v, 4) : escapeXml(value.empty() ? "-" : value)) << "</td>";
    }
    h << "<td><code>" << escapeXml(r->replay_command) << "</code></td></tr>";
  }
  h << "</table></body></html>\n";
  return h.str();
}

}  // namespace uavsim::sim
