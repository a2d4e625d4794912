#include "planning/potential_field.h"

#include <cassert>
#include <cmath>
#include <stdexcept>

namespace uavsim::planning {

PotentialField::PotentialField(const OccupancyGrid& grid, const PotentialFieldOptions& options)
    : grid_(grid), options_(options), distance_(grid) {
  if (!std::isfinite(options.repulsion_radius_m) || !(options.repulsion_radius_m > 0.0)) {
    throw std::invalid_argument(
        "PotentialField: repulsion_radius must be a finite distance > 0 (metres)");
  }
  if (!std::isfinite(options.epsilon) || !(options.epsilon > 0.0)) {
    throw std::invalid_argument("PotentialField: epsilon must be finite and > 0");
  }
  const double r_cells = options.repulsion_radius_m / grid.resolution_m();
  radius_sq_cells_ = r_cells * r_cells * (1.0 + 1e-12);
  reach_cells_ = static_cast<int>(std::floor(std::sqrt(radius_sq_cells_)));
  for (int dz = -reach_cells_; dz <= reach_cells_; ++dz) {
    for (int dy = -reach_cells_; dy <= reach_cells_; ++dy) {
      for (int dx = -reach_cells_; dx <= reach_cells_; ++dx) {
        const int sq = dx * dx + dy * dy + dz * dz;
        if (sq == 0 || sq > radius_sq_cells_) continue;
        ball_.push_back({{dx, dy, dz}, 1.0 / std::sqrt(static_cast<double>(sq))});
        ball_weight_ += ball_.back().inverse_distance;
      }
    }
  }
}

double PotentialField::attraction(int md_b, int best_step_md) {
  assert(md_b + best_step_md > 0);
  return 1.0 / static_cast<double>(md_b + best_step_md);
}

double PotentialField::repulsiveSum(const Eigen::Vector3i& b) const {
  assert(grid_.contains(b));
  if (grid_.occupied(b)) return 1.0;
  // No obstacle cell within R_s: the distance field answers without a scan.
  if (ball_.empty() || distance_.squaredDistance_cells(b) > radius_sq_cells_) return 0.0;
  double sum = 0.0;
  for (const Offset& o : ball_) {
    const Eigen::Vector3i s = b + o.d;
    if (grid_.contains(s) && grid_.occupied(s)) sum += o.inverse_distance;
  }
  return sum / ball_weight_;
}

double PotentialField::repulsion(const Eigen::Vector3i& b) const {
  const double s = repulsiveSum(b);
  return s >= 1.0 ? std::numeric_limits<double>::infinity() : 1.0 / (1.0 - s);
}

double PotentialField::heuristic(double attraction, double repulsion) const {
  if (!std::isfinite(repulsion)) return 0.0;
  return options_.heuristic == FieldHeuristic::kIntent
             ? attraction / (options_.epsilon + repulsion)
             : 1.0 / (options_.epsilon + attraction * repulsion);
}

}  // namespace uavsim::planning
