#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "planning/occupancy_grid.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/flight_result.h"
#include "sim/flight/rate_clock.h"
#include "sim/mapping/online_map.h"
#include "sim/physics/ray_caster.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/range_sensor.h"
#include "sim/world/world_range.h"

namespace uavsim::sim {

// Stage "map": the range sensor (disturbances.sensors.range) and the online map it feeds.
// Scan k is taken at the first physics step with t_s >= k / rate_hz (RateClock's rate in Hz:
// 1e-9 s tolerance; a step that passes several takes one). The beams are cast from the TRUE sensor
// pose against the real world (every object, known or not, the lines, the pads, the ground, the
// moving obstacles at their poses), measured with the sensor's noise and dropout, and the returns,
// expressed in the sensor frame, are carried into the world with the ESTIMATED pose: estimator
// error smears the map as it would a real one. Returns from the ground are not mapped as occupied
// (the ground is the planners' prior; they clear the space up to it). Reads d.t_s, d.x, d.estimate
// and d.obstacle_poses_W; writes its map.
class MappingStage {
 public:
  // The scenario must have a range sensor. Reads the world model's range scene and its
  // voxelisations at the planner's resolution (the whole world, the truth the map is scored
  // against; and its known part, the map's prior).
  explicit MappingStage(const FlightModel& model);

  // A scan, when one is due at d.t_s.
  void sense(const FlightModel& model, const FlightData& d);

  const OnlineMap& map() const { return map_; }
  // The returns of the latest scan, in beam order; empty before the first.
  const std::vector<RangeReturn>& lastScan() const { return returns_; }
  // The map's quality against the true world (MappingSummary).
  MappingSummary summary() const;

 private:
  void scan(const FlightData& d);

  const Scenario& s_;
  RangeSensor sensor_;
  RayCaster caster_;
  std::vector<int> moving_ids_;           // the moving obstacles' shapes in caster_
  const planning::OccupancyGrid& truth_;  // the whole world voxelised on the planning grid
  OnlineMap map_;
  RateClock scan_clock_;
  std::int64_t scans_ = 0;
  double scan_time_s_ = 0.0;
  std::vector<Eigen::Vector3d> origins_W_;  // true sensor positions of the scans, thinned
  std::vector<std::optional<std::pair<double, double>>> detected_;  // per object: time, range
  // Scratch of one scan.
  std::vector<Eigen::Vector3d> dirs_W_;
  std::vector<RayHit> hits_;
  std::vector<double> true_range_m_;
  std::vector<RangeReturn> returns_;
  std::vector<Eigen::Vector3d> ends_W_;
  std::vector<std::uint8_t> is_hit_;
};

}  // namespace uavsim::sim
