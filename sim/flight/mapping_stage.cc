#include "sim/flight/mapping_stage.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "sim/base/random_streams.h"

namespace uavsim::sim {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q_WB.normalized().toRotationMatrix();
  X.translation() = p_W;
  return X;
}

// Whether an occupied cell has a face towards a free cell of the grid.
bool onSurface(const planning::OccupancyGrid& g, const Eigen::Vector3i& c) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int side : {-1, 1}) {
      Eigen::Vector3i n = c;
      n[axis] += side;
      if (g.contains(n) && !g.occupied(n)) return true;
    }
  }
  return false;
}

bool nearOccupied(const planning::OccupancyGrid& g, const Eigen::Vector3i& c) {
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
        if (g.contains(n) && g.occupied(n)) return true;
      }
    }
  }
  return false;
}

}  // namespace

MappingStage::MappingStage(const FlightModel& model)
    : s_(model.scenario),
      sensor_(*s_.disturbances.sensors.range, streamSeed(s_.sim.seed, streams::kRange)),
      caster_(worldCaster(s_.world, sensor_.params(),
                          &model.world->rangeScene(wireModelOf(sensor_.params())))),
      truth_(model.world->occupancy(s_.planner.resolution_m)),
      // What the first plan knew: the world's known objects (planMission's prior).
      map_(model.world->knownOccupancy(s_.planner.resolution_m)),
      scan_clock_(sensor_.params().rate_hz),
      detected_(s_.world.objects.size()) {
  for (const DynamicObstacle& o : s_.disturbances.dynamic_obstacles) {
    RangeSceneBuilder shape;
    if (o.shape == DynamicObstacleShape::kSphere) {
      shape.addSphere(o.radius_m, Eigen::Isometry3d::Identity(), kRangeTagMoving);
    } else {
      shape.addBox(o.size_m, Eigen::Isometry3d::Identity(), kRangeTagMoving);
    }
    moving_ids_.push_back(caster_.addMoving(shape.build(), Eigen::Isometry3d::Identity()));
  }
  const std::size_t n = sensor_.beams_S().size();
  dirs_W_.resize(n);
  true_range_m_.resize(n);
  ends_W_.reserve(n);
  is_hit_.reserve(n);
}

void MappingStage::sense(const FlightModel& /*model*/, const FlightData& d) {
  if (!scan_clock_.dueAt(d.t_s)) return;
  const auto t0 = std::chrono::steady_clock::now();
  scan(d);
  scan_time_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++scans_;
}

void MappingStage::scan(const FlightData& d) {
  const RangeSensorParams& p = sensor_.params();
  for (std::size_t i = 0; i < moving_ids_.size(); ++i) {
    caster_.setPose(moving_ids_[i], d.obstacle_poses_W[i]);
  }
  const Eigen::Isometry3d X_WS_true = pose(d.x.p_W, d.x.q_WB) * sensor_.X_BS();
  const Eigen::Isometry3d X_WS_est = pose(d.estimate.p_W, d.estimate.q_WB) * sensor_.X_BS();
  const std::vector<Eigen::Vector3d>& beams_S = sensor_.beams_S();
  const Eigen::Matrix3d R_WS = X_WS_true.linear();
  for (std::size_t i = 0; i < beams_S.size(); ++i) dirs_W_[i] = R_WS * beams_S[i];
  caster_.cast(X_WS_true.translation(), dirs_W_, p.max_range_m, hits_);
  for (std::size_t i = 0; i < hits_.size(); ++i) true_range_m_[i] = hits_[i].range_m;
  sensor_.measure(true_range_m_, returns_);

  ends_W_.clear();
  is_hit_.clear();
  for (std::size_t i = 0; i < returns_.size(); ++i) {
    const RangeReturn& r = returns_[i];
    if (r.kind == RangeReturn::Kind::kDropout) continue;
    ends_W_.push_back(X_WS_est * (r.range_m * beams_S[i]));
    const bool hit = r.kind == RangeReturn::Kind::kHit;
    is_hit_.push_back(hit && hits_[i].tag != kRangeTagGround ? 1 : 0);
    const int tag = hits_[i].tag;
    if (hit && tag >= 0 && !detected_[static_cast<std::size_t>(tag)]) {
      detected_[static_cast<std::size_t>(tag)] = std::make_pair(d.t_s, r.range_m);
    }
  }
  map_.insertScan(X_WS_est.translation(), ends_W_, is_hit_, p.discretize);
  const double thin_m = 0.5 * s_.planner.resolution_m;
  if (origins_W_.empty() || (origins_W_.back() - X_WS_true.translation()).norm() > thin_m) {
    origins_W_.push_back(X_WS_true.translation());
  }
}

MappingSummary MappingStage::summary() const {
  MappingSummary m;
  m.scans = scans_;
  m.rays = scans_ * static_cast<std::int64_t>(sensor_.beams_S().size());
  m.revision = map_.revision();
  m.scan_time_us_mean = scans_ > 0 ? 1e6 * scan_time_s_ / static_cast<double>(scans_) : 0.0;
  for (std::size_t i = 0; i < s_.world.objects.size(); ++i) {
    if (s_.world.objects[i].known) continue;
    DetectionSummary det{s_.world.objects[i].name, std::nullopt, std::nullopt};
    if (detected_[i]) {
      det.time_s = detected_[i]->first;
      det.range_m = detected_[i]->second;
    }
    m.unknown_objects.push_back(det);
  }
  const planning::GridGeometry& g = truth_.geometry();
  const planning::OccupancyGrid& grid = map_.occupancy();
  const planning::OccupancyGrid& prior = map_.prior();
  const double reach2 = sensor_.params().max_range_m * sensor_.params().max_range_m;
  std::int64_t held = 0;
  std::int64_t unknown_held = 0;
  for (std::int64_t i = 0; i < g.cellCount(); ++i) {
    const Eigen::Vector3i c = g.cellFromFlat(i);
    if (truth_.occupiedAt(i)) {
      if (!onSurface(truth_, c)) continue;
      const Eigen::Vector3d p_W = g.cellCenter_W(c);
      bool in_reach = false;
      for (const Eigen::Vector3d& o : origins_W_) {
        if ((o - p_W).squaredNorm() <= reach2) {
          in_reach = true;
          break;
        }
      }
      if (!in_reach) continue;
      ++m.surface_cells_in_reach;
      held += grid.occupiedAt(i);
      if (!prior.occupiedAt(i)) {
        ++m.unknown_surface_cells_in_reach;
        unknown_held += grid.occupiedAt(i);
      }
    } else if (grid.occupiedAt(i)) {
      ++m.false_occupied_cells;
      if (!nearOccupied(truth_, c)) ++m.false_occupied_beyond_one_cell;
    }
    m.occupied_cells += grid.occupiedAt(i);
  }
  if (m.surface_cells_in_reach > 0) {
    m.held_fraction = static_cast<double>(held) / static_cast<double>(m.surface_cells_in_reach);
  }
  if (m.unknown_surface_cells_in_reach > 0) {
    m.unknown_held_fraction =
        static_cast<double>(unknown_held) / static_cast<double>(m.unknown_surface_cells_in_reach);
  }
  if (m.occupied_cells > 0) {
    m.false_occupied_fraction =
        static_cast<double>(m.false_occupied_cells) / static_cast<double>(m.occupied_cells);
  }
  return m;
}

}  // namespace uavsim::sim
