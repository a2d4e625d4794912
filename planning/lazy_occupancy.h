#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "planning/grid_geometry.h"
#include "planning/grid_window.h"
#include "planning/zeroed_array.h"

namespace uavsim::planning {

// The occupancy of a grid given as parts (a world's objects, a power line's capsules), each of
// which can voxelise itself into any window of the grid (voxelize.h's window overloads).
class OccupancyParts {
 public:
  virtual ~OccupancyParts() = default;
  virtual const GridGeometry& geometry() const = 0;
  virtual int64_t partCount() const = 0;
  // The cells part p may occupy: a box inside the grid (inclusive); lo > hi on an axis when none.
  virtual std::pair<Eigen::Vector3i, Eigen::Vector3i> partCells(int64_t part) const = 0;
  // Marks in `window` the cells part p occupies (the same cells it would mark in the whole grid).
  virtual void voxelize(int64_t part, GridWindow& window) const = 0;
};

// The occupancy of a grid from its parts, computed a chunk of 16 x 16 x 16 cells at a time, the
// first time it is asked for, and kept as bits (nothing for a chunk no part reaches, one shared
// value for a full one): a kilometre of empty air costs a table entry per chunk, and memory and
// time follow what was asked. It answers the exact distance to the nearest occupied cell too
// (DistanceField's values, bit for bit), from KD-trees (nanoflann) over the occupied cells that
// border free space, one per superchunk of 8 x 8 x 8 chunks, built when a query first needs it:
// superchunks are visited nearest first by the boxes their parts may occupy, and a query stops
// when the next one is farther than the nearest cell found. The border cells are the only
// candidates (see NearestOccupied).
//
// Queries are const and may come from several threads (a mutex guards what they fill in).
class LazyOccupancy {
 public:
  static constexpr int kChunkShift = 4;
  static constexpr int kSuperShift = 3;  // chunks a superchunk has along an axis: 1 << 3

  explicit LazyOccupancy(std::shared_ptr<const OccupancyParts> parts);
  ~LazyOccupancy();
  LazyOccupancy(const LazyOccupancy&) = delete;
  LazyOccupancy& operator=(const LazyOccupancy&) = delete;

  const GridGeometry& geometry() const { return geometry_; }
  const OccupancyParts& parts() const { return *parts_; }

  // The cell must be inside the grid.
  bool occupied(const Eigen::Vector3i& c) const;
  // False when no part can occupy a cell of [lo, hi] (clipped to the grid).
  bool mayBeOccupied(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const;
  // out[i] = 1 for every occupied cell of [lo, hi] (inside the grid), x fastest; `out` comes
  // zeroed.
  void fill(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, uint8_t* out) const;
  // Whether any cell is occupied (computes chunks until one is).
  bool anyOccupied() const;
  // Squared distance in cells between the centres of c (inside the grid) and of the nearest
  // occupied cell: an exact integer, 0 on an occupied cell, +infinity when none is occupied.
  double squaredDistance_cells(const Eigen::Vector3i& c) const;

  // Chunks computed so far, and the bytes this occupancy holds now (tables, bits, trees).
  int64_t chunksComputed() const;
  int64_t bytes() const;

 private:
  struct Tree;
  struct Super {
    Eigen::Vector3i lo, hi;       // the cells its parts may occupy (lo > hi: none)
    std::vector<int64_t> chunks;  // chunks some part reaches
    std::unique_ptr<Tree> tree;   // built when first needed; null after that only if empty
    bool built = false;
  };
  static constexpr uint32_t kUnknown = 0, kEmpty = 1, kFull = 2;

  int64_t chunkIndex(const Eigen::Vector3i& chunk) const {
    return chunk.x() + chunks_size_.x() * (chunk.y() + int64_t{chunks_size_.y()} * chunk.z());
  }
  Eigen::Vector3i chunkOf(const Eigen::Vector3i& c) const {
    return {c.x() >> kChunkShift, c.y() >> kChunkShift, c.z() >> kChunkShift};
  }
  // Unlocked: the entry of a chunk, computed if needed.
  uint32_t chunkEntry(int64_t chunk) const;
  bool occupiedUnlocked(const Eigen::Vector3i& c) const;
  void buildTree(Super& s) const;

  std::shared_ptr<const OccupancyParts> parts_;
  GridGeometry geometry_;
  Eigen::Vector3i chunks_size_, supers_size_;
  // For each chunk, the parts whose cells may reach it: part_list_[first_[k] .. first_[k + 1]).
  std::vector<uint32_t> first_;
  std::vector<int64_t> part_list_;
  mutable std::mutex mutex_;
  mutable ZeroedArray<uint32_t> table_;                 // one entry a chunk
  mutable std::vector<std::array<uint64_t, 64>> bits_;  // entry e >= 3: bits_[e - 3]
  mutable std::vector<Super> supers_;                   // those some part reaches
  mutable int64_t chunks_computed_ = 0;
  mutable int any_ = -1;  // anyOccupied(): -1 not known yet
  // Answers remembered, as in NearestOccupied: bit 63 valid, bits 0-30 a flat index, 31-62 the
  // squared distance.
  static constexpr int kMemoBits = 12;
  mutable std::array<std::atomic<uint64_t>, size_t{1} << kMemoBits> memo_{};
};

}  // namespace uavsim::planning
