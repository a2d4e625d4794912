#include "planning/inflated_map.h"

#include <cmath>
#include <stdexcept>

#include "planning/distance_field.h"

namespace uavsim::planning {

InflatedMap::InflatedMap(const OccupancyGrid& occupancy, double radius_m,
                         OccupancyGrid always_blocked)
    : radius_m_(radius_m),
      occupancy_(occupancy),
      always_blocked_(std::move(always_blocked)),
      blocked_(occupancy.geometry()) {
  if (!(occupancy.geometry() == always_blocked_.geometry())) {
    throw std::invalid_argument("InflatedMap: the grids differ in geometry");
  }
  if (!(std::isfinite(radius_m) && radius_m >= 0.0)) {
    throw std::invalid_argument("InflatedMap: the radius must be finite and >= 0");
  }
  ball_ = DistanceField::inflationBall(radius_m, occupancy.resolution_m());
  rebuild();
}

void InflatedMap::rebuild() {
  ++rebuilds_;
  blocked_ = DistanceField(occupancy_).inflate(radius_m_);
  always_blocked_.forEachOccupied([&](int64_t i) { blocked_.setOccupiedAt(i); });
}

void InflatedMap::stamp(const Eigen::Vector3i& cell) {
  for (const Eigen::Vector3i& d : ball_) {
    const Eigen::Vector3i c = cell + d;
    if (blocked_.contains(c)) blocked_.setOccupied(c);
  }
}

const std::vector<Eigen::Vector3i>& InflatedMap::update(const OccupancyGrid& occupancy) {
  if (!(occupancy.geometry() == occupancy_.geometry())) {
    throw std::invalid_argument("InflatedMap::update: the grid differs in geometry");
  }
  added_.clear();
  bool freed = false;
  const auto& now = occupancy.data();
  const auto& before = occupancy_.data();
  const GridGeometry& g = occupancy_.geometry();
  for (size_t i = 0; i < now.size(); ++i) {
    if (now[i] == before[i]) continue;
    if (now[i]) {
      added_.push_back(g.cellFromFlat(static_cast<int64_t>(i)));
    } else {
      freed = true;
    }
  }
  if (added_.empty() && !freed) return added_;
  occupancy_ = occupancy;
  if (freed) {
    rebuild();
  } else {
    for (const Eigen::Vector3i& c : added_) stamp(c);
  }
  return added_;
}

}  // namespace uavsim::planning
