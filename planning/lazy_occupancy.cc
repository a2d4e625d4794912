#include "planning/lazy_occupancy.h"

#include <algorithm>
#include <limits>

#include <nanoflann.hpp>

namespace uavsim::planning {
namespace {

constexpr int kChunk = 1 << LazyOccupancy::kChunkShift;

int bitOf(const Eigen::Vector3i& c) {
  return (c.x() & (kChunk - 1)) | ((c.y() & (kChunk - 1)) << 4) | ((c.z() & (kChunk - 1)) << 8);
}

// Squared distance in cells from c to the box [lo, hi].
double squaredDistanceToBox(const Eigen::Vector3i& c, const Eigen::Vector3i& lo,
                            const Eigen::Vector3i& hi) {
  double sq = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = c[a] < lo[a] ? lo[a] - c[a] : c[a] > hi[a] ? c[a] - hi[a] : 0;
    sq += d * d;
  }
  return sq;
}

}  // namespace

// A superchunk's border cells and nanoflann's exact KD-tree over them (as NearestOccupied's).
struct LazyOccupancy::Tree {
  struct Points {
    const std::vector<Eigen::Vector3i>* cells;
    size_t kdtree_get_point_count() const { return cells->size(); }
    int kdtree_get_pt(size_t i, size_t axis) const { return (*cells)[i][static_cast<int>(axis)]; }
    template <typename Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<int, Points, double>, Points,
                                          3, uint32_t>;

  explicit Tree(std::vector<Eigen::Vector3i> border)
      : cells(std::move(border)),
        points{&cells},
        index(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}

  double nearest(const Eigen::Vector3i& c) const {
    const int query[3] = {c.x(), c.y(), c.z()};
    uint32_t found = 0;
    double sq = 0.0;
    index.knnSearch(query, 1, &found, &sq);
    return sq;
  }

  std::vector<Eigen::Vector3i> cells;
  Points points;
  Index index;
};

LazyOccupancy::LazyOccupancy(std::shared_ptr<const OccupancyParts> parts)
    : parts_(std::move(parts)), geometry_(parts_->geometry()) {
  for (int a = 0; a < 3; ++a) {
    chunks_size_[a] = (geometry_.size()[a] + kChunk - 1) >> kChunkShift;
    supers_size_[a] = (chunks_size_[a] + (1 << kSuperShift) - 1) >> kSuperShift;
  }
  const int64_t chunks = int64_t{chunks_size_.x()} * chunks_size_.y() * chunks_size_.z();
  table_ = zeroedArray<uint32_t>(static_cast<size_t>(chunks));
  // Which parts may reach which chunks, and what each superchunk's parts may occupy: two passes
  // over every part's chunks (count, then fill).
  const Eigen::Vector3i last = geometry_.size() - Eigen::Vector3i::Ones();
  const auto cellsOf = [&](int64_t p, Eigen::Vector3i* lo, Eigen::Vector3i* hi) {
    const auto box = parts_->partCells(p);
    *lo = box.first.cwiseMax(0);
    *hi = box.second.cwiseMin(last);
    return (lo->array() <= hi->array()).all();
  };
  first_.assign(static_cast<size_t>(chunks) + 1, 0);
  const int64_t count = parts_->partCount();
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<uint32_t> cursor;
    if (pass == 1) {
      for (size_t k = 1; k < first_.size(); ++k) first_[k] += first_[k - 1];
      part_list_.resize(first_.back());
      cursor.assign(first_.begin(), first_.end() - 1);
    }
    for (int64_t p = 0; p < count; ++p) {
      Eigen::Vector3i lo, hi;
      if (!cellsOf(p, &lo, &hi)) continue;
      const Eigen::Vector3i clo = chunkOf(lo), chi = chunkOf(hi);
      for (int z = clo.z(); z <= chi.z(); ++z)
        for (int y = clo.y(); y <= chi.y(); ++y)
          for (int x = clo.x(); x <= chi.x(); ++x) {
            const int64_t k = chunkIndex({x, y, z});
            if (pass == 0) {
              ++first_[static_cast<size_t>(k) + 1];
            } else {
              part_list_[cursor[static_cast<size_t>(k)]++] = p;
            }
          }
    }
  }
  // Superchunks: the chunks some part reaches, and the box its parts may occupy in it.
  std::vector<int32_t> super_of(
      static_cast<size_t>(int64_t{supers_size_.x()} * supers_size_.y() * supers_size_.z()), -1);
  for (int z = 0; z < chunks_size_.z(); ++z)
    for (int y = 0; y < chunks_size_.y(); ++y)
      for (int x = 0; x < chunks_size_.x(); ++x) {
        const int64_t k = chunkIndex({x, y, z});
        if (first_[static_cast<size_t>(k)] == first_[static_cast<size_t>(k) + 1]) continue;
        const Eigen::Vector3i s(x >> kSuperShift, y >> kSuperShift, z >> kSuperShift);
        int32_t& index = super_of[static_cast<size_t>(
            s.x() + supers_size_.x() * (s.y() + int64_t{supers_size_.y()} * s.z()))];
        if (index < 0) {
          index = static_cast<int32_t>(supers_.size());
          supers_.emplace_back();
          supers_.back().lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
          supers_.back().hi = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
        }
        Super& super = supers_[static_cast<size_t>(index)];
        super.chunks.push_back(k);
        const Eigen::Vector3i chunk_lo = Eigen::Vector3i(x, y, z) * kChunk;
        const Eigen::Vector3i chunk_hi = (chunk_lo.array() + (kChunk - 1)).min(last.array());
        for (uint32_t i = first_[static_cast<size_t>(k)]; i < first_[static_cast<size_t>(k) + 1];
             ++i) {
          Eigen::Vector3i lo, hi;
          cellsOf(part_list_[i], &lo, &hi);
          lo = lo.cwiseMax(chunk_lo);
          hi = hi.cwiseMin(chunk_hi);
          super.lo = super.lo.cwiseMin(lo);
          super.hi = super.hi.cwiseMax(hi);
        }
      }
}

LazyOccupancy::~LazyOccupancy() = default;

uint32_t LazyOccupancy::chunkEntry(int64_t k) const {
  uint32_t& entry = table_[static_cast<size_t>(k)];
  if (entry != kUnknown) return entry;
  ++chunks_computed_;
  if (first_[static_cast<size_t>(k)] == first_[static_cast<size_t>(k) + 1]) {
    entry = kEmpty;
    return entry;
  }
  const Eigen::Vector3i chunk(static_cast<int>(k % chunks_size_.x()),
                              static_cast<int>((k / chunks_size_.x()) % chunks_size_.y()),
                              static_cast<int>(k / (int64_t{chunks_size_.x()} * chunks_size_.y())));
  const Eigen::Vector3i lo = chunk * kChunk;
  GridWindow window(geometry_, lo, lo + Eigen::Vector3i::Constant(kChunk - 1));
  for (uint32_t i = first_[static_cast<size_t>(k)]; i < first_[static_cast<size_t>(k) + 1]; ++i) {
    parts_->voxelize(part_list_[i], window);
  }
  std::array<uint64_t, 64> bits{};
  size_t occupied = 0;
  Eigen::Vector3i c;
  for (c.z() = window.lo().z(); c.z() <= window.hi().z(); ++c.z())
    for (c.y() = window.lo().y(); c.y() <= window.hi().y(); ++c.y())
      for (c.x() = window.lo().x(); c.x() <= window.hi().x(); ++c.x()) {
        if (!window.occupied(c)) continue;
        const int b = bitOf(c);
        bits[static_cast<size_t>(b >> 6)] |= uint64_t{1} << (b & 63);
        ++occupied;
      }
  if (occupied == 0) {
    entry = kEmpty;
  } else if (occupied == window.cells().size()) {
    entry = kFull;
  } else {
    bits_.push_back(bits);
    entry = static_cast<uint32_t>(bits_.size() + 2);
  }
  return entry;
}

bool LazyOccupancy::occupiedUnlocked(const Eigen::Vector3i& c) const {
  const uint32_t e = chunkEntry(chunkIndex(chunkOf(c)));
  if (e == kEmpty) return false;
  if (e == kFull) return true;
  const int b = bitOf(c);
  return (bits_[e - 3][static_cast<size_t>(b >> 6)] >> (b & 63)) & 1;
}

bool LazyOccupancy::occupied(const Eigen::Vector3i& c) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return occupiedUnlocked(c);
}

bool LazyOccupancy::mayBeOccupied(const Eigen::Vector3i& lo_in,
                                  const Eigen::Vector3i& hi_in) const {
  const Eigen::Vector3i lo = lo_in.cwiseMax(0);
  const Eigen::Vector3i hi = hi_in.cwiseMin(geometry_.size() - Eigen::Vector3i::Ones());
  if (!(lo.array() <= hi.array()).all()) return false;
  const std::lock_guard<std::mutex> lock(mutex_);
  const Eigen::Vector3i clo = chunkOf(lo), chi = chunkOf(hi);
  for (int z = clo.z(); z <= chi.z(); ++z)
    for (int y = clo.y(); y <= chi.y(); ++y)
      for (int x = clo.x(); x <= chi.x(); ++x) {
        const int64_t k = chunkIndex({x, y, z});
        if (table_[static_cast<size_t>(k)] == kEmpty) continue;  // computed: nothing there
        for (uint32_t i = first_[static_cast<size_t>(k)]; i < first_[static_cast<size_t>(k) + 1];
             ++i) {
          const auto box = parts_->partCells(part_list_[i]);
          if ((box.first.array() <= hi.array()).all() && (box.second.array() >= lo.array()).all()) {
            return true;
          }
        }
      }
  return false;
}

void LazyOccupancy::fill(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, uint8_t* out) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const Eigen::Vector3i extent = hi - lo + Eigen::Vector3i::Ones();
  const Eigen::Vector3i clo = chunkOf(lo), chi = chunkOf(hi);
  for (int z = clo.z(); z <= chi.z(); ++z)
    for (int y = clo.y(); y <= chi.y(); ++y)
      for (int x = clo.x(); x <= chi.x(); ++x) {
        const uint32_t e = chunkEntry(chunkIndex({x, y, z}));
        if (e == kEmpty) continue;
        const Eigen::Vector3i chunk_lo = Eigen::Vector3i(x, y, z) * kChunk;
        const Eigen::Vector3i a = chunk_lo.cwiseMax(lo);
        const Eigen::Vector3i b = (chunk_lo + Eigen::Vector3i::Constant(kChunk - 1)).cwiseMin(hi);
        Eigen::Vector3i c;
        for (c.z() = a.z(); c.z() <= b.z(); ++c.z())
          for (c.y() = a.y(); c.y() <= b.y(); ++c.y())
            for (c.x() = a.x(); c.x() <= b.x(); ++c.x()) {
              bool set = e == kFull;
              if (!set) {
                const int bit = bitOf(c);
                set = (bits_[e - 3][static_cast<size_t>(bit >> 6)] >> (bit & 63)) & 1;
              }
              if (set) {
                out[(c.x() - lo.x()) +
                    int64_t{extent.x()} *
                        ((c.y() - lo.y()) + int64_t{extent.y()} * (c.z() - lo.z()))] = 1;
              }
            }
      }
}

bool LazyOccupancy::anyOccupied() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (any_ < 0) {
    any_ = 0;
    for (const Super& s : supers_) {
      for (int64_t k : s.chunks) {
        if (chunkEntry(k) != kEmpty) {
          any_ = 1;
          return true;
        }
      }
    }
  }
  return any_ == 1;
}

void LazyOccupancy::buildTree(Super& s) const {
  s.built = true;
  std::vector<Eigen::Vector3i> border;
  const Eigen::Vector3i& n = geometry_.size();
  // Each chunk with a margin of one cell as bytes: the six face neighbours of a cell are then
  // three strides away instead of a chunk lookup each.
  std::vector<uint8_t> region;
  for (int64_t k : s.chunks) {
    const uint32_t e = chunkEntry(k);
    if (e == kEmpty) continue;
    const Eigen::Vector3i chunk(
        static_cast<int>(k % chunks_size_.x()),
        static_cast<int>((k / chunks_size_.x()) % chunks_size_.y()),
        static_cast<int>(k / (int64_t{chunks_size_.x()} * chunks_size_.y())));
    const Eigen::Vector3i lo = chunk * kChunk;
    const Eigen::Vector3i hi = (lo.array() + (kChunk - 1)).min(n.array() - 1);
    const Eigen::Vector3i rlo = (lo.array() - 1).max(0);
    const Eigen::Vector3i rhi = (hi.array() + 1).min(n.array() - 1);
    const Eigen::Vector3i ext = rhi - rlo + Eigen::Vector3i::Ones();
    region.assign(static_cast<size_t>(ext.prod()), 0);
    const int64_t sy = ext.x(), sz = int64_t{ext.x()} * ext.y();
    const auto at = [&](const Eigen::Vector3i& c) {
      return static_cast<size_t>((c.x() - rlo.x()) + sy * (c.y() - rlo.y()) +
                                 sz * (c.z() - rlo.z()));
    };
    Eigen::Vector3i c;
    for (c.z() = lo.z(); c.z() <= hi.z(); ++c.z())
      for (c.y() = lo.y(); c.y() <= hi.y(); ++c.y())
        for (c.x() = lo.x(); c.x() <= hi.x(); ++c.x()) {
          const int b = bitOf(c);
          region[at(c)] =
              e == kFull || ((bits_[e - 3][static_cast<size_t>(b >> 6)] >> (b & 63)) & 1);
        }
    // The margin, a face at a time, only where a cell of the chunk's face is occupied (the others
    // never look across it): a neighbouring chunk is computed only when a border cell needs it.
    for (int a = 0; a < 3; ++a) {
      for (int side = 0; side < 2; ++side) {
        const int face = side == 0 ? lo[a] : hi[a];
        const int across = side == 0 ? lo[a] - 1 : hi[a] + 1;
        if (across < 0 || across >= n[a]) continue;
        Eigen::Vector3i flo = lo, fhi = hi;
        flo[a] = fhi[a] = face;
        bool any = false;
        for (c.z() = flo.z(); c.z() <= fhi.z() && !any; ++c.z())
          for (c.y() = flo.y(); c.y() <= fhi.y() && !any; ++c.y())
            for (c.x() = flo.x(); c.x() <= fhi.x() && !any; ++c.x()) any = region[at(c)] != 0;
        if (!any) continue;
        flo[a] = fhi[a] = across;
        for (c.z() = flo.z(); c.z() <= fhi.z(); ++c.z())
          for (c.y() = flo.y(); c.y() <= fhi.y(); ++c.y())
            for (c.x() = flo.x(); c.x() <= fhi.x(); ++c.x()) region[at(c)] = occupiedUnlocked(c);
      }
    }
    for (c.z() = lo.z(); c.z() <= hi.z(); ++c.z())
      for (c.y() = lo.y(); c.y() <= hi.y(); ++c.y())
        for (c.x() = lo.x(); c.x() <= hi.x(); ++c.x()) {
          const int64_t i = static_cast<int64_t>(at(c));
          if (!region[static_cast<size_t>(i)]) continue;
          // A face neighbour inside the grid that is free (outside the grid does not count).
          const bool is_border = (c.x() > 0 && !region[static_cast<size_t>(i - 1)]) ||
                                 (c.x() + 1 < n.x() && !region[static_cast<size_t>(i + 1)]) ||
                                 (c.y() > 0 && !region[static_cast<size_t>(i - sy)]) ||
                                 (c.y() + 1 < n.y() && !region[static_cast<size_t>(i + sy)]) ||
                                 (c.z() > 0 && !region[static_cast<size_t>(i - sz)]) ||
                                 (c.z() + 1 < n.z() && !region[static_cast<size_t>(i + sz)]);
          if (is_border) border.push_back(c);
        }
  }
  if (!border.empty()) s.tree = std::make_unique<Tree>(std::move(border));
}

double LazyOccupancy::squaredDistance_cells(const Eigen::Vector3i& c) const {
  const int64_t index = geometry_.flatIndex(c);
  constexpr uint64_t kValid = uint64_t{1} << 63, kIndexMask = (uint64_t{1} << 31) - 1;
  std::atomic<uint64_t>& slot =
      memo_[(static_cast<uint64_t>(index) * 0x9E3779B97F4A7C15ull) >> (64 - kMemoBits)];
  const uint64_t memo = slot.load(std::memory_order_relaxed);
  if ((memo & kValid) && (memo & kIndexMask) == static_cast<uint64_t>(index)) {
    return static_cast<double>((memo & ~kValid) >> 31);
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  double best = std::numeric_limits<double>::infinity();
  if (occupiedUnlocked(c)) {
    best = 0.0;
  } else {
    std::vector<std::pair<double, size_t>> order;
    order.reserve(supers_.size());
    for (size_t i = 0; i < supers_.size(); ++i) {
      order.emplace_back(squaredDistanceToBox(c, supers_[i].lo, supers_[i].hi), i);
    }
    std::sort(order.begin(), order.end());
    for (const auto& [bound, i] : order) {
      if (bound >= best) break;
      Super& s = supers_[i];
      if (!s.built) buildTree(s);
      if (s.tree) best = std::min(best, s.tree->nearest(c));
    }
  }
  if (best < 2147483648.0) {
    slot.store(kValid | (static_cast<uint64_t>(best) << 31) | static_cast<uint64_t>(index),
               std::memory_order_relaxed);
  }
  return best;
}

int64_t LazyOccupancy::chunksComputed() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return chunks_computed_;
}

int64_t LazyOccupancy::bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  int64_t total =
      static_cast<int64_t>(first_.size() * sizeof(uint32_t) + part_list_.size() * sizeof(int64_t) +
                           bits_.capacity() * sizeof(bits_[0])) +
      int64_t{chunks_size_.x()} * chunks_size_.y() * chunks_size_.z() * 4;
  for (const Super& s : supers_) {
    if (s.tree) total += static_cast<int64_t>(s.tree->cells.size()) * 24;  // cells and index
  }
  return total;
}

}  // namespace uavsim::planning
