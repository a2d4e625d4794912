#include "planning/grid_moves.h"

#include <algorithm>
#include <cmath>

namespace uavsim::planning {

const std::array<GridMove, kMoveCount>& gridMoves() {
  static const std::array<GridMove, kMoveCount> table = [] {
    std::array<GridMove, kMoveCount> t{};
    int d = 0;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          GridMove& m = t[d++];
          m.offset = {dx, dy, dz};
          m.length_cells = std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
          // The spanned box: every offset that keeps a nonempty subset of the nonzero components.
          for (int sub = 1; sub < 8; ++sub) {
            const int sx = (sub & 1) ? dx : 0, sy = (sub & 2) ? dy : 0, sz = (sub & 4) ? dz : 0;
            if (sx == 0 && sy == 0 && sz == 0) continue;
            m.required |= 1u << gridMoveSlot(sx, sy, sz);
          }
        }
      }
    }
    return t;
  }();
  return table;
}

uint32_t legalMoves(const OccupancyGrid& grid, const Eigen::Vector3i& cell) {
  uint32_t blocked = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (grid.isBlocked(cell + Eigen::Vector3i(dx, dy, dz))) {
          blocked |= 1u << gridMoveSlot(dx, dy, dz);
        }
      }
    }
  }
  uint32_t legal = 0;
  const auto& moves = gridMoves();
  for (int d = 0; d < kMoveCount; ++d) {
    if ((blocked & moves[d].required) == 0) legal |= 1u << d;
  }
  return legal;
}

double octileDistance_cells(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  std::array<int, 3> d{std::abs(a.x() - b.x()), std::abs(a.y() - b.y()), std::abs(a.z() - b.z())};
  std::sort(d.begin(), d.end());  // d[0] smallest
  return std::sqrt(3.0) * d[0] + std::sqrt(2.0) * (d[1] - d[0]) + (d[2] - d[1]);
}

}  // namespace uavsim::planning
