#include "planning/grid_moves.h"

#include <bit>
#include <cmath>

#include <gtest/gtest.h>

namespace uavsim::planning {
namespace {

TEST(GridMoves, TwentySixMovesOfLengthOneSqrt2Sqrt3) {
  int counts[4] = {0, 0, 0, 0};
  for (const GridMove& m : gridMoves()) {
    const int order = m.offset.cwiseAbs().sum();
    ++counts[order];
    EXPECT_DOUBLE_EQ(m.length_cells, std::sqrt(double(order)));
    // The spanned box holds 2^order - 1 cells besides the start.
    EXPECT_EQ(std::popcount(m.required), (1 << order) - 1);
  }
  EXPECT_EQ(counts[1], 6);
  EXPECT_EQ(counts[2], 12);
  EXPECT_EQ(counts[3], 8);
}

TEST(GridMoves, NoCornerCuttingAndNothingOutsideTheGrid) {
  OccupancyGrid grid(GridGeometry(Eigen::Vector3d::Zero(), 1.0, {3, 3, 3}));
  // From the corner cell only the 7 moves into the grid are legal.
  EXPECT_EQ(std::popcount(legalMoves(grid, {0, 0, 0})), 7);
  EXPECT_EQ(std::popcount(legalMoves(grid, {1, 1, 1})), 26);
  // Blocking the face neighbour +x forbids every move with dx = +1 (9 moves).
  grid.setOccupied({2, 1, 1});
  const uint32_t legal = legalMoves(grid, {1, 1, 1});
  EXPECT_EQ(std::popcount(legal), 17);
  for (int d = 0; d < kMoveCount; ++d) {
    EXPECT_EQ((legal >> d) & 1u, gridMoves()[d].offset.x() == 1 ? 0u : 1u);
  }
}

TEST(GridMoves, OctileDistance) {
  EXPECT_DOUBLE_EQ(octileDistance_cells({0, 0, 0}, {0, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(octileDistance_cells({0, 0, 0}, {5, 3, 1}),
                   std::sqrt(3.0) + 2 * std::sqrt(2.0) + 2.0);
}

}  // namespace
}  // namespace uavsim::planning
