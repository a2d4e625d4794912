#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "planning/map_view.h"
#include "planning/occupancy_grid.h"

namespace octomath {
class Vector3;  // OctoMap's point3d
}

namespace uavsim::sim {

// The map a vehicle builds while it flies: OctoMap's occupancy model at the planning grid's
// resolution, seeded with the prior map (the known objects), into which every scan inserts its
// hits (occupied) and the space its rays crossed (free), with OctoMap's log-odds sensor model.
//
// occupancy() is the planning grid (geometry of `prior`): a cell is occupied when the prior holds
// it or the map's log-odds there say occupied. The prior is never erased by sensing (what the
// planner knew stays known); sensed cells come and go with the evidence. It is kept in sync cell
// by cell as scans are inserted, so a scan costs what its rays touch, never the grid. Each scan
// updates every cell its rays touch once: occupied when a ray ends in it on a hit, else free
// (OctoMap's computeUpdate and insertPointCloud semantics, with its default sensor model: hit
// +0.85, miss -0.41 log-odds, clamped to [-2, 3.5], occupied above 0). The cells a ray crosses are
// those of OctoMap's computeRayKeys, by the same arithmetic.
//
// The log-odds live in an array over the grid's cells, and the OctoMap octree is built from it
// only when it is written (writeBinary, binary()): the very tree, leaf for leaf, that updating an
// OcTree scan by scan gives (OnlineMap.TheMapIsOctoMapsCellForCellOnRecordedScans). A free
// update of a cell already clamped free, most of what a ray crosses after a few scans, is one
// read of that array.
//
// The map's voxels coincide with the grid's cells: the octree's frame M is the world frame
// shifted by the part of the grid's origin that is not a whole number of cells (zero for bounds
// on multiples of the resolution, as in every shipped world); mapOffset_W() says by how much, and
// the saved .bt is in frame M.
class OnlineMap : public planning::MapView {
 public:
  explicit OnlineMap(const planning::OccupancyGrid& prior);
  ~OnlineMap() override;
  OnlineMap(const OnlineMap&) = delete;
  OnlineMap& operator=(const OnlineMap&) = delete;

  const planning::OccupancyGrid& occupancy() const override { return grid_; }
  // Bumped once for every cell of occupancy() that changes state.
  std::uint64_t revision() const override { return static_cast<std::uint64_t>(changes_.size()); }
  // The flat indices (GridGeometry) of the cells that changed after `revision` (one entry per
  // change, oldest first; a cell may appear more than once).
  std::span<const std::int64_t> changedSince(std::uint64_t revision) const;

  // One scan from origin_W: ray i ends at end_W[i]; hit[i] says whether a surface is there
  // (occupied) or the ray only tells that the space up to end_W[i] is free (a beam that saw
  // nothing within max range). Space outside the grid's bounds is not mapped. `discretize`:
  // OctoMap's discretised insertion (insertPointCloud's `discretize`), one ray per distinct end
  // cell, to the cell's centre: for scans much denser than the cells they reach.
  void insertScan(const Eigen::Vector3d& origin_W, const std::vector<Eigen::Vector3d>& end_W,
                  const std::vector<std::uint8_t>& hit, bool discretize = false);

  // Occupied cells held by sensing (the octree) inside the grid, prior cells included.
  std::int64_t sensedOccupiedCount() const;
  // The log-odds of grid cell `flat` (GridGeometry), 0 where nothing was ever observed; the
  // prior's cells start at OctoMap's upper clamp.
  float logOddsAt(std::int64_t flat) const { return log_odds_[static_cast<std::size_t>(flat)]; }
  const planning::OccupancyGrid& prior() const { return prior_; }
  // Tests: walk the rays one at a time even where the processor could walk four at once (the
  // map is the same either way).
  void walkRaysOneByOne(bool one_by_one) { scalar_walk_ = one_by_one; }
  Eigen::Vector3d mapOffset_W() const { return offset_W_; }
  // Writes the octree as an OctoMap binary file (.bt: octovis, octomap's own tools); false when
  // the file cannot be written.
  bool writeBinary(const std::string& path) const;
  // The same file's bytes.
  std::string binary() const;

 private:
  // Grid cell `flat` is updated by this scan: occupied (a hit ends in it) or free.
  void update(std::int64_t flat, bool occupied);
  // The free updates of the cells the rays from origin to each end cross (computeRayKeys's
  // cells, the ends' excepted), in the octree's frame.
  void clearRays(const octomath::Vector3& origin, const std::vector<octomath::Vector3>& ends);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  planning::OccupancyGrid prior_;
  planning::OccupancyGrid grid_;
  // Per grid cell: whether the octree holds a leaf there (it was updated or is prior) and whether
  // that leaf is occupied.
  std::vector<std::uint8_t> observed_;
  std::vector<std::uint8_t> sensed_;
  // The octree's log-odds per grid cell (0: never observed), and the scan that last updated each
  // cell, so that a scan updates a cell once (OctoMap's computeUpdate does this with hash sets of
  // keys; an array is several times faster here).
  std::vector<float> log_odds_;
  // One bit per cell: clamped free (what most rays cross after a few scans), so that crossing
  // such a cell reads a bit set small enough to stay in cache.
  std::vector<std::uint64_t> free_clamped_;
  std::vector<std::uint32_t> visit_;
  std::uint32_t scan_ = 0;
  bool scalar_walk_ = false;
  std::vector<std::int64_t> changes_;
  Eigen::Vector3d offset_W_;
};

}  // namespace uavsim::sim
