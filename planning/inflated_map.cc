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
  freed_.clear();
  const auto& now = occupancy.data();
  const auto& before = occupancy_.data();
  const GridGeometry& g = occupancy_.geometry();
  for (size_t i = 0; i < now.size(); ++i) {
    if (now[i] == before[i]) continue;
    (now[i] ? added_ : freed_).push_back(g.cellFromFlat(static_cast<int64_t>(i)));
  }
  if (added_.empty() && freed_.empty()) return added_;
  occupancy_ = occupancy;
  // A freed cell unblocks at most the cells of its ball, and one of those stays blocked while an
  // occupied cell lies within its own ball (the ball is symmetric): checking those costs a ball
  // of lookups per cell of a ball per freed cell, against a distance transform of the whole grid
  // (some 16 lookups' worth a cell), which stays for the rare update that frees more.
  const double local = static_cast<double>(freed_.size()) * static_cast<double>(ball_.size()) *
                       static_cast<double>(ball_.size());
  if (local > 16.0 * static_cast<double>(g.cellCount())) {
    rebuild();
    return added_;
  }
  for (const Eigen::Vector3i& c : added_) stamp(c);
  for (const Eigen::Vector3i& f : freed_) {
    for (const Eigen::Vector3i& d : ball_) {
      const Eigen::Vector3i c = f + d;
      if (!blocked_.contains(c) || !blocked_.occupied(c) || always_blocked_.occupied(c)) continue;
      bool near = false;
      for (const Eigen::Vector3i& e : ball_) {
        const Eigen::Vector3i o = c + e;
        if (occupancy_.contains(o) && occupancy_.occupied(o)) {
          near = true;
          break;
        }
      }
      if (!near) blocked_.setOccupied(c, false);
    }
  }
  return added_;
}

}  // namespace uavsim::planning
