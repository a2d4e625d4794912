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
  // The ball of DistanceField::inflate: squared cell distances up to the largest integer
  // strictly below r^2 (with its tolerance), and the cell itself.
  const double r_cells = radius_m / occupancy.resolution_m();
  const double limit = std::ceil(r_cells * r_cells * (1 - 1e-12)) - 1;
  const int reach = static_cast<int>(std::floor(std::sqrt(std::max(limit, 0.0))));
  for (int k = -reach; k <= reach; ++k) {
    for (int j = -reach; j <= reach; ++j) {
      for (int i = -reach; i <= reach; ++i) {
        const int d2 = i * i + j * j + k * k;
        if (d2 == 0 || d2 <= limit) ball_.emplace_back(i, j, k);
      }
    }
  }
  rebuild();
}

void InflatedMap::rebuild() {
  ++rebuilds_;
  blocked_ = DistanceField(occupancy_).inflate(radius_m_);
  const auto& extra = always_blocked_.data();
  for (size_t i = 0; i < extra.size(); ++i) {
    if (extra[i]) blocked_.setOccupiedAt(static_cast<int64_t>(i));
  }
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
