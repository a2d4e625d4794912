#include "planning/inflated_source.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planning/distance_field.h"

namespace uavsim::planning {

InflatedSource::InflatedSource(std::shared_ptr<const LazyOccupancy> occupancy, double radius_m,
                               int blocked_layers)
    : occupancy_(std::move(occupancy)), blocked_layers_(std::max(0, blocked_layers)) {
  if (!(std::isfinite(radius_m) && radius_m >= 0)) {
    throw std::invalid_argument("InflatedSource: the radius must be finite and >= 0");
  }
  ball_ = DistanceField::inflationBall(radius_m, occupancy_->geometry().resolution_m());
  for (const Eigen::Vector3i& d : ball_) reach_ = std::max(reach_, d.cwiseAbs().maxCoeff());
}

bool InflatedSource::mayBeBlocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const {
  if (lo.z() < blocked_layers_) return true;
  const Eigen::Vector3i r = Eigen::Vector3i::Constant(reach_);
  return occupancy_->mayBeOccupied(lo - r, hi + r);
}

void InflatedSource::blocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                             uint8_t* out) const {
  const Eigen::Vector3i extent = hi - lo + Eigen::Vector3i::Ones();
  const auto at = [&](const Eigen::Vector3i& c) {
    return static_cast<size_t>((c.x() - lo.x()) +
                               int64_t{extent.x()} *
                                   ((c.y() - lo.y()) + int64_t{extent.y()} * (c.z() - lo.z())));
  };
  const int64_t layer = int64_t{extent.x()} * extent.y();
  for (int z = lo.z(); z <= std::min(hi.z(), blocked_layers_ - 1); ++z) {
    std::fill_n(out + (z - lo.z()) * layer, layer, uint8_t{1});
  }
  const Eigen::Vector3i r = Eigen::Vector3i::Constant(reach_);
  const Eigen::Vector3i rlo = (lo - r).cwiseMax(0);
  const Eigen::Vector3i rhi =
      (hi + r).cwiseMin(occupancy_->geometry().size() - Eigen::Vector3i::Ones());
  if (!occupancy_->mayBeOccupied(rlo, rhi)) return;
  const Eigen::Vector3i rext = rhi - rlo + Eigen::Vector3i::Ones();
  std::vector<uint8_t> region(static_cast<size_t>(int64_t{rext.x()} * rext.y() * rext.z()), 0);
  occupancy_->fill(rlo, rhi, region.data());
  const auto occupied = [&](const Eigen::Vector3i& c) {
    return region[static_cast<size_t>(
        (c.x() - rlo.x()) +
        int64_t{rext.x()} * ((c.y() - rlo.y()) + int64_t{rext.y()} * (c.z() - rlo.z())))];
  };
  const auto inBox = [](const Eigen::Vector3i& c, const Eigen::Vector3i& a,
                        const Eigen::Vector3i& b) {
    return (c.array() >= a.array()).all() && (c.array() <= b.array()).all();
  };
  // The nearest occupied cell of a free cell borders free space in the direction of that cell,
  // inside the region when within reach: the balls around the region's border cells (with a free
  // face neighbour in it) block every cell the ball around any occupied cell blocks.
  Eigen::Vector3i c;
  for (c.z() = rlo.z(); c.z() <= rhi.z(); ++c.z())
    for (c.y() = rlo.y(); c.y() <= rhi.y(); ++c.y())
      for (c.x() = rlo.x(); c.x() <= rhi.x(); ++c.x()) {
        if (!occupied(c)) continue;
        if (inBox(c, lo, hi)) out[at(c)] = 1;
        bool border = false;
        for (int a = 0; a < 3 && !border; ++a) {
          for (int side = -1; side <= 1 && !border; side += 2) {
            Eigen::Vector3i m = c;
            m[a] += side;
            border = inBox(m, rlo, rhi) && !occupied(m);
          }
        }
        if (!border) continue;
        for (const Eigen::Vector3i& d : ball_) {
          const Eigen::Vector3i b = c + d;
          if (inBox(b, lo, hi)) out[at(b)] = 1;
        }
      }
}

}  // namespace uavsim::planning
