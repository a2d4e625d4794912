#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "planning/brick_grid.h"
#include "planning/lazy_occupancy.h"

namespace uavsim::planning {

// The cells a planner may not enter, for a BrickGrid, from an occupancy computed by chunk: a cell
// is blocked when it is occupied or its centre is closer than radius_m to an occupied cell's
// centre (exactly DistanceField::inflate(radius_m)), or when it lies in one of the bottom
// `blocked_layers` layers (the band above the ground). Each box asked for costs the occupancy of
// the box and a margin of the ball's reach around it, and the ball stamped around the occupied
// cells of that region that border free space.
class InflatedSource final : public BlockedSource {
 public:
  // Throws std::invalid_argument for a radius that is negative or not finite.
  InflatedSource(std::shared_ptr<const LazyOccupancy> occupancy, double radius_m,
                 int blocked_layers);

  bool mayBeBlocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const override;
  void blocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, uint8_t* out) const override;

  const LazyOccupancy& occupancy() const { return *occupancy_; }

 private:
  std::shared_ptr<const LazyOccupancy> occupancy_;
  std::vector<Eigen::Vector3i> ball_;  // DistanceField::inflationBall
  int reach_ = 0;                      // the ball's largest offset along an axis
  int blocked_layers_ = 0;
};

}  // namespace uavsim::planning
