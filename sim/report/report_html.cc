#include "sim/report/report_html.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "sim/report/coverage_html.h"
#include "sim/report/svg_decimate.h"
#include "sim/report/svg_footprint.h"
#include "sim/report/svg_plot.h"
#include "sim/report/svg_scale.h"
#include "sim/report/version.h"
#include "sim/report/viewer_html.h"
#include "sim/scenario/sortie_plan.h"

namespace uavsim::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPlotWidth_px = 1200;
// One min-max pair per pixel column of a plot area.
constexpr std::size_t kTimeBuckets = 1120;
const char* const kFlown = "#1f77b4";
const char* const kReference = "#d62728";
const char* const kPlanned = "#ff7f0e";

std::string classColour(ObjectClass c) {
  switch (c) {
    case ObjectClass::kTower:
      return "#7b3294";
    case ObjectClass::kTree:
      return "#2e8b57";
    case ObjectClass::kBuilding:
      return "#8c6d46";
    case ObjectClass::kHill:
      return "#c4a46e";
    case ObjectClass::kLine:
      return "#444444";
    case ObjectClass::kPad:
      return "#3969ac";
    case ObjectClass::kGeneric:
      return "#888888";
  }
  return "#888888";
}

SeriesStyle line(const std::string& colour, double width = 1.5, const std::string& dash = "") {
  SeriesStyle s;
  s.stroke = colour;
  s.width_px = width;
  s.dash = dash;
  return s;
}

SeriesStyle area(const std::string& colour, double opacity, const std::string& stroke = "none") {
  SeriesStyle s;
  s.fill = colour;
  s.opacity = opacity;
  s.stroke = stroke;
  s.width_px = stroke == "none" ? 0 : 1;
  return s;
}

std::string num(double v, int digits = 4) { return escapeXml(formatNumber(v, digits)); }

std::string vec3(const Eigen::Vector3d& v) {
  return num(v.x()) + ", " + num(v.y()) + ", " + num(v.z());
}

// A time series decimated for a plot.
void addTimeSeries(SvgPlot& plot, const std::string& legend, const std::vector<double>& t,
                   const std::vector<double>& v, const SeriesStyle& style) {
  std::vector<double> x, y;
  for (std::size_t i : decimateMinMax(t, v, kTimeBuckets)) x.push_back(t[i]), y.push_back(v[i]);
  plot.addLine(legend, x, y, style);
}

// A path seen from above, simplified to `tolerance_m` (a fraction of a pixel).
void addPath(SvgPlot& plot, const std::string& legend, const std::vector<Eigen::Vector2d>& p,
             double tolerance_m, const SeriesStyle& style) {
  // Drop points closer than the tolerance first: Douglas-Peucker then sees hundreds,
  // not tens of thousands.
  std::vector<Eigen::Vector2d> thinned;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (thinned.empty() || i + 1 == p.size() || (p[i] - thinned.back()).norm() > tolerance_m) {
      thinned.push_back(p[i]);
    }
  }
  std::vector<double> x, y;
  for (std::size_t i : simplifyPolyline(thinned, tolerance_m)) {
    x.push_back(thinned[i].x()), y.push_back(thinned[i].y());
  }
  plot.addLine(legend, x, y, style);
}

struct Series {
  std::vector<double> t, tracking_error, clearance, wind_speed, s_flown;
  std::array<std::vector<double>, 4> thrust;
  std::array<std::vector<double>, 3> rpy, omega, estimate_error;  // estimate minus truth
  std::vector<double> yaw_ref, battery_v, battery_pct;
};

Series seriesOf(const FlightResult& r) {
  Series s;
  double distance = 0;
  for (std::size_t i = 0; i < r.log.size(); ++i) {
    const LogRow& row = r.log[i];
    if (i > 0 && (row.p_W - r.log[i - 1].p_W).allFinite()) {
      distance += (row.p_W - r.log[i - 1].p_W).norm();
    }
    s.t.push_back(row.t_s);
    s.tracking_error.push_back((row.p_W - row.p_ref_W).norm());
    s.clearance.push_back(row.clearance_m ? *row.clearance_m : kNaN);
    s.wind_speed.push_back(row.wind_W.norm());
    s.s_flown.push_back(distance);
    for (int k = 0; k < 4; ++k) s.thrust[k].push_back(row.thrust_N[k]);
    for (int k = 0; k < 3; ++k) {
      s.rpy[k].push_back(row.rpy_rad[k]);
      s.omega[k].push_back(row.omega_B[k]);
      s.estimate_error[k].push_back(row.p_est_W[k] - row.p_W[k]);
    }
    s.yaw_ref.push_back(row.yaw_ref_rad);
    s.battery_v.push_back(row.battery_v.value_or(kNaN));
    s.battery_pct.push_back(row.battery_remaining_pct.value_or(kNaN));
  }
  return s;
}

const char* const kAxisColours[3] = {"#1f77b4", "#ff7f0e", "#2ca02c"};

std::string attitudePlot(const Series& s) {
  SvgPlot plot("attitude", "Attitude (roll, pitch, yaw: z-y-x) and the reference's yaw", "time (s)",
               "angle (rad)", kPlotWidth_px, 300);
  const char* names[3] = {"roll", "pitch", "yaw"};
  for (int k = 0; k < 3; ++k) addTimeSeries(plot, names[k], s.t, s.rpy[k], line(kAxisColours[k]));
  addTimeSeries(plot, "yaw reference", s.t, s.yaw_ref, line(kReference, 1.2, "3 3"));
  return plot.render();
}

std::string bodyRatePlot(const Series& s) {
  SvgPlot plot("body-rates", "Body rates (body frame)", "time (s)", "rate (rad/s)", kPlotWidth_px,
               280);
  const char* names[3] = {"about x (roll)", "about y (pitch)", "about z (yaw)"};
  for (int k = 0; k < 3; ++k) {
    addTimeSeries(plot, names[k], s.t, s.omega[k], line(kAxisColours[k], 1.2));
  }
  return plot.render();
}

// The controller's position estimate against the truth (the EKF's error, per axis).
std::string estimatePlot(const FlightResult& r, const Series& s) {
  SvgPlot plot("estimate", "Position estimate minus truth (EKF)", "time (s)", "error (m)",
               kPlotWidth_px, 280);
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    addTimeSeries(plot, names[k], s.t, s.estimate_error[k], line(kAxisColours[k], 1.2));
  }
  plot.addHLine(0, "", line("#999999", 1));
  if (r.estimate_rmse_m) {
    plot.addHLine(*r.estimate_rmse_m, "RMSE " + formatNumber(*r.estimate_rmse_m, 3) + " m",
                  line("#555555", 1.2, "6 3"));
  }
  return plot.render();
}

std::string batteryPlots(const FlightResult& r, const Scenario& sc, const Series& s) {
  SvgPlot voltage("battery-voltage", "Battery voltage under load", "time (s)", "voltage (V)",
                  kPlotWidth_px, 260);
  addTimeSeries(voltage, "voltage", s.t, s.battery_v, line("#9467bd", 1.5));
  if (sc.vehicle.battery) {
    const double cutoff = sc.vehicle.battery->cells * sc.vehicle.battery->cutoff_cell_V;
    voltage.addHLine(cutoff, "cut-off " + formatNumber(cutoff, 4) + " V",
                     line(kReference, 1.2, "6 3"));
  }
  SvgPlot charge("battery-charge", "Battery state of charge", "time (s)", "charge (%)",
                 kPlotWidth_px, 240);
  charge.includeY(0);
  charge.includeY(100);
  addTimeSeries(charge, "state of charge", s.t, s.battery_pct, line("#8c564b", 1.5));
  std::string h = voltage.render() + charge.render();
  if (r.battery) {
    h += "<p>Consumed " + num(r.battery->consumed_mah) + " mAh; " + num(r.battery->remaining_pct) +
         " % left; voltage at the end " + num(r.battery->end_voltage_v) + " V, lowest " +
         num(r.battery->min_voltage_v) + " V.</p>";
  }
  return h;
}

std::string replanningSection(const ReplanningSummary& rp, const Scenario& sc) {
  std::ostringstream h;
  h << "<p>" << rp.count << " re-plans found a path in " << rp.replans.size()
    << " attempts; planning took " << num(rp.plan_time_ms_mean) << " ms on average, "
    << num(rp.plan_time_ms_max) << " ms at most (allowance "
    << num(1e3 * sc.replanning.planning_allowance_s) << " ms); the reference stalled for "
    << num(rp.stalled_s) << " s (slower than " << num(100 * ReplanningSummary::kStallFraction, 2)
    << " % of max_speed, away from the "
    << "goal).</p><table class='replans'><tr><th>check (s)</th><th>hand-over (s)</th>"
    << "<th>braking (s)</th><th>new plan from (m)</th><th>planning (ms)</th><th>late</th>"
    << "<th>found</th><th>reason</th></tr>";
  for (const Replan& p : rp.replans) {
    h << "<tr" << (p.found ? "" : " class='below'") << "><td class='n'>" << num(p.t_s)
      << "</td><td class='n'>" << num(p.handover_s) << "</td><td class='n'>" << num(p.brake_s)
      << "</td><td class='n'>" << vec3(p.start_W) << "</td><td class='n'>" << num(p.plan_time_ms)
      << "</td><td>" << (p.late ? "late" : "") << "</td><td>" << (p.found ? "yes" : "no path")
      << "</td><td>" << escapeXml(p.reason) << "</td></tr>";
  }
  h << "</table>";
  return h.str();
}

std::string mappingSection(const MappingSummary& m) {
  std::ostringstream h;
  h << "<p>" << m.scans << " scans, " << m.rays << " rays; the map holds "
    << (m.held_fraction ? num(100 * *m.held_fraction, 3) + " %" : std::string("-"))
    << " of the surface in reach (" << m.surface_cells_in_reach << " cells), "
    << (m.unknown_held_fraction ? num(100 * *m.unknown_held_fraction, 3) + " %" : std::string("-"))
    << " of the unknown objects' (" << m.unknown_surface_cells_in_reach << " cells); "
    << m.false_occupied_cells << " of its " << m.occupied_cells
    << " occupied cells are free in truth (" << m.false_occupied_beyond_one_cell
    << " farther than a cell from anything).</p>";
  if (m.unknown_objects.empty()) return h.str() + "<p>No object unknown to the planner.</p>";
  h << "<table class='detections'><tr><th>unknown object</th><th>first detected (s)</th>"
    << "<th>range then (m)</th></tr>";
  for (const DetectionSummary& d : m.unknown_objects) {
    h << "<tr" << (d.time_s ? "" : " class='below'") << "><td>" << escapeXml(d.object)
      << "</td><td class='n'>" << (d.time_s ? num(*d.time_s) : std::string("never"))
      << "</td><td class='n'>" << (d.range_m ? num(*d.range_m) : std::string("-")) << "</td></tr>";
  }
  return h.str() + "</table>";
}

std::string topView(const FlightResult& r, const Scenario& sc,
                    const std::vector<ObjectFootprint>& footprints) {
  const World& w = sc.world;
  SvgPlot plot("top-view", "Top view (x-y)", "x, east (m)", "y, north (m)", kPlotWidth_px, 820);
  plot.setEqualAspect(true);
  Eigen::AlignedBox2d box;
  if ((w.bounds.max_W - w.bounds.min_W).head<2>().minCoeff() > 0) {
    box.extend(w.bounds.min_W.head<2>()), box.extend(w.bounds.max_W.head<2>());
  }
  // Only finite points: a diverged flight ends in NaN or far away.
  const auto extend = [&](const Eigen::Vector3d& p) {
    if (p.allFinite()) box.extend(p.head<2>());
  };
  for (const LogRow& row : r.log) extend(row.p_W), extend(row.p_ref_W);
  for (const Eigen::Vector3d& p : r.planning.path_W) extend(p);
  if (!box.isEmpty() && (box.max() - box.min()).minCoeff() > 0) {
    const Eigen::Vector2d margin = 0.02 * (box.max() - box.min());
    plot.setXDomain(box.min().x() - margin.x(), box.max().x() + margin.x());
    plot.setYDomain(box.min().y() - margin.y(), box.max().y() + margin.y());
  }
  // Hills first: everything else stands on them.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < w.objects.size(); ++i) {
      const WorldObject& o = w.objects[i];
      if ((o.object_class == ObjectClass::kHill) != (pass == 0)) continue;
      const std::string colour = classColour(o.object_class);
      // Unknown objects (not in the planner's prior map) are drawn faint, in a legend entry
      // of their own.
      const std::string legend =
          std::string(objectClassName(o.object_class)) + (o.known ? "" : " (unknown)");
      if (!footprints[i].outline_W().empty()) {
        plot.addPolygon(legend, footprints[i].outline_W(),
                        area(colour, o.known ? 0.75 : 0.3, colour));
      } else if (o.object_class == ObjectClass::kHill) {
        // Contour bands: each quarter of the hill's height darkens the one below.
        const double base = w.ground_height_m.value_or(0.0), top = footprints[i].topZ();
        for (int band = 0; band < 4; ++band) {
          plot.addRects(legend, footprints[i].cells(base + (top - base) * (0.05 + 0.25 * band)),
                        area(colour, 0.35));
        }
      } else {
        plot.addRects(legend, footprints[i].cells(), area(colour, o.known ? 0.8 : 0.3));
      }
    }
  }
  for (const LandingPad& pad : w.landing_pads) {
    const Eigen::Vector2d c = pad.position_W.head<2>(), h = 0.5 * pad.size_m;
    plot.addRects("pad",
                  {Eigen::Vector4d(c.x() - h.x(), c.y() - h.y(), c.x() + h.x(), c.y() + h.y())},
                  area(classColour(ObjectClass::kPad), 0.6, classColour(ObjectClass::kPad)));
  }
  for (const PowerLine& power_line : w.power_lines) {
    for (const auto& conductor : power_line.conductor_points_W) {
      std::vector<double> x, y;
      for (const Eigen::Vector3d& p : conductor) x.push_back(p.x()), y.push_back(p.y());
      plot.addLine("power line", x, y, line("#222222", 1.2));
    }
  }
  const double span = box.isEmpty() ? 1.0 : std::max(1e-3, (box.max() - box.min()).maxCoeff());
  const double tolerance_m = 0.3 * span / 1100;  // 0.3 px
  const auto xy = [](const std::vector<Eigen::Vector3d>& p) {
    std::vector<Eigen::Vector2d> out;
    for (const Eigen::Vector3d& v : p) {
      if (v.allFinite()) out.push_back(v.head<2>());
    }
    return out;
  };
  // Moving obstacles: where they went during the flight (as flown, at the log's rows), and
  // where each was at the end.
  const auto& obstacles = sc.disturbances.dynamic_obstacles;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const DynamicObstacle& o = obstacles[k];
    const std::vector<Eigen::Vector3d> path =
        k < r.obstacle_paths.size() ? r.obstacle_paths[k].p_W : std::vector<Eigen::Vector3d>{};
    const bool bird = o.shape == DynamicObstacleShape::kSphere;
    const std::string colour = bird ? "#8c564b" : "#7f7f7f";
    addPath(plot, bird ? "bird" : "ground vehicle", xy(path), tolerance_m,
            line(colour, 1.2, "2 2"));
    if (!path.empty()) {
      plot.addMarkers("", {path.back().x()}, {path.back().y()}, MarkerShape::kCircle, 6,
                      area(colour, 1.0), {o.name + " at the end of the flight"});
    }
  }
  std::vector<Eigen::Vector3d> flown, reference;
  for (const LogRow& row : r.log) flown.push_back(row.p_W), reference.push_back(row.p_ref_W);
  if (!r.planning.path_W.empty()) {
    addPath(plot, "planned path", xy(r.planning.path_W), 0, line(kPlanned, 1.5, "8 4"));
    std::vector<double> x, y;
    for (const Eigen::Vector3d& p : r.planning.path_W) x.push_back(p.x()), y.push_back(p.y());
    plot.addMarkers("", x, y, MarkerShape::kCircle, 4, area(kPlanned, 1.0));
  }
  // Re-planning: each abandoned reference faintly, from its hand-over on, and where each
  // re-plan started (the braking's stop, from which the new plan flies).
  if (r.replanning) {
    std::vector<double> rx, ry;
    std::vector<std::string> rt;
    for (const Replan& p : r.replanning->replans) {
      if (!p.abandoned_W.empty()) {
        addPath(plot, "abandoned reference", xy(p.abandoned_W), tolerance_m,
                line("#c7c7c7", 1.2, "4 3"));
      }
      rx.push_back(p.start_W.x()), ry.push_back(p.start_W.y());
      rt.push_back(std::string(p.found ? "re-plan" : "no path") + " at " + formatNumber(p.t_s) +
                   " s, planned in " + formatNumber(p.plan_time_ms, 3) + " ms");
    }
    if (!rx.empty()) {
      plot.addMarkers("re-plan start", rx, ry, MarkerShape::kDiamond, 9,
                      area("#ff7f0e", 1.0, "#ffffff"), rt);
    }
  }
  addPath(plot, "reference", xy(reference), tolerance_m, line(kReference, 1.5, "3 3"));
  addPath(plot, "flown", xy(flown), tolerance_m, line(kFlown, 2));
  std::vector<double> cx, cy;
  std::vector<std::string> ct;
  for (const CollisionEvent& c : r.collisions) {
    cx.push_back(c.p_W.x()), cy.push_back(c.p_W.y());
    ct.push_back("collision with " + c.object + " at " + formatNumber(c.time_s) + " s, depth " +
                 formatNumber(c.depth_m) + " m");
  }
  if (!cx.empty())
    plot.addMarkers("collision", cx, cy, MarkerShape::kCross, 12, line("#e00000", 3), ct);
  if (const ObjectClearance* m = r.minClearance()) {
    const std::string text = "min clearance " + formatNumber(m->min_m, 3) + " m to " + m->name;
    plot.addMarkers("minimum clearance", {m->p_W.x()}, {m->p_W.y()}, MarkerShape::kDiamond, 12,
                    area("#000000", 1.0, "#ffffff"),
                    {text + " at " + formatNumber(m->time_s) + " s"});
    plot.addText(m->p_W.x(), m->p_W.y(), text, "#000000", 9, -9);
  }
  if (!r.log.empty()) {
    plot.addMarkers("start", {r.log.front().p_W.x()}, {r.log.front().p_W.y()}, MarkerShape::kCircle,
                    9, area("#2ca02c", 1.0, "#ffffff"));
  }
  return plot.render();
}

// Distance from p to the polyline (x-y) and the polyline's height at the nearest point.
std::pair<double, double> nearestOnPolyline(const std::vector<Eigen::Vector3d>& line,
                                            const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity(), z = kNaN;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector2d a = line[i].head<2>(), ab = line[i + 1].head<2>() - a;
    const double s =
        ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double d = (a + s * ab - p).norm();
    if (d < best) best = d, z = line[i].z() + s * (line[i + 1].z() - line[i].z());
  }
  return {best, z};
}

std::string sideView(const FlightResult& r, const Scenario& sc, const Series& s,
                     const std::vector<ObjectFootprint>& footprints) {
  const double corridor_m = planningInflation_m(sc);
  SvgPlot plot("side-view",
               "Side view: altitude along the flown path, with what lies within " +
                   formatNumber(corridor_m, 3) + " m of it (x-y)",
               "distance flown (m)", "altitude z (m)", kPlotWidth_px, 360);
  const double ground = sc.world.ground_height_m.value_or(0.0);
  plot.includeY(ground);
  if (r.log.empty()) return plot.render();
  // Stations evenly spaced along the path: about two per pixel column.
  std::vector<std::size_t> stations;
  const double total = s.s_flown.back();
  const double spacing = std::max(total / 600, 1e-9);  // a hover has hardly any distance
  for (std::size_t i = 0; i < r.log.size(); ++i) {
    if (stations.empty() || i + 1 == r.log.size() ||
        s.s_flown[i] - s.s_flown[stations.back()] >= spacing) {
      stations.push_back(i);
    }
  }
  for (std::size_t o = 0; o < sc.world.objects.size(); ++o) {
    const WorldObject& object = sc.world.objects[o];
    // One filled profile per stretch of the path the object is under.
    std::vector<Eigen::Vector2d> profile;
    const auto flush = [&] {
      if (!profile.empty()) {
        const Eigen::Vector2d first = profile.front();
        if (profile.size() == 1) profile.emplace_back(first.x() + 0.5 * spacing, first.y());
        profile.emplace_back(profile.back().x(), ground);
        profile.emplace_back(first.x(), ground);
        const std::string colour = classColour(object.object_class);
        plot.addPolygon(objectClassName(object.object_class), profile, area(colour, 0.7, colour));
      }
      profile.clear();
    };
    for (std::size_t i : stations) {
      const std::optional<double> top = footprints[o].topNear(r.log[i].p_W.head<2>(), corridor_m);
      if (top) {
        profile.emplace_back(s.s_flown[i], *top);
      } else {
        flush();
      }
    }
    flush();
  }
  std::vector<double> lx, lz;
  for (const PowerLine& power_line : sc.world.power_lines) {
    for (const auto& conductor : power_line.conductor_points_W) {
      for (std::size_t i : stations) {
        const auto [d, z] = nearestOnPolyline(conductor, r.log[i].p_W.head<2>());
        if (d <= corridor_m) lx.push_back(s.s_flown[i]), lz.push_back(z);
      }
    }
  }
  if (!lx.empty())
    plot.addMarkers("power line", lx, lz, MarkerShape::kCircle, 4, area("#222222", 1.0));
  std::vector<double> x, z, z_ref;
  for (std::size_t i : stations) {
    x.push_back(s.s_flown[i]), z.push_back(r.log[i].p_W.z()), z_ref.push_back(r.log[i].p_ref_W.z());
  }
  plot.addLine("reference z", x, z_ref, line(kReference, 1.5, "3 3"));
  plot.addLine("flown z", x, z, line(kFlown, 2));
  plot.addHLine(ground, "ground", line("#6b4f2a", 1.5));
  return plot.render();
}

std::string trackingPlot(const FlightResult& r, const Series& s) {
  SvgPlot plot("tracking-error", "Tracking error |p - p_ref|", "time (s)", "error (m)",
               kPlotWidth_px, 300);
  plot.includeY(0);
  addTimeSeries(plot, "tracking error", s.t, s.tracking_error, line(kFlown));
  plot.addHLine(r.tracking_mean_m, "mean " + formatNumber(r.tracking_mean_m, 3) + " m",
                line("#2ca02c", 1.2, "6 3"));
  plot.addHLine(r.tracking_max_m, "max " + formatNumber(r.tracking_max_m, 3) + " m",
                line(kReference, 1.2, "6 3"));
  if (!s.t.empty()) {
    const std::size_t k = std::max_element(s.tracking_error.begin(), s.tracking_error.end()) -
                          s.tracking_error.begin();
    plot.addMarkers(
        "largest logged error", {s.t[k]}, {s.tracking_error[k]}, MarkerShape::kDiamond, 11,
        area(kReference, 1.0, "#ffffff"),
        {formatNumber(s.tracking_error[k], 3) + " m at " + formatNumber(s.t[k]) + " s"});
  }
  return plot.render();
}

std::string clearancePlot(const FlightResult& r, const Scenario& sc, const Series& s) {
  SvgPlot plot("clearance", "Clearance to the nearest object", "time (s)", "clearance (m)",
               kPlotWidth_px, 300);
  plot.includeY(0);
  addTimeSeries(plot, "clearance", s.t, s.clearance, line(kFlown));
  plot.addHLine(sc.success.min_clearance_m,
                "success.min_clearance " + formatNumber(sc.success.min_clearance_m, 3) + " m",
                line(kReference, 1.5, "6 3"));
  if (const ObjectClearance* m = r.minClearance()) {
    const std::string text = "min " + formatNumber(m->min_m, 3) + " m to " + m->name + " at " +
                             formatNumber(m->time_s) + " s";
    plot.addMarkers("minimum", {m->time_s}, {m->min_m}, MarkerShape::kDiamond, 11,
                    area("#000000", 1.0, "#ffffff"), {text});
    plot.addText(m->time_s, m->min_m, text, "#000000", 9, -9);
  }
  for (const CollisionEvent& c : r.collisions) {
    plot.addMarkers("collision", {c.time_s}, {0.0}, MarkerShape::kCross, 12, line("#e00000", 3),
                    {"collision with " + c.object + " at " + formatNumber(c.time_s) + " s"});
  }
  return plot.render();
}

std::string thrustPlot(const Scenario& sc, const Series& s) {
  SvgPlot plot("thrust", "Rotor thrusts", "time (s)", "thrust (N)", kPlotWidth_px, 300);
  plot.includeY(0);
  const char* colours[4] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd"};
  for (int k = 0; k < 4; ++k) {
    addTimeSeries(plot, "rotor " + std::to_string(k + 1), s.t, s.thrust[k], line(colours[k], 1.2));
  }
  plot.addHLine(sc.vehicle.max_rotor_thrust_N,
                "max rotor thrust " + formatNumber(sc.vehicle.max_rotor_thrust_N) + " N",
                line("#555555", 1.2, "6 3"));
  return plot.render();
}

std::string windPlot(const Series& s) {
  SvgPlot plot("wind", "Wind speed at the vehicle", "time (s)", "speed (m/s)", kPlotWidth_px, 260);
  plot.includeY(0);
  addTimeSeries(plot, "|wind|", s.t, s.wind_speed, line("#17becf", 1.5));
  return plot.render();
}

// The last seconds before touchdown (or the end of the log): error against the reference.
std::string landingPlot(const FlightResult& r) {
  SvgPlot plot("landing", "Landing: the last 5 s before touchdown, error against the reference",
               "time (s)", "error (m)", kPlotWidth_px, 300);
  std::vector<double> t, horizontal, vertical;
  const double end = r.landing && r.landing->touchdown_time_s ? *r.landing->touchdown_time_s
                     : r.log.empty()                          ? 0.0
                                                              : r.log.back().t_s;
  for (const LogRow& row : r.log) {
    if (row.t_s < end - 5.0 || row.t_s > end) continue;
    const Eigen::Vector3d e = row.p_W - row.p_ref_W;
    t.push_back(row.t_s), horizontal.push_back(e.head<2>().norm()), vertical.push_back(e.z());
  }
  plot.includeY(0);
  std::string h = "horizontal |e_xy|", v = "vertical e_z";
  if (r.final_horizontal_rmse_m)
    h += " (RMSE " + formatNumber(*r.final_horizontal_rmse_m, 3) + " m)";
  if (r.final_vertical_rmse_m) v += " (RMSE " + formatNumber(*r.final_vertical_rmse_m, 3) + " m)";
  addTimeSeries(plot, h, t, horizontal, line(kFlown, 2));
  addTimeSeries(plot, v, t, vertical, line(kPlanned, 2));
  plot.addHLine(0, "", line("#999999", 1));
  return plot.render();
}

}  // namespace

std::string htmlEscape(const std::string& text) { return escapeXml(text); }

const char* reportCss() {
  return "body{font-family:sans-serif;margin:16px auto;max-width:1220px;color:#222}"
         "table{border-collapse:collapse;margin:6px 0 14px}"
         "th,td{border:1px solid #ccc;padding:3px 8px;text-align:left}"
         "th{background:#f0f0f0}td.n{text-align:right;font-variant-numeric:tabular-nums}"
         ".ok{color:#2a7d2a;font-weight:bold}.fail{color:#b22222;font-weight:bold}"
         "code{background:#f4f4f4;padding:2px 4px;word-break:break-all}"
         "svg.plot{display:block;margin:8px 0 18px;max-width:100%;height:auto}"
         "h2{margin:22px 0 6px;border-bottom:1px solid #ddd}"
         ".below{color:#b22222}.flown{font-weight:bold;background:#eef6ee}";
}

std::string reportHtml(const FlightResult& r, const Scenario& sc, const std::string& command,
                       const std::string& scene_glb) {
  std::ostringstream h;
  const Series s = seriesOf(r);
  std::vector<ObjectFootprint> footprints;
  for (const WorldObject& o : sc.world.objects) footprints.emplace_back(o);

  const std::string outcome =
      r.success ? "success"
                : "failure: " + std::string(failureName(r.failure)) +
                      (r.failure_detail.empty() ? "" : " (" + r.failure_detail + ")");
  h << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
    << "<meta name='viewport' content='width=device-width'><title>uavsim run: "
    << escapeXml(r.scenario) << "</title><style>" << reportCss() << "</style></head><body>"
    << "<h1>uavsim run: " << escapeXml(r.scenario) << "</h1><table class='header'>"
    << "<tr><th>scenario</th><td>" << escapeXml(sc.name) << " (" << escapeXml(sc.file)
    << ")</td></tr><tr><th>world</th><td>" << escapeXml(sc.world.name) << " ("
    << escapeXml(sc.world.file) << ")</td></tr><tr><th>seed</th><td>" << r.seed
    << "</td></tr><tr><th>outcome</th><td class='" << (r.success ? "ok" : "fail") << "'>"
    << escapeXml(outcome) << "</td></tr><tr><th>reproduce</th><td><code>" << escapeXml(command)
    << "</code></td></tr><tr><th>uavsim</th><td>" << escapeXml(version()) << " ("
    << escapeXml(gitCommit()) << ")</td></tr>";
  if (sc.world.geo) {
    h << "<tr><th>map data</th><td>" << escapeXml(sc.world.geo->attribution) << "; "
      << escapeXml(sc.world.geo->source) << "</td></tr>";
  }
  h << "</table>";

  h << "<h2>Summary</h2><table class='summary'>";
  const auto row = [&](const std::string& key, const std::string& escaped_value) {
    h << "<tr><th>" << escapeXml(key) << "</th><td>" << escaped_value << "</td></tr>";
  };
  row("planner", escapeXml(r.planning.planner) + ", " + num(r.planning.time_ms) + " ms" +
                     (r.planning.nodes_expanded
                          ? ", " + std::to_string(*r.planning.nodes_expanded) + " nodes expanded"
                          : std::string()));
  row("path length planned / flown (m)",
      num(r.planning.path_length_m) + " / " + (s.s_flown.empty() ? "0" : num(s.s_flown.back())));
  row("simulated time (s)",
      num(r.sim_time_s) + " (real-time factor " + num(r.real_time_factor) + ")");
  row("tracking error mean / RMSE / max (m)",
      num(r.tracking_mean_m) + " / " + num(r.tracking_rmse_m) + " / " + num(r.tracking_max_m));
  if (r.final_horizontal_rmse_m || r.final_vertical_rmse_m) {
    row("final 2 s horizontal / vertical RMSE (m)",
        (r.final_horizontal_rmse_m ? num(*r.final_horizontal_rmse_m) : "-") + " / " +
            (r.final_vertical_rmse_m ? num(*r.final_vertical_rmse_m) : "-"));
  }
  if (r.landing) {
    const LandingSummary& l = *r.landing;
    row("touchdown on " + l.pad, l.touchdown_time_s
                                     ? "at " + num(*l.touchdown_time_s) + " s, " +
                                           num(*l.touchdown_speed_mps) + " m/s (limit " +
                                           num(sc.success.max_touchdown_speed_mps) + "), " +
                                           num(*l.position_error_m) + " m from the centre" +
                                           (l.on_pad ? "" : ", off the pad")
                                     : std::string("none"));
  }
  if (r.estimate_rmse_m) row("EKF position error RMSE (m)", num(*r.estimate_rmse_m));
  row("yaw RMSE (rad)", num(r.yaw_rmse_rad));
  row("jerk mean / max (m/s^3)", num(r.mean_jerk_mps3) + " / " + num(r.max_jerk_mps3));
  row("energy (Wh)", num(r.energy_wh));
  if (const ObjectClearance* c = r.minClearance()) {
    row("minimum clearance (m)", num(c->min_m) + " to " + escapeXml(c->name) + " at " +
                                     num(c->time_s) + " s (threshold " +
                                     num(sc.success.min_clearance_m) + ")");
  }
  row("collisions", std::to_string(r.collisions.size()));
  row("control step mean / max (us)",
      num(r.control_step_us_mean) + " / " + num(r.control_step_us_max));
  const VehicleParams& v = sc.vehicle;
  row("vehicle", escapeXml(v.preset) + ": " + num(v.mass_kg) + " kg, arm " + num(v.arm_length_m) +
                     " m, rotor radius " + num(v.rotor_radius_m) + " m, max rotor thrust " +
                     num(v.max_rotor_thrust_N) + " N, battery " +
                     (v.battery ? std::to_string(v.battery->cells) + "S " +
                                      num(1000.0 * v.battery->capacity_Ah) + " mAh"
                                : std::string("none")));
  if (r.route && r.route->returned_home) {
    row("returned home", "at " + num(*r.route->return_t_s) + " s, " +
                             num(*r.route->return_charge_pct) + " % charge, after " +
                             std::to_string(r.route->legs_done) + " legs");
  }
  h << "</table>";
  if (r.route && !r.route->legs.empty()) {
    // Each leg flown (docs/planning.md, "Waypoints and patrols").
    h << "<h2>Legs</h2><table class='clearance'><tr><th>leg</th><th>waypoint</th><th>lap</th>"
      << "<th>target (m)</th><th>reached at (s)</th><th>closest (m)</th><th>tolerance (m)</th>"
      << "<th>dwell asked / flown (s)</th></tr>";
    for (const LegResult& l : r.route->legs) {
      if (!l.started) continue;
      h << "<tr" << (l.reached || l.interrupted ? "" : " class='below'") << "><td>" << l.index
        << "</td><td>" << (l.waypoint ? std::to_string(*l.waypoint) : std::string("home"))
        << "</td><td class='n'>" << l.lap << "</td><td class='n'>" << vec3(l.target_W)
        << "</td><td class='n'>"
        << (l.reached_t_s ? num(*l.reached_t_s) : std::string(l.interrupted ? "broken off" : "-"))
        << "</td><td class='n'>" << (l.closest_m ? num(*l.closest_m) : "-") << "</td><td class='n'>"
        << num(l.tolerance_m) << "</td><td class='n'>" << num(l.dwell_s) << " / "
        << num(l.dwell_done_s) << "</td></tr>";
    }
    h << "</table>";
  }
  if (!sc.mission.stretch.empty()) {
    // The stretch's sorties (docs/osm.md, "Sorties"), the flown one marked.
    const SortieModel& model = sc.mission.sorties.model;
    h << "<h2>Sorties</h2><p>The stretch in " << sc.mission.sorties.sorties.size() << " sorties at "
      << num(model.speed_mps) << " m/s, " << num(model.power_W) << " W";
    if (model.endurance_Wh) {
      h << "; the pack gives " << num(*model.endurance_Wh) << " Wh (" << num(*model.endurance_s)
        << " s) at that power, a sortie may use " << num(*model.usable_Wh) << " Wh (reserve "
        << num(model.reserve_pct) << " %)";
    }
    h << ". This flight is sortie " << sc.mission.sortie << ".</p><table class='sorties'><tr>"
      << "<th>sortie</th><th>take-off point (m)</th><th>towers</th><th>spans</th>"
      << "<th>length (m)</th><th>time (s)</th><th>energy (Wh)</th><th>reserve left (%)</th></tr>";
    for (std::size_t k = 0; k < sc.mission.sorties.sorties.size(); ++k) {
      const Sortie& o = sc.mission.sorties.sorties[k];
      const StretchSpan& first = sc.mission.stretch[static_cast<std::size_t>(o.first_span)];
      const StretchSpan& last = sc.mission.stretch[static_cast<std::size_t>(o.last_span)];
      h << "<tr" << (static_cast<int>(k) + 1 == sc.mission.sortie ? " class='flown'" : "")
        << "><td>" << k + 1 << "</td><td class='n'>" << vec3(o.takeoff_W) << "</td><td>"
        << escapeXml(first.from_tower) << " to " << escapeXml(last.to_tower);
      const SortieEnds ends = sortieEnds(sc.mission.stretch, o);
      if (!ends.whole_spans()) {
        h << " (from " << num(ends.from_m) << " m along the first span to " << num(ends.to_m)
          << " m along the last)";
      }
      h << "</td><td class='n'>" << o.last_span - o.first_span + 1 << "</td><td class='n'>"
        << num(o.length_m()) << "</td><td class='n'>" << num(o.time_s) << "</td><td class='n'>"
        << num(o.energy_Wh) << "</td><td class='n'>" << (o.reserve_pct ? num(*o.reserve_pct) : "-")
        << (o.over_time_limit ? " (outlasts the time limit)" : "") << "</td></tr>";
    }
    h << "</table>";
  }
  if (!scene_glb.empty()) h << viewerSection("3D view", scene_glb, true);
  if (r.inspection) h << coverageSection(*r.inspection, sc);

  h << "<h2>Top view</h2>" << topView(r, sc, footprints) << "<h2>Side view</h2>"
    << sideView(r, sc, s, footprints) << "<h2>Tracking</h2>" << trackingPlot(r, s)
    << "<h2>Clearance</h2>" << clearancePlot(r, sc, s) << "<h2>Rotor thrusts and wind</h2>"
    << thrustPlot(sc, s) << windPlot(s) << "<h2>Attitude and body rates</h2>" << attitudePlot(s)
    << bodyRatePlot(s);
  if (sc.controller.estimator == Estimator::kEkf) {
    h << "<h2>Estimate against the truth</h2>" << estimatePlot(r, s);
  }
  if (r.battery) h << "<h2>Battery</h2>" << batteryPlots(r, sc, s);
  if (r.replanning) h << "<h2>Re-planning</h2>" << replanningSection(*r.replanning, sc);
  if (r.mapping) h << "<h2>Mapping</h2>" << mappingSection(*r.mapping);
  if (sc.mission.type == MissionType::kLand) h << "<h2>Landing</h2>" << landingPlot(r);

  if (r.sortie) {
    // Each span of the sortie: the least clearance to any of its phases.
    const Sortie& o = sc.mission.sorties.sorties[static_cast<std::size_t>(sc.mission.sortie - 1)];
    h << "<h2>Clearance per span</h2><table class='clearance'><tr><th>span</th><th>nearest "
      << "phase</th><th>minimum clearance (m)</th><th>time (s)</th></tr>";
    for (int k = o.first_span; k <= o.last_span; ++k) {
      const StretchSpan& span = sc.mission.stretch[static_cast<std::size_t>(k)];
      const ObjectClearance* least = nullptr;
      for (const ObjectClearance& c : r.clearance_per_object) {
        if (std::find(span.lines.begin(), span.lines.end(), c.name) == span.lines.end()) continue;
        if (!least || c.min_m < least->min_m) least = &c;
      }
      if (!least) continue;
      h << "<tr" << (least->min_m < sc.success.min_clearance_m ? " class='below'" : "") << "><td>"
        << escapeXml(span.from_tower) << " to " << escapeXml(span.to_tower) << "</td><td>"
        << escapeXml(least->name) << "</td><td class='n'>" << num(least->min_m)
        << "</td><td class='n'>" << num(least->time_s) << "</td></tr>";
    }
    h << "</table>";
  }
  h << "<h2>Clearance per object</h2><table class='clearance'><tr><th>object</th><th>class</th>"
    << "<th>minimum clearance (m)</th><th>time (s)</th><th>vehicle position (m)</th></tr>";
  std::vector<const ObjectClearance*> sorted;
  for (const ObjectClearance& c : r.clearance_per_object) sorted.push_back(&c);
  std::stable_sort(
      sorted.begin(), sorted.end(),
      [](const ObjectClearance* a, const ObjectClearance* b) { return a->min_m < b->min_m; });
  for (const ObjectClearance* c : sorted) {
    const bool below = c->min_m < sc.success.min_clearance_m;
    h << "<tr" << (below ? " class='below'" : "") << "><td>" << escapeXml(c->name) << "</td><td>"
      << escapeXml(c->object_class) << (c->known ? "" : " (unknown to the planner)")
      << "</td><td class='n'>" << num(c->min_m) << "</td><td class='n'>" << num(c->time_s)
      << "</td><td class='n'>" << vec3(c->p_W) << "</td></tr>";
  }
  h << "</table><h2>Collisions</h2>";
  if (r.collisions.empty()) {
    h << "<p>None.</p>";
  } else {
    h << "<table class='collisions'><tr><th>object</th><th>time (s)</th><th>contact point (m)</th>"
      << "<th>depth (m)</th></tr>";
    for (const CollisionEvent& c : r.collisions) {
      h << "<tr><td>" << escapeXml(c.object) << "</td><td class='n'>" << num(c.time_s)
        << "</td><td class='n'>" << vec3(c.p_W) << "</td><td class='n'>" << num(c.depth_m)
        << "</td></tr>";
    }
    h << "</table>";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace uavsim::sim
