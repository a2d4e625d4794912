#pragma once

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "planning/grid_geometry.h"
#include "planning/zeroed_array.h"

namespace uavsim::planning {

// A dense 3D occupancy grid: one byte per cell (0 free, 1 occupied) in flat storage, x
// fastest (see GridGeometry). Everything outside the grid counts as occupied for the
// planners.
//
// The storage comes from the allocator zeroed (calloc: a large grid is untouched zero pages), and
// the grid keeps its occupied count and which 4096-cell pages have ever held an occupied cell. So
// building, clearing and listing the occupied cells of a large grid with a few objects cost what
// the objects cover, not the grid's volume. Copies share the storage until one of them is written
// (copy on write, then of the touched pages only): a planner's snapshot of a grid costs nothing.
// Writing a grid shared with another thread's copy is safe; writing one grid object from two
// threads is not.
class OccupancyGrid {
 public:
  // Cells per page of the record of touched pages.
  static constexpr int kPageShift = 12;

  // All cells free.
  explicit OccupancyGrid(const GridGeometry& geometry);
  // The grid covering [min_W, max_W] at resolution_m (GridGeometry::fromBounds), all free.
  static OccupancyGrid fromBounds(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W,
                                  double resolution_m);
  OccupancyGrid(const OccupancyGrid&) = default;
  OccupancyGrid& operator=(const OccupancyGrid&) = default;
  // A moved-from grid holds no storage: only assignment and destruction are left to it.
  OccupancyGrid(OccupancyGrid&& other) noexcept
      : geometry_(other.geometry_),
        storage_(std::move(other.storage_)),
        cells_(std::exchange(other.cells_, nullptr)) {}
  OccupancyGrid& operator=(OccupancyGrid&& other) noexcept {
    geometry_ = other.geometry_;
    storage_ = std::move(other.storage_);
    cells_ = std::exchange(other.cells_, nullptr);
    return *this;
  }

  const GridGeometry& geometry() const { return geometry_; }
  const Eigen::Vector3i& size() const { return geometry_.size(); }
  double resolution_m() const { return geometry_.resolution_m(); }
  int64_t cellCount() const { return geometry_.cellCount(); }
  bool contains(const Eigen::Vector3i& cell) const { return geometry_.contains(cell); }

  // The cell must be inside the grid (asserted): use isBlocked() for a checked query.
  bool occupied(const Eigen::Vector3i& cell) const {
    return cells_[geometry_.flatIndex(cell)] != 0;
  }
  bool occupiedAt(int64_t flat_index) const { return cells_[flat_index] != 0; }
  // Occupied or outside the grid: what a planner must not enter.
  bool isBlocked(const Eigen::Vector3i& cell) const { return !contains(cell) || occupied(cell); }

  // Throws std::invalid_argument for a cell outside the grid.
  void setOccupied(const Eigen::Vector3i& cell, bool occupied = true);
  void setOccupiedAt(int64_t flat_index, bool occupied = true) {
    Storage& s = writable();
    uint8_t& c = s.cells[flat_index];
    const uint8_t v = occupied ? 1 : 0;
    s.occupied_count += int64_t{v} - int64_t{c};
    c = v;
    if (v) s.markTouched(flat_index);
  }
  // Marks the flat index range [begin, end) occupied (whole layers, the ground band).
  void setRangeOccupied(int64_t begin, int64_t end);
  void clear();

  int64_t occupiedCount() const { return storage_->occupied_count; }
  // Raw flat storage, one byte per cell, 0 or 1; valid until this grid is written or destroyed.
  std::span<const uint8_t> data() const { return {cells_, static_cast<size_t>(cellCount())}; }

  // Calls f(flat_index) for every occupied cell, in increasing order, reading only the pages
  // that have held an occupied cell.
  template <typename F>
  void forEachOccupied(F&& f) const {
    if (occupiedCount() == 0) return;
    forEachTouchedPage([&](int64_t begin, int64_t end) {
      const uint8_t* p = cells_;
      for (int64_t i = begin; i < end;) {
        const void* hit = std::memchr(p + i, 1, static_cast<size_t>(end - i));
        if (hit == nullptr) break;
        i = static_cast<const uint8_t*>(hit) - p;
        f(i);
        ++i;
      }
    });
  }

 private:
  struct Storage {
    ZeroedArray<uint8_t> cells;
    std::vector<uint64_t> touched;  // a bit per page that has held an occupied cell
    int64_t occupied_count = 0;

    void markTouched(int64_t flat_index) {
      touched[static_cast<size_t>(flat_index >> (kPageShift + 6))] |=
          uint64_t{1} << ((flat_index >> kPageShift) & 63);
    }
  };

  // The storage, unshared first. The fence orders this write after everything a copy that was
  // just released (in another thread) read from it.
  Storage& writable() {
    if (storage_.use_count() != 1) {
      detach();
    } else {
      std::atomic_thread_fence(std::memory_order_acquire);
    }
    return *storage_;
  }
  void detach();
  // Calls f(begin, end) for the flat range of every page that has held an occupied cell.
  template <typename F>
  void forEachTouchedPage(F&& f) const {
    const int64_t n = cellCount();
    const std::vector<uint64_t>& touched = storage_->touched;
    for (size_t w = 0; w < touched.size(); ++w) {
      for (uint64_t bits = touched[w]; bits != 0; bits &= bits - 1) {
        const int64_t page = static_cast<int64_t>(w * 64) + std::countr_zero(bits);
        const int64_t begin = page << kPageShift;
        f(begin, std::min(n, begin + (int64_t{1} << kPageShift)));
      }
    }
  }

  GridGeometry geometry_;
  std::shared_ptr<Storage> storage_;
  const uint8_t* cells_;  // storage_->cells, for reads without the indirection
};

}  // namespace uavsim::planning
