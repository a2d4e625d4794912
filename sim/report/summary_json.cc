#include "sim/report/summary_json.h"

#include "sim/report/version.h"

namespace uavsim::sim {
namespace {

nlohmann::ordered_json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

template <class T>
nlohmann::ordered_json orNull(const std::optional<T>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json summaryJson(const FlightResult& r) {
  using json = nlohmann::ordered_json;
  json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["success"] = r.success;
  j["failure"] = r.failure == Failure::kNone ? json(nullptr) : json(failureName(r.failure));
  j["planning"] = {{"planner", r.planning.planner},
                   {"time_ms", r.planning.time_ms},
                   {"nodes_expanded", orNull(r.planning.nodes_expanded)},
                   {"path_length_m", r.planning.path_length_m},
                   {"iterations", orNull(r.planning.iterations)}};
  j["flight"] = {{"sim_time_s", r.sim_time_s},
                 {"wall_time_s", r.wall_time_s},
                 {"real_time_factor", r.real_time_factor},
                 {"energy_wh", r.energy_wh},
                 {"max_jerk_mps3", r.max_jerk_mps3},
                 {"mean_jerk_mps3", r.mean_jerk_mps3}};
  j["tracking"] = {{"mean_m", r.tracking_mean_m},
                   {"rmse_m", r.tracking_rmse_m},
                   {"max_m", r.tracking_max_m},
                   {"final_horizontal_rmse_m", orNull(r.final_horizontal_rmse_m)},
                   {"final_vertical_rmse_m", orNull(r.final_vertical_rmse_m)},
                   {"yaw_rmse_rad", r.yaw_rmse_rad},
                   // beyond the contract: how far the controller's estimate was from the truth
                   {"estimate_rmse_m", orNull(r.estimate_rmse_m)}};
  json per_object = json::array();
  for (const ObjectClearance& c : r.clearance_per_object) {
    per_object.push_back(
        {{"name", c.name}, {"class", c.object_class}, {"min_m", c.min_m}, {"time_s", c.time_s}});
  }
  const ObjectClearance* closest = r.minClearance();
  j["clearance"] = {{"min_m", closest ? json(closest->min_m) : json(nullptr)},
                    {"min_object", closest ? json(closest->name) : json(nullptr)},
                    {"min_time_s", closest ? json(closest->time_s) : json(nullptr)},
                    {"per_object", per_object}};
  json collisions = json::array();
  for (const CollisionEvent& c : r.collisions) {
    collisions.push_back({{"object", c.object},
                          {"time_s", c.time_s},
                          {"position", vec(c.p_W)},
                          {"depth_m", c.depth_m}});
  }
  j["collisions"] = collisions;
  if (r.landing) {
    j["landing"] = {{"pad", r.landing->pad},
                    {"touchdown_time_s", orNull(r.landing->touchdown_time_s)},
                    {"touchdown_speed_mps", orNull(r.landing->touchdown_speed_mps)},
                    {"position_error_m", orNull(r.landing->position_error_m)},
                    // beyond the contract: the error's x and y (the batch report plots them)
                    {"offset_x_m", r.landing->offset_m ? json(r.landing->offset_m->x()) : json()},
                    {"offset_y_m", r.landing->offset_m ? json(r.landing->offset_m->y()) : json()}};
  } else {
    j["landing"] = nullptr;
  }
  if (r.battery) {
    j["battery"] = {{"consumed_mah", r.battery->consumed_mah},
                    {"end_voltage_v", r.battery->end_voltage_v},
                    {"min_voltage_v", r.battery->min_voltage_v},
                    {"remaining_pct", r.battery->remaining_pct}};
  } else {
    j["battery"] = nullptr;
  }
  j["control"] = {{"step_time_us_mean", r.control_step_us_mean},
                  {"step_time_us_max", r.control_step_us_max}};
  if (r.qp) {
    j["control"]["qp_solve_us_mean"] = r.qp->solve_us_mean;
    j["control"]["qp_solve_us_max"] = r.qp->solve_us_max;
    j["control"]["qp_fallbacks"] = r.qp->fallbacks;
  }
  // Beyond the contract: the build that made the result and the layout of this file.
  j["uavsim"] = {{"version", version()},
                 {"git_commit", gitCommit()},
                 {"schema_version", kSummarySchemaVersion}};
  return j;
}

}  // namespace uavsim::sim
