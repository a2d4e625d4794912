#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "planning/grid_geometry.h"
#include "planning/occupancy_grid.h"
#include "planning/zeroed_array.h"

namespace uavsim::planning {

// Which cells of a grid a planner may not enter, as a BrickGrid asks for them: a box of cells at
// a time, the first time the search reaches it.
class BlockedSource {
 public:
  virtual ~BlockedSource() = default;
  // False when no cell of the box [lo, hi] (inclusive, inside the grid) can be blocked: the grid
  // then stores nothing for it. True is always correct, only slower.
  virtual bool mayBeBlocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const = 0;
  // Sets out[i] = 1 for every blocked cell of [lo, hi] (inside the grid), x fastest, (hi - lo +
  // 1) cells per axis; `out` comes zeroed.
  virtual void blocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                       uint8_t* out) const = 0;
};

// The blocked cells of a dense grid, read where asked.
class OccupancyGridSource final : public BlockedSource {
 public:
  // Keeps a copy of `grid` (shared with it until either is written).
  explicit OccupancyGridSource(const OccupancyGrid& grid) : grid_(grid) {}
  bool mayBeBlocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const override;
  void blocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, uint8_t* out) const override;

 private:
  OccupancyGrid grid_;
};

// The grid a search walks, one bit a cell in bricks of 8 x 8 x 8, computed a chunk of
// 2 x 2 x 2 bricks at a time when a query first reaches it (from a BlockedSource), with a
// second bit a cell that says whether the cell and its 26 neighbours are all inside and free
// ("clear": every move from it is legal and no neighbour needs a second look). A chunk the source
// says is free stores nothing: its bricks point at one shared brick, so a kilometre of empty air
// costs four bytes a brick of table and no time until it is reached, and memory follows what the
// search touched. Outside the grid counts as blocked.
//
// Queries are const but fill the grid as they go: one BrickGrid per thread.
class BrickGrid {
 public:
  static constexpr int kBrickShift = 3;  // 8 cells a side
  static constexpr int kChunkShift = 4;  // 16 cells a side: the unit computed at once

  BrickGrid(const GridGeometry& geometry, std::shared_ptr<const BlockedSource> source);
  // A grid read from a dense blocked grid (kept, shared until written), computed where asked.
  explicit BrickGrid(const OccupancyGrid& blocked);
  BrickGrid(BrickGrid&&) noexcept = default;
  BrickGrid& operator=(BrickGrid&&) noexcept = default;

  const GridGeometry& geometry() const { return geometry_; }
  const Eigen::Vector3i& size() const { return geometry_.size(); }
  bool contains(const Eigen::Vector3i& c) const { return geometry_.contains(c); }

  // Blocked or outside the grid.
  bool isBlocked(const Eigen::Vector3i& c) const {
    if (!contains(c)) return true;
    const Brick& b = brick(c);
    return (b.blocked[c.z() & 7] >> bitIndex(c)) & 1;
  }
  // Inside, free, and so are its 26 neighbours.
  bool isClear(const Eigen::Vector3i& c) const {
    if (!contains(c)) return false;
    const Brick& b = brick(c);
    return (b.clear[c.z() & 7] >> bitIndex(c)) & 1;
  }
  // The clear bits of the brick holding c (inside the grid), its brickIndex(c): layer z & 7, bit
  // cellBit(c). Stays valid while the grid lives: what a walk reads for each cell of a brick.
  const uint64_t* clearLayers(const Eigen::Vector3i& c, int64_t brick_index) const {
    uint32_t e = table_[brick_index];
    if (e == kUnknown) e = computeChunk(c);
    return bricks_[e >> kPageShift][e & (kPageSize - 1)].clear.data();
  }
  static int cellBit(const Eigen::Vector3i& c) { return bitIndex(c); }
  // The brick of cell c (inside the grid), in x-fastest order of 8 x 8 x 8 bricks.
  int64_t brickIndex(const Eigen::Vector3i& c) const {
    return (c.x() >> kBrickShift) +
           bricks_size_.x() *
               ((c.y() >> kBrickShift) + int64_t{bricks_size_.y()} * (c.z() >> kBrickShift));
  }
  // Bit gridMoveSlot(dx, dy, dz) set when the cell at c + (dx, dy, dz) is inside and free (bit 13
  // is c itself).
  uint32_t freeNeighbourhood(const Eigen::Vector3i& c) const;

  // Every cell of the grid, computed now (what a planner that reads every cell needs).
  OccupancyGrid toOccupancyGrid() const;

  // Chunks computed so far (the free ones included), and the bytes this grid holds now.
  int64_t chunksComputed() const { return chunks_computed_; }
  int64_t bytes() const;

 private:
  struct Brick {
    std::array<uint64_t, 8> blocked{};  // layer z & 7; bit (x & 7) + 8 (y & 7)
    std::array<uint64_t, 8> clear{};
  };
  // Table entries: 0 not computed yet, then indices into bricks_ (1: free and clear, 2: blocked).
  static constexpr uint32_t kUnknown = 0, kClearBrick = 1, kBlockedBrick = 2;

  static int bitIndex(const Eigen::Vector3i& c) { return (c.x() & 7) | ((c.y() & 7) << 3); }
  const Brick& brick(const Eigen::Vector3i& c) const {
    const int64_t i = brickIndex(c);
    uint32_t e = table_[i];
    if (e == kUnknown) e = computeChunk(c);
    return bricks_[e >> kPageShift][e & (kPageSize - 1)];
  }
  // Computes the chunk holding cell c; returns c's brick entry.
  uint32_t computeChunk(const Eigen::Vector3i& c) const;

  GridGeometry geometry_;
  std::shared_ptr<const BlockedSource> source_;
  Eigen::Vector3i bricks_size_;
  ZeroedArray<uint32_t> table_;  // one entry a brick
  // Pages of bricks, so that a reference stays valid while later chunks are computed: entry e is
  // brick e & (kPageSize - 1) of page e >> kPageShift. [0] unused, [1] clear, [2] blocked.
  static constexpr int kPageShift = 10;
  static constexpr uint32_t kPageSize = 1u << kPageShift;
  mutable std::vector<std::unique_ptr<Brick[]>> bricks_;
  mutable uint32_t brick_count_ = 0;
  mutable std::vector<uint8_t> scratch_;  // a chunk and its margin, blocked bytes
  mutable std::vector<uint8_t> dilated_;
  mutable int64_t chunks_computed_ = 0;
};

}  // namespace uavsim::planning
