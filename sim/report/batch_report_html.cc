#include "sim/report/batch_report_html.h"

#include "sim/report/monte_carlo_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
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

// The values of metric `name` over the runs that have one (none when no run has the column).
std::vector<double> metricValues(const BatchReportInput& in, const std::string& name) {
  std::vector<double> out;
  const auto it = std::find(in.metric_names.begin(), in.metric_names.end(), name);
  if (it == in.metric_names.end()) return out;
  const std::size_t m = static_cast<std::size_t>(it - in.metric_names.begin());
  for (const BatchRunMetrics& r : in.runs) {
    if (m < r.metrics.size() && r.metrics[m]) out.push_back(*r.metrics[m]);
  }
  return out;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return percentile(v, 0.5);
}

// Every metric's percentiles over the runs, the machine's timing columns apart.
std::string percentileTable(const BatchReportInput& in) {
  std::ostringstream h;
  std::string empty;
  for (const bool timing : {false, true}) {
    h << (timing ? "<h3>Timing (measures the machine, not the flights)</h3>" : "")
      << "<table class='" << (timing ? "timing-percentiles" : "percentiles")
      << "'><tr><th>metric</th><th>runs</th><th>mean</th><th>min</th><th>p50</th><th>p95</th>"
      << "<th>max</th></tr>";
    for (const std::string& name : in.metric_names) {
      const bool is_timing = std::find(in.timing_metrics.begin(), in.timing_metrics.end(), name) !=
                             in.timing_metrics.end();
      if (is_timing != timing) continue;
      std::vector<double> v = metricValues(in, name);
      if (v.empty()) {
        empty += (empty.empty() ? "" : ", ") + escapeXml(name);
        continue;
      }
      const MetricStats st = metricStats(std::move(v));
      h << "<tr><td>" << escapeXml(name) << "</td><td class='n'>" << st.count
        << "</td><td class='n'>" << num(st.mean) << "</td><td class='n'>" << num(st.min)
        << "</td><td class='n'>" << num(st.p50) << "</td><td class='n'>" << num(st.p95)
        << "</td><td class='n'>" << num(st.max) << "</td></tr>";
    }
    h << "</table>";
  }
  if (!empty.empty()) h << "<p>No run has a value of: " << empty << ".</p>";
  return h.str();
}

// One metric against another, every run a point (failures in red), drawn here for the
// default pair; the page's script draws any pair chosen in its two lists the same way.
constexpr const char* kScatterX = "flight.sim_time_s";
constexpr const char* kScatterY = "tracking.rmse_m";

std::string scatterSection(const BatchReportInput& in) {
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(
        std::find(in.metric_names.begin(), in.metric_names.end(), name) - in.metric_names.begin());
  };
  const std::size_t mx = index(kScatterX), my = index(kScatterY);
  if (mx == in.metric_names.size() || my == in.metric_names.size()) return "";
  SvgPlot plot("scatter", std::string(kScatterY) + " against " + kScatterX, kScatterX, kScatterY,
               1200, 420);
  std::vector<double> xo, yo, xf, yf;
  std::vector<std::string> to, tf;
  nlohmann::json data;
  data["names"] = in.metric_names;
  nlohmann::json runs = nlohmann::json::array(), ok = nlohmann::json::array();
  nlohmann::json values = nlohmann::json::array();
  for (std::size_t m = 0; m < in.metric_names.size(); ++m)
    values.push_back(nlohmann::json::array());
  for (const BatchRunMetrics& r : in.runs) {
    runs.push_back(r.run);
    ok.push_back(r.success);
    for (std::size_t m = 0; m < in.metric_names.size(); ++m) {
      const bool has = m < r.metrics.size() && r.metrics[m];
      values[m].push_back(has ? nlohmann::json(*r.metrics[m]) : nlohmann::json(nullptr));
    }
    if (mx < r.metrics.size() && my < r.metrics.size() && r.metrics[mx] && r.metrics[my]) {
      (r.success ? xo : xf).push_back(*r.metrics[mx]);
      (r.success ? yo : yf).push_back(*r.metrics[my]);
      (r.success ? to : tf)
          .push_back("run " + std::to_string(r.run) + ": " + formatNumber(*r.metrics[mx], 4) +
                     ", " + formatNumber(*r.metrics[my], 4));
    }
  }
  data["runs"] = runs;
  data["ok"] = ok;
  data["values"] = values;
  SeriesStyle good;
  good.fill = "#2a7d2a";
  good.opacity = 0.6;
  good.stroke = "none";
  SeriesStyle bad = good;
  bad.fill = "#b22222";
  bad.opacity = 0.85;
  plot.addMarkers("success", xo, yo, MarkerShape::kCircle, 6, good, to);
  plot.addMarkers("failure", xf, yf, MarkerShape::kCircle, 7, bad, tf);
  std::ostringstream h;
  const auto select = [&](const char* id, std::size_t chosen) {
    h << "<select id='" << id << "'>";
    for (std::size_t m = 0; m < in.metric_names.size(); ++m) {
      h << "<option value='" << m << "'" << (m == chosen ? " selected" : "") << ">"
        << escapeXml(in.metric_names[m]) << "</option>";
    }
    h << "</select>";
  };
  h << "<p class='scatter-choice' hidden>x: ";
  select("scatter-x", mx);
  h << " y: ";
  select("scatter-y", my);
  std::string json = data.dump();
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 2)) {
    json.replace(at, 2, "<\\/");
  }
  h << "</p><div id='scatter-plot'>" << plot.render() << "</div><script>(function(){"
    << "var d=" << json << ";"
    << R"JS(var px=document.getElementById('scatter-x'),py=document.getElementById('scatter-y');
document.querySelector('.scatter-choice').hidden=false;
function esc(t){return String(t).replace(/[&<>']/g,function(c){return {'&':'&amp;','<':'&lt;','>':'&gt;',"'":'&#39;'}[c];});}
function ticks(lo,hi){var s=Math.pow(10,Math.floor(Math.log10((hi-lo)/5)));[1,2,5,10].some(function(m){if((hi-lo)/(s*m)<=6){s*=m;return true;}return false;});var t=[];for(var v=Math.ceil(lo/s)*s;v<=hi+1e-9*s;v+=s)t.push(+v.toPrecision(12));return t;}
function draw(){var i=+px.value,j=+py.value,xs=d.values[i],ys=d.values[j],p=[];
for(var k=0;k<d.runs.length;k++)if(xs[k]!==null&&ys[k]!==null)p.push([xs[k],ys[k],d.ok[k],d.runs[k]]);
var W=1200,H=420,L=70,R=20,T=30,B=50,x0=Infinity,x1=-Infinity,y0=Infinity,y1=-Infinity;
p.forEach(function(q){x0=Math.min(x0,q[0]);x1=Math.max(x1,q[0]);y0=Math.min(y0,q[1]);y1=Math.max(y1,q[1]);});
if(!p.length){x0=y0=0;x1=y1=1;}if(x1===x0){x0-=0.5;x1+=0.5;}if(y1===y0){y0-=0.5;y1+=0.5;}
var mx=0.04*(x1-x0),my=0.06*(y1-y0);x0-=mx;x1+=mx;y0-=my;y1+=my;
function sx(v){return L+(v-x0)/(x1-x0)*(W-L-R);}function sy(v){return H-B-(v-y0)/(y1-y0)*(H-T-B);}
var s="<svg xmlns='http://www.w3.org/2000/svg' class='plot' width='"+W+"' height='"+H+"' viewBox='0 0 "+W+" "+H+"' font-family='sans-serif' font-size='12'>";
s+="<text x='"+W/2+"' y='18' text-anchor='middle' font-weight='bold'>"+esc(d.names[j]+" against "+d.names[i])+"</text>";
ticks(x0,x1).forEach(function(v){s+="<line x1='"+sx(v)+"' x2='"+sx(v)+"' y1='"+T+"' y2='"+(H-B)+"' stroke='#eee'/><text x='"+sx(v)+"' y='"+(H-B+16)+"' text-anchor='middle'>"+v+"</text>";});
ticks(y0,y1).forEach(function(v){s+="<line x1='"+L+"' x2='"+(W-R)+"' y1='"+sy(v)+"' y2='"+sy(v)+"' stroke='#eee'/><text x='"+(L-6)+"' y='"+(sy(v)+4)+"' text-anchor='end'>"+v+"</text>";});
s+="<rect x='"+L+"' y='"+T+"' width='"+(W-L-R)+"' height='"+(H-T-B)+"' fill='none' stroke='#888'/>";
s+="<text x='"+W/2+"' y='"+(H-12)+"' text-anchor='middle'>"+esc(d.names[i])+"</text>";
s+="<text transform='translate(16,"+H/2+") rotate(-90)' text-anchor='middle'>"+esc(d.names[j])+"</text>";
p.forEach(function(q){s+="<circle cx='"+sx(q[0])+"' cy='"+sy(q[1])+"' r='"+(q[2]?3:3.5)+"' fill='"+(q[2]?"#2a7d2a":"#b22222")+"' fill-opacity='"+(q[2]?0.6:0.85)+"'><title>run "+q[3]+": "+q[0]+", "+q[1]+"</title></circle>";});
document.getElementById('scatter-plot').innerHTML=s+"</svg>";}
px.onchange=draw;py.onchange=draw;})();</script>)JS";
  return h.str();
}

// Re-plans, stalls and the minimum clearance per object class, when the runs report them.
std::string replanningSection(const BatchReportInput& in) {
  const std::vector<double> count = metricValues(in, "replanning.count");
  if (count.empty()) return "";
  std::ostringstream h;
  h << "<h2>Re-planning</h2><div class='pair'>"
    << histogramPlot("hist-replans", "Re-plans per run", "re-plans that found a path", count,
                     medianOf(count), "median " + formatNumber(medianOf(count), 3))
    << histogramPlot("hist-stalled", "Time the reference stalled", "stalled (s)",
                     metricValues(in, "replanning.stalled_s"), std::nullopt, "")
    << "</div>";
  return h.str();
}

std::string clearanceByClass(const BatchReportInput& in) {
  std::ostringstream rows;
  const std::string prefix = "clearance.min_m_by_class.";
  for (const std::string& name : in.metric_names) {
    if (name.rfind(prefix, 0) != 0) continue;
    std::vector<double> v = metricValues(in, name);
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    const auto below = std::count_if(v.begin(), v.end(),
                                     [&](double c) { return c < in.min_clearance_threshold_m; });
    rows << "<tr><td>" << escapeXml(name.substr(prefix.size())) << "</td><td class='n'>" << v.size()
         << "</td><td class='n'>" << num(v.front()) << "</td><td class='n'>"
         << num(percentile(v, 0.05)) << "</td><td class='n'>" << num(percentile(v, 0.5))
         << "</td><td class='n'>" << below << "</td></tr>";
  }
  if (rows.str().empty()) return "";
  return "<h2>Minimum clearance per object class</h2><p>Per run, the smallest clearance to any "
         "object of the class; over the runs whose world has one.</p><table class='by-class'>"
         "<tr><th>class</th><th>runs</th><th>min (m)</th><th>p5 (m)</th><th>p50 (m)</th>"
         "<th>runs below success.min_clearance</th></tr>" +
         rows.str() + "</table>";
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

  if (!in.vehicles.empty()) {
    // What the runs fly (one row per value of a choice of vehicle.preset).
    h << "<h2>Vehicle" << (in.vehicles.size() > 1 ? "s" : "") << "</h2><table class='vehicle'>"
      << "<tr><th>vehicle.preset</th><th>preset</th><th>mass (kg)</th><th>arm (m)</th>"
      << "<th>rotor radius (m)</th><th>max rotor thrust (N)</th><th>battery</th></tr>";
    for (const BatchVehicle& v : in.vehicles) {
      h << "<tr><td>" << escapeXml(v.value) << "</td><td>" << escapeXml(v.preset)
        << "</td><td class='n'>" << num(v.mass_kg) << "</td><td class='n'>" << num(v.arm_length_m)
        << "</td><td class='n'>" << num(v.rotor_radius_m) << "</td><td class='n'>"
        << num(v.max_rotor_thrust_N) << "</td><td>"
        << (v.battery_cells && v.battery_capacity_mah
                ? std::to_string(*v.battery_cells) + "S " + num(*v.battery_capacity_mah) + " mAh"
                : std::string("none"))
        << "</td></tr>";
    }
    h << "</table>";
  }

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

  const std::vector<double> flight_time = metricValues(in, "flight.sim_time_s");
  h << "<h2>Distributions over the runs</h2><div class='pair'>";
  if (!flight_time.empty()) {
    const double median = medianOf(flight_time);
    h << histogramPlot("hist-time", "Flight time", "simulated time (s)", flight_time, median,
                       "median " + formatNumber(median, 4) + " s");
  }
  h << histogramPlot("hist-rmse", "Tracking RMSE", "tracking RMSE (m)", rmse, std::nullopt, "")
    << histogramPlot("hist-max", "Maximum tracking error", "max tracking error (m)", max_error,
                     std::nullopt, "")
    << histogramPlot(
           "hist-clearance", "Minimum clearance", "minimum clearance (m)", clearance,
           in.min_clearance_threshold_m,
           "success.min_clearance " + formatNumber(in.min_clearance_threshold_m, 3) + " m")
    << histogramPlot("hist-energy", "Energy", "energy (Wh)", energy, std::nullopt, "") << "</div>"
    << replanningSection(in) << clearanceByClass(in);
  if (!in.metric_names.empty()) {
    h << "<h2>Two metrics against each other</h2>" << scatterSection(in)
      << "<h2>Percentiles of every metric</h2>" << percentileTable(in);
  }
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
