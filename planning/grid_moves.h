#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "planning/occupancy_grid.h"

namespace uavsim::planning {

// The 26 moves of a cell to its face, edge and corner neighbours, with the A* rule for which
// are legal: the target and every cell of the box the move spans must be inside the grid and
// free (no corner or edge cutting, as in AStar and lineOfSight). Shared by the potential-field
// and ant-colony planners so that every planner of the project walks the same graph.
inline constexpr int kMoveCount = 26;

struct GridMove {
  Eigen::Vector3i offset;
  double length_cells;  // 1, sqrt 2 or sqrt 3
  uint32_t required;    // bits of the 3x3x3 neighbourhood (gridMoveSlot) that must be free
};

// Moves in a fixed order: dx fastest, then dy, then dz, each from -1 to 1, skipping (0, 0, 0).
const std::array<GridMove, kMoveCount>& gridMoves();

// Bit of the neighbour at offset (dx, dy, dz), each in -1..1, in a 27-bit neighbourhood mask.
constexpr int gridMoveSlot(int dx, int dy, int dz) {
  return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
}

// Bit d set when move d from `cell` is legal on `grid` (cell must be inside the grid).
uint32_t legalMoves(const OccupancyGrid& grid, const Eigen::Vector3i& cell);

// Octile distance in cells between two cells: the obstacle-free 26-connected path length.
double octileDistance_cells(const Eigen::Vector3i& a, const Eigen::Vector3i& b);

}  // namespace uavsim::planning
