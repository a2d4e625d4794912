#include "sim/tune/tune_html.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "sim/report/report_html.h"
#include "sim/report/svg_plot.h"
#include "sim/report/svg_scale.h"

namespace uavsim::sim {
namespace {

using json = nlohmann::ordered_json;

std::string num(double v, int digits = 6) { return escapeXml(formatNumber(v, digits)); }
std::string numOr(const json& v, int digits = 6) {
  return v.is_number() ? num(v.get<double>(), digits) : std::string("-");
}
double valueOr(const json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

SeriesStyle marker(const std::string& colour) {
  SeriesStyle s;
  s.stroke = colour;
  s.fill = colour;
  s.opacity = 0.8;
  s.width_px = 1;
  return s;
}

// The objective of every candidate in order, and the best feasible one so far.
std::string objectivePlot(const json& tune) {
  SvgPlot plot("objective", "Objective over the candidates (minimised)", "candidate", "objective");
  std::vector<double> x, y, x_bad, y_bad, best_x, best_y;
  std::vector<std::string> titles, titles_bad;
  double best = std::numeric_limits<double>::infinity();
  for (const json& c : tune["candidates"]) {
    const double i = c["index"].get<double>(), f = valueOr(c["objective"]);
    const std::string title = "candidate " + c["index"].dump() + ": " + formatNumber(f, 6);
    if (c["feasible"].get<bool>()) {
      x.push_back(i), y.push_back(f), titles.push_back(title);
      if (std::isfinite(f) && f < best) best = f;
    } else {
      x_bad.push_back(i), y_bad.push_back(f), titles_bad.push_back(title + " (infeasible)");
    }
    best_x.push_back(i);
    best_y.push_back(std::isfinite(best) ? best : std::numeric_limits<double>::quiet_NaN());
  }
  SeriesStyle line;
  line.stroke = "#2ca02c";
  line.width_px = 2;
  plot.addLine("best feasible so far", best_x, best_y, line);
  plot.addMarkers("candidate", x, y, MarkerShape::kCircle, 6, marker("#1f77b4"), titles);
  plot.addMarkers("infeasible (a constraint not met)", x_bad, y_bad, MarkerShape::kCross, 7,
                  marker("#d62728"), titles_bad);
  return plot.render();
}

// One parameter against the objective, every candidate a point; a log-scale parameter on a
// log10 axis, as it was searched.
std::string parameterPlot(const json& tune, std::size_t k) {
  const json& p = tune["inputs"]["params"][k];
  const std::string name = p["name"].get<std::string>();
  const bool log = p["scale"] == "log";
  const auto axis = [log](double v) { return log ? std::log10(v) : v; };
  SvgPlot plot("param" + std::to_string(k), name + " against the objective",
               log ? "log10 of " + name : name, "objective", 600, 300);
  plot.setXDomain(axis(p["lo"].get<double>()), axis(p["hi"].get<double>()));
  std::vector<double> x, y, x_bad, y_bad;
  std::vector<std::string> titles, titles_bad;
  for (const json& c : tune["candidates"]) {
    const double v = c["params"][name].get<double>(), f = valueOr(c["objective"]);
    const std::string title =
        "candidate " + c["index"].dump() + ": " + formatNumber(v, 6) + " -> " + formatNumber(f, 6);
    if (c["feasible"].get<bool>()) {
      x.push_back(axis(v)), y.push_back(f), titles.push_back(title);
    } else {
      x_bad.push_back(axis(v)), y_bad.push_back(f), titles_bad.push_back(title);
    }
  }
  plot.addMarkers("candidate", x, y, MarkerShape::kCircle, 6, marker("#1f77b4"), titles);
  plot.addMarkers("infeasible", x_bad, y_bad, MarkerShape::kCross, 7, marker("#d62728"),
                  titles_bad);
  const json& best = tune["candidates"][tune["best"].get<std::size_t>()];
  plot.addMarkers("best", {axis(best["params"][name].get<double>())}, {valueOr(best["objective"])},
                  MarkerShape::kDiamond, 11, marker("#2ca02c"));
  return plot.render();
}

std::string checkSection(const json& tune) {
  const json& check = tune["check"];
  std::ostringstream h;
  h << "<h2>The best against the start on fresh seeds</h2>";
  if (check.is_null()) {
    h << "<p>Not flown: "
      << (tune["best"] == 0 ? "the start is the best candidate." : "--check-runs 0.") << "</p>";
    return h.str();
  }
  h << "<p>" << check["runs"].dump() << " runs each with the base seed " << check["seed"].dump()
    << " (no run of the tuning), "
    << (check["paired"].get<bool>() ? "paired run by run" : "as independent samples")
    << ": <a href='check/compare.html'>check/compare.html</a> has every metric.</p>"
    << "<table class='metrics'><tr><th></th><th>start</th><th>best</th></tr><tr><td>objective "
    << "<code>" << escapeXml(tune["inputs"]["objective"].get<std::string>())
    << "</code></td><td class='n'>" << numOr(check["start"]["objective"]) << "</td><td class='n'>"
    << numOr(check["best"]["objective"]) << "</td></tr>";
  for (std::size_t k = 0; k < tune["inputs"]["constraints"].size(); ++k) {
    h << "<tr><td>constraint <code>"
      << escapeXml(tune["inputs"]["constraints"][k].get<std::string>())
      << "</code> (violation, met at &lt;= 0)</td><td class='n'>"
      << numOr(check["start"]["constraints"][k]) << "</td><td class='n'>"
      << numOr(check["best"]["constraints"][k]) << "</td></tr>";
  }
  h << "<tr><td>success rate</td><td class='n'>" << numOr(check["start"]["success_rate"])
    << "</td><td class='n'>" << numOr(check["best"]["success_rate"]) << "</td></tr></table>";
  const json& d = check["success_rate_difference"];
  h << "<p>Success rate, best - start: " << num(100.0 * d["b_minus_a"].get<double>(), 4)
    << " points (95 % " << num(100.0 * d["ci95"][0].get<double>(), 4) << " to "
    << num(100.0 * d["ci95"][1].get<double>(), 4) << ", Newcombe).</p>";
  h << "<table class='metrics'><tr><th>metric</th><th>median start</th><th>median best</th>"
    << "<th>best - start</th><th>95 % interval</th><th>test</th><th>p</th></tr>";
  for (const auto& [column, m] : check["metrics"].items()) {
    h << "<tr><td>" << escapeXml(column) << "</td><td class='n'>" << numOr(m["a"]["median"])
      << "</td><td class='n'>" << numOr(m["b"]["median"]) << "</td><td class='n'>"
      << numOr(m["median_difference"]) << "</td><td class='n'>"
      << (m["median_difference_ci95"].is_array() ? numOr(m["median_difference_ci95"][0]) + " to " +
                                                       numOr(m["median_difference_ci95"][1])
                                                 : std::string("-"))
      << "</td><td>"
      << (m["test"].is_null() ? std::string("-") : escapeXml(m["test"]["name"].get<std::string>()))
      << "</td><td class='n'>"
      << (m["test"].is_null() ? std::string("-") : numOr(m["test"]["p_value"], 3)) << "</td></tr>";
  }
  h << "</table>";
  return h.str();
}

}  // namespace

std::string tuneHtml(const json& tune, const std::filesystem::path& out_dir) {
  const json& in = tune["inputs"];
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
    << "<meta name='viewport' content='width=device-width'><title>uavsim tune: "
    << escapeXml(tune["scenario"].get<std::string>()) << "</title><style>" << reportCss()
    << ".pair{display:flex;gap:10px;flex-wrap:wrap}</style></head><body><h1>uavsim tune: "
    << escapeXml(tune["scenario"].get<std::string>()) << "</h1>";
  h << "<table class='header'><tr><th>folder</th><td><code>" << escapeXml(out_dir.string())
    << "</code></td></tr><tr><th>scenario file</th><td><code>"
    << escapeXml(in["scenario_file"].get<std::string>())
    << "</code></td></tr><tr><th>--set</th><td>";
  for (const json& s : in["sets"]) h << "<code>" << escapeXml(s.get<std::string>()) << "</code> ";
  h << "</td></tr><tr><th>objective (minimised)</th><td><code>"
    << escapeXml(in["objective"].get<std::string>())
    << "</code></td></tr><tr><th>constraints</th><td>";
  for (const json& c : in["constraints"])
    h << "<code>" << escapeXml(c.get<std::string>()) << "</code> ";
  h << "</td></tr><tr><th>algorithm</th><td>" << escapeXml(in["algorithm"].get<std::string>())
    << " (NLopt), " << tune["candidates"].size() << " candidates of a budget of "
    << tune["budget"].dump() << ", stopped by " << escapeXml(tune["stop_reason"].get<std::string>())
    << "</td></tr><tr><th>runs per candidate</th><td>" << in["runs"].dump() << ", base seed "
    << in["seed"].dump() << " for every candidate (common random numbers)</td></tr>"
    << "</table>";

  const std::size_t best_index = tune["best"].get<std::size_t>();
  const json& best = tune["candidates"][best_index];
  const json& start = tune["candidates"][0];
  h << "<h2>Best candidate</h2><p>Candidate " << best_index
    << (best["feasible"].get<bool>() ? ""
                                     : " (no candidate met every constraint: the least violation)")
    << ", its batch <code>" << escapeXml(best["batch"].get<std::string>())
    << "</code>; <code>best.set</code> and <code>best.yaml</code> hold its values.</p>"
    << "<table class='metrics'><tr><th>parameter</th><th>bounds</th><th>start (candidate 0)</th>"
    << "<th>best</th></tr>";
  for (const json& p : in["params"]) {
    const std::string name = p["name"].get<std::string>();
    h << "<tr><td><code>" << escapeXml(name) << "</code></td><td class='n'>" << numOr(p["lo"])
      << " to " << numOr(p["hi"]) << (p["scale"] == "log" ? " (log)" : "") << "</td><td class='n'>"
      << numOr(start["params"][name], 8) << "</td><td class='n'>" << numOr(best["params"][name], 8)
      << "</td></tr>";
  }
  h << "<tr><td>objective</td><td></td><td class='n'>" << numOr(start["objective"])
    << "</td><td class='n'>" << numOr(best["objective"]) << "</td></tr></table>";
  h << objectivePlot(tune) << "<h2>Parameters against the objective</h2><div class='pair'>";
  for (std::size_t k = 0; k < in["params"].size(); ++k) h << parameterPlot(tune, k);
  h << "</div>" << checkSection(tune) << "</body></html>\n";
  return h.str();
}

}  // namespace uavsim::sim
