#include "sim/report/plan_json.h"

#include <algorithm>
#include <string>
#include <vector>

#include "sim/scenario/sortie_plan.h"

namespace uavsim::sim {
namespace {

nlohmann::ordered_json points(const std::vector<Eigen::Vector3d>& ps) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Eigen::Vector3d& p : ps) out.push_back({p.x(), p.y(), p.z()});
  return out;
}

nlohmann::ordered_json orNull(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void addSorties(nlohmann::ordered_json& j, const Scenario& sc, const MissionPlan& plan) {
  const Mission& m = sc.mission;
  if (m.stretch.empty()) return;
  const SortieModel& model = m.sorties.model;
  j["sortie"] = m.sortie;
  j["sortie_model"] = {{"speed_mps", model.speed_mps},
                       {"power_w", model.power_W},
                       {"endurance_s", orNull(model.endurance_s)},
                       {"endurance_wh", orNull(model.endurance_Wh)},
                       {"reserve_pct", model.reserve_pct},
                       {"usable_wh", orNull(model.usable_Wh)},
                       {"max_time_s", orNull(model.max_time_s)}};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < m.sorties.sorties.size(); ++k) {
    const Sortie& s = m.sorties.sorties[k];
    nlohmann::ordered_json towers = nlohmann::ordered_json::array();
    nlohmann::ordered_json spans = nlohmann::ordered_json::array();
    const SortieEnds ends = sortieEnds(m.stretch, s);
    for (int i = s.first_span; i <= s.last_span; ++i) {
      const StretchSpan& span = m.stretch[static_cast<std::size_t>(i)];
      // A sortie that joins or leaves a span between its towers names the towers it reaches.
      if (i == s.first_span && ends.from_tower) towers.push_back(span.from_tower);
      if (i < s.last_span || ends.to_tower) towers.push_back(span.to_tower);
      spans.push_back({{"from_tower", span.from_tower},
                       {"to_tower", span.to_tower},
                       {"lines", span.lines},
                       {"pass_m", span.length_m}});
    }
    list.push_back(
        {{"sortie", k + 1},
         {"takeoff_point",
          {{"index", s.takeoff},
           {"position", {s.takeoff_W.x(), s.takeoff_W.y(), s.takeoff_W.z()}}}},
         {"towers", towers},
         {"spans", spans},
         {"piece", ends.whole_spans() ? nlohmann::ordered_json(nullptr)
                                      : nlohmann::ordered_json{{"from_m", ends.from_m},
                                                               {"to_m", ends.to_m},
                                                               {"from_tower", ends.from_tower},
                                                               {"to_tower", ends.to_tower}}},
         {"transit_m", s.transit_m},
         {"pass_m", s.pass_m},
         {"length_m", s.length_m()},
         {"time_s", s.time_s},
         {"energy_wh", s.energy_Wh},
         {"reserve_pct", orNull(s.reserve_pct)},
         {"charge_left_pct", orNull(s.charge_left_pct)},
         {"over_time_limit", s.over_time_limit},
         {"planned", nullptr}});
    if (static_cast<int>(k) + 1 != m.sortie || !plan.found()) continue;
    double climb_m = 0.0;
    for (std::size_t i = 1; i < plan.path_W.size(); ++i) {
      climb_m += std::max(0.0, plan.path_W[i].z() - plan.path_W[i - 1].z());
    }
    const double time_s = plan.trajectory().duration_s() + sc.success.settle_time_s;
    const SortieEnergy e = sortieEnergy(sc.vehicle, model, time_s, climb_m);
    list.back()["planned"] = {{"length_m", plan.path_length_m},
                              {"time_s", time_s},
                              {"energy_wh", e.energy_Wh},
                              {"reserve_pct", orNull(e.reserve_pct)},
                              {"charge_left_pct", orNull(e.charge_left_pct)}};
  }
  j["sorties"] = std::move(list);
}

nlohmann::ordered_json planJson(const MissionPlan& plan, std::uint64_t seed) {
  nlohmann::ordered_json j;
  j["planner"] = plan.planner;
  j["found"] = plan.found();
  j["status"] = std::string(planning::toString(plan.status));
  j["path_length_m"] = plan.found() ? nlohmann::ordered_json(plan.path_length_m) : nullptr;
  j["time_ms"] = plan.time_ms;
  j["grid_ms"] = plan.grid_ms;
  j["nodes_expanded"] =
      plan.nodes_expanded ? nlohmann::ordered_json(*plan.nodes_expanded) : nullptr;
  j["iterations"] = plan.iterations ? nlohmann::ordered_json(*plan.iterations) : nullptr;
  j["seed"] = seed;
  if (plan.grid) {
    const Eigen::Vector3i& n = plan.grid->size();
    const Eigen::Vector3d& o_W = plan.grid->origin_W();
    j["grid"] = {{"size", {n.x(), n.y(), n.z()}},
                 {"resolution", plan.grid->resolution_m()},
                 {"origin", {o_W.x(), o_W.y(), o_W.z()}}};
  } else {
    j["grid"] = nullptr;
  }
  j["path"] = points(plan.grid ? plan.grid_path_W : plan.path_W);
  j["shortcut"] = points(plan.path_W);
  j["smoothed"] = points(plan.smoothed_W);
  // Waypoints and patrol: each leg's shortcut path and its times on the reference.
  if (!plan.legs.empty()) {
    nlohmann::ordered_json legs = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < plan.legs.size(); ++k) {
      const RouteLeg& l = plan.legs[k];
      legs.push_back({{"index", k},
                      {"waypoint", l.waypoint ? nlohmann::ordered_json(*l.waypoint)
                                              : nlohmann::ordered_json(nullptr)},
                      {"lap", l.lap},
                      {"target", {l.target_W.x(), l.target_W.y(), l.target_W.z()}},
                      {"arrival_s", l.arrival_s},
                      {"departure_s", l.departure_s},
                      {"through_speed_mps", orNull(l.through_speed_mps)},
                      {"stop", l.stop.empty() ? nlohmann::ordered_json(nullptr)
                                              : nlohmann::ordered_json(l.stop)},
                      {"path", points(l.path_W)}});
    }
    j["legs"] = legs;
  }
  return j;
}

}  // namespace uavsim::sim
