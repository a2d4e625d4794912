#include "planning/nearest_occupied.h"

#include <limits>

#include <nanoflann.hpp>

namespace uavsim::planning {

// nanoflann's view of the border cells: integer coordinates, distances in double (exact: every
// squared cell distance of a grid below 2^31 cells is an integer far below 2^53).
struct NearestOccupied::Index {
  struct Points {
    const std::vector<Eigen::Vector3i>* cells;
    size_t kdtree_get_point_count() const { return cells->size(); }
    int kdtree_get_pt(size_t i, size_t axis) const { return (*cells)[i][static_cast<int>(axis)]; }
    template <typename Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<int, Points, double>, Points,
                                          3, uint32_t>;

  explicit Index(const std::vector<Eigen::Vector3i>& cells)
      : points{&cells}, tree(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}

  Points points;
  Tree tree;
};

NearestOccupied::NearestOccupied(const OccupancyGrid& grid) : occupancy_(grid) {
  const GridGeometry& g = occupancy_.geometry();
  const Eigen::Vector3i& n = g.size();
  const int64_t plane = int64_t{n.x()} * n.y();
  occupancy_.forEachOccupied([&](int64_t index) {
    const Eigen::Vector3i c = g.cellFromFlat(index);
    const bool border = (c.x() > 0 && !occupancy_.occupiedAt(index - 1)) ||
                        (c.x() + 1 < n.x() && !occupancy_.occupiedAt(index + 1)) ||
                        (c.y() > 0 && !occupancy_.occupiedAt(index - n.x())) ||
                        (c.y() + 1 < n.y() && !occupancy_.occupiedAt(index + n.x())) ||
                        (c.z() > 0 && !occupancy_.occupiedAt(index - plane)) ||
                        (c.z() + 1 < n.z() && !occupancy_.occupiedAt(index + plane));
    if (border) border_.push_back(c);
  });
  if (!border_.empty()) index_ = std::make_unique<Index>(border_);
}

NearestOccupied::~NearestOccupied() = default;

double NearestOccupied::squaredDistance_cells(const Eigen::Vector3i& cell) const {
  const int64_t index = occupancy_.geometry().flatIndex(cell);
  if (occupancy_.occupiedAt(index)) return 0.0;
  if (!index_) return std::numeric_limits<double>::infinity();  // nothing borders free space
  constexpr uint64_t kValid = uint64_t{1} << 63, kIndexMask = (uint64_t{1} << 31) - 1;
  std::atomic<uint64_t>& slot =
      memo_[(static_cast<uint64_t>(index) * 0x9E3779B97F4A7C15ull) >> (64 - kMemoBits)];
  const uint64_t entry = slot.load(std::memory_order_relaxed);
  if ((entry & kValid) && (entry & kIndexMask) == static_cast<uint64_t>(index)) {
    return static_cast<double>((entry & ~kValid) >> 31);
  }
  const double sq = search(cell);
  if (sq < 2147483648.0) {  // fits the entry's 32 bits (always, below 46341 cells a side)
    slot.store(kValid | (static_cast<uint64_t>(sq) << 31) | static_cast<uint64_t>(index),
               std::memory_order_relaxed);
  }
  return sq;
}

double NearestOccupied::search(const Eigen::Vector3i& cell) const {
  const int query[3] = {cell.x(), cell.y(), cell.z()};
  uint32_t nearest = 0;
  double sq = 0.0;
  index_->tree.knnSearch(query, 1, &nearest, &sq);
  return sq;
}

}  // namespace uavsim::planning
