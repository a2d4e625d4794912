#include "planning/occupancy_grid.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace uavsim::planning {
namespace {

size_t touchedWords(int64_t cells) {
  const int64_t pages =
      (cells + (int64_t{1} << OccupancyGrid::kPageShift) - 1) >> OccupancyGrid::kPageShift;
  return static_cast<size_t>((pages + 63) / 64);
}

}  // namespace

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry)
    : geometry_(geometry), storage_(std::make_shared<Storage>()) {
  storage_->cells = zeroedArray<uint8_t>(static_cast<size_t>(geometry.cellCount()));
  storage_->touched.assign(touchedWords(geometry.cellCount()), 0);
  cells_ = storage_->cells.get();
}

OccupancyGrid OccupancyGrid::fromBounds(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W,
                                        double resolution_m) {
  return OccupancyGrid(GridGeometry::fromBounds(min_W, max_W, resolution_m));
}

// The copy writes only the touched pages into zeroed storage.
void OccupancyGrid::detach() {
  auto copy = std::make_shared<Storage>();
  copy->cells = zeroedArray<uint8_t>(static_cast<size_t>(cellCount()));
  copy->touched = storage_->touched;
  copy->occupied_count = storage_->occupied_count;
  forEachTouchedPage([&](int64_t begin, int64_t end) {
    std::memcpy(copy->cells.get() + begin, cells_ + begin, static_cast<size_t>(end - begin));
  });
  storage_ = std::move(copy);
  cells_ = storage_->cells.get();
}

void OccupancyGrid::setOccupied(const Eigen::Vector3i& cell, bool occupied) {
  if (!contains(cell)) {
    std::ostringstream msg;
    msg << "cell [" << cell.transpose() << "] is outside the grid of [" << size().transpose()
        << "] cells (valid indices are 0 .. size - 1)";
    throw std::invalid_argument(msg.str());
  }
  setOccupiedAt(geometry_.flatIndex(cell), occupied);
}

void OccupancyGrid::setRangeOccupied(int64_t begin, int64_t end) {
  if (begin < 0 || end > cellCount() || begin > end) {
    throw std::invalid_argument("OccupancyGrid::setRangeOccupied: the range is outside the grid");
  }
  if (begin == end) return;
  Storage& s = writable();
  int64_t already = 0;
  forEachTouchedPage([&](int64_t page_begin, int64_t page_end) {
    const int64_t b = std::max(begin, page_begin), e = std::min(end, page_end);
    for (int64_t i = b; i < e; ++i) already += s.cells[i];
  });
  std::memset(s.cells.get() + begin, 1, static_cast<size_t>(end - begin));
  s.occupied_count += (end - begin) - already;
  for (int64_t page = begin >> kPageShift; page <= (end - 1) >> kPageShift; ++page) {
    s.markTouched(page << kPageShift);
  }
}

void OccupancyGrid::clear() {
  if (storage_.use_count() != 1) {  // nothing to keep: fresh zeroed storage
    *this = OccupancyGrid(geometry_);
    return;
  }
  std::atomic_thread_fence(std::memory_order_acquire);  // as in writable()
  forEachTouchedPage([&](int64_t begin, int64_t end) {
    std::memset(storage_->cells.get() + begin, 0, static_cast<size_t>(end - begin));
  });
  std::fill(storage_->touched.begin(), storage_->touched.end(), uint64_t{0});
  storage_->occupied_count = 0;
}

}  // namespace uavsim::planning
