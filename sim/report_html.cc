#include "sim/report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace uavsim::sim {
namespace {

std::string num(double v, int digits = 4) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// One panel: a quantity against time, flown (solid) and reference (dashed).
std::string positionPanel(const FlightResult& r, int axis, const char* label) {
  const double width = 1100, height = 220, left = 70, right = 20, top = 20, bottom = 40;
  double t_max = 0, lo = 1e300, hi = -1e300;
  for (const LogRow& row : r.log) {
    t_max = std::max(t_max, row.t_s);
    lo = std::min({lo, row.p_W[axis], row.p_ref_W[axis]});
    hi = std::max({hi, row.p_W[axis], row.p_ref_W[axis]});
  }
  if (r.log.empty()) lo = 0, hi = 1;
  if (hi - lo < 1e-6) lo -= 0.5, hi += 0.5;
  if (t_max <= 0) t_max = 1;
  const double pad = 0.05 * (hi - lo);
  lo -= pad, hi += pad;
  const auto X = [&](double t) { return left + (width - left - right) * t / t_max; };
  const auto Y = [&](double v) { return top + (height - top - bottom) * (hi - v) / (hi - lo); };
  // Enough points for the eye; long flights are decimated.
  const std::size_t stride = std::max<std::size_t>(1, r.log.size() / 1500);
  std::string flown, ref;
  for (std::size_t i = 0; i < r.log.size(); i += stride) {
    const LogRow& row = r.log[i];
    flown += num(X(row.t_s), 6) + "," + num(Y(row.p_W[axis]), 6) + " ";
    ref += num(X(row.t_s), 6) + "," + num(Y(row.p_ref_W[axis]), 6) + " ";
  }
  std::ostringstream s;
  s << "<svg width='" << width << "' height='" << height << "' viewBox='0 0 " << width << " "
    << height << "' xmlns='http://www.w3.org/2000/svg' font-family='sans-serif' font-size='12'>"
    << "<rect x='" << left << "' y='" << top << "' width='" << width - left - right << "' height='"
    << height - top - bottom << "' fill='#fafafa' stroke='#888'/>";
  for (int k = 0; k <= 4; ++k) {
    const double v = lo + (hi - lo) * k / 4.0, t = t_max * k / 4.0;
    s << "<text x='" << left - 6 << "' y='" << Y(v) + 4 << "' text-anchor='end'>" << num(v)
      << "</text><text x='" << X(t) << "' y='" << height - bottom + 16 << "' text-anchor='middle'>"
      << num(t) << "</text>";
  }
  s << "<text x='" << (left + width - right) / 2 << "' y='" << height - 4
    << "' text-anchor='middle'>time (s)</text>"
    << "<text x='16' y='" << (top + height - bottom) / 2 << "' transform='rotate(-90 16 "
    << (top + height - bottom) / 2 << ")' text-anchor='middle'>" << label << " (m)</text>"
    << "<polyline fill='none' stroke='#d62728' stroke-dasharray='6 4' stroke-width='1.5' points='"
    << ref << "'/><polyline fill='none' stroke='#1f77b4' stroke-width='1.5' points='" << flown
    << "'/>"
    << "<text x='" << width - right - 150 << "' y='" << top + 16
    << "' fill='#1f77b4'>flown</text><text x='" << width - right - 90 << "' y='" << top + 16
    << "' fill='#d62728'>reference</text></svg>";
  return s.str();
}

}  // namespace

std::string htmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string reportHtml(const FlightResult& r, const Scenario& sc, const std::string& command) {
  std::ostringstream h;
  const auto row = [&](const std::string& key, const std::string& value) {
    h << "<tr><th>" << htmlEscape(key) << "</th><td>" << htmlEscape(value) << "</td></tr>";
  };
  h << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>uavsim: " << htmlEscape(r.scenario)
    << "</title><style>body{font-family:sans-serif;margin:20px;"
    << "max-width:1160px}table{border-collapse:collapse}th,td{border:1px solid #ccc;"
    << "padding:3px 8px;text-align:left}th{background:#f0f0f0}.ok{color:#2a7d2a}"
    << ".fail{color:#b22}</style></head><body><h1>uavsim run: " << htmlEscape(r.scenario)
    << "</h1><p class='" << (r.success ? "ok'>success" : "fail'>failure: ")
    << (r.success ? ""
                  : htmlEscape(std::string(failureName(r.failure)) + " (" + r.failure_detail + ")"))
    << "</p><p>Reproduce: <code>" << htmlEscape(command) << "</code></p><h2>Summary</h2><table>";
  row("world", sc.world.name + " (" + sc.world.file + ")");
  row("seed", std::to_string(r.seed));
  row("planner", r.planning.planner);
  row("path length (m)", num(r.planning.path_length_m));
  row("simulated time (s)", num(r.sim_time_s));
  row("real-time factor", num(r.real_time_factor));
  row("tracking error mean / RMSE / max (m)",
      num(r.tracking_mean_m) + " / " + num(r.tracking_rmse_m) + " / " + num(r.tracking_max_m));
  row("yaw RMSE (rad)", num(r.yaw_rmse_rad));
  row("jerk mean / max (m/s^3)", num(r.mean_jerk_mps3) + " / " + num(r.max_jerk_mps3));
  row("energy (Wh)", num(r.energy_wh));
  if (const ObjectClearance* c = r.minClearance()) {
    row("minimum clearance (m)", num(c->min_m) + " to " + c->name + " at " + num(c->time_s) + " s");
  }
  row("collisions", std::to_string(r.collisions.size()));
  row("control step mean / max (us)",
      num(r.control_step_us_mean) + " / " + num(r.control_step_us_max));
  h << "</table>";
  if (!r.collisions.empty()) {
    h << "<h2>Collisions</h2><table><tr><th>object</th><th>time (s)</th><th>position (m)</th>"
      << "<th>depth (m)</th></tr>";
    for (const CollisionEvent& c : r.collisions) {
      h << "<tr><td>" << htmlEscape(c.object) << "</td><td>" << num(c.time_s) << "</td><td>"
        << num(c.p_W.x()) << ", " << num(c.p_W.y()) << ", " << num(c.p_W.z()) << "</td><td>"
        << num(c.depth_m) << "</td></tr>";
    }
    h << "</table>";
  }
  h << "<h2>Position against reference</h2>";
  const char* labels[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis)
    h << "<div>" << positionPanel(r, axis, labels[axis]) << "</div>";
  h << "</body></html>\n";
  return h.str();
}

}  // namespace uavsim::sim
