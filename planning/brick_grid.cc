#include "planning/brick_grid.h"

#include <algorithm>
#include <cstring>

#include "planning/grid_moves.h"

namespace uavsim::planning {
namespace {

Eigen::Vector3i shiftRight(const Eigen::Vector3i& v, int shift) {
  return {v.x() >> shift, v.y() >> shift, v.z() >> shift};
}

}  // namespace

bool OccupancyGridSource::mayBeBlocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const {
  if (grid_.occupiedCount() == 0) return false;
  const GridGeometry& g = grid_.geometry();
  const int64_t row = hi.x() - lo.x() + 1;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      const int64_t begin = g.flatIndex({lo.x(), y, z});
      if (std::memchr(grid_.data().data() + begin, 1, static_cast<size_t>(row)) != nullptr) {
        return true;
      }
    }
  }
  return false;
}

void OccupancyGridSource::blocked(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                                  uint8_t* out) const {
  const GridGeometry& g = grid_.geometry();
  const int64_t row = hi.x() - lo.x() + 1;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      std::memcpy(out, grid_.data().data() + g.flatIndex({lo.x(), y, z}), static_cast<size_t>(row));
      out += row;
    }
  }
}

BrickGrid::BrickGrid(const GridGeometry& geometry, std::shared_ptr<const BlockedSource> source)
    : geometry_(geometry), source_(std::move(source)) {
  for (int a = 0; a < 3; ++a) {
    bricks_size_[a] = (geometry.size()[a] + (1 << kBrickShift) - 1) >> kBrickShift;
  }
  table_ = zeroedArray<uint32_t>(
      static_cast<size_t>(int64_t{bricks_size_.x()} * bricks_size_.y() * bricks_size_.z()));
  bricks_.push_back(std::make_unique<Brick[]>(kPageSize));
  Brick& clear = bricks_[0][kClearBrick];
  clear.clear.fill(~uint64_t{0});
  Brick& blocked = bricks_[0][kBlockedBrick];
  blocked.blocked.fill(~uint64_t{0});
  brick_count_ = 3;
}

BrickGrid::BrickGrid(const OccupancyGrid& blocked)
    : BrickGrid(blocked.geometry(), std::make_shared<OccupancyGridSource>(blocked)) {}

uint32_t BrickGrid::computeChunk(const Eigen::Vector3i& c) const {
  ++chunks_computed_;
  const Eigen::Vector3i& n = geometry_.size();
  const Eigen::Vector3i lo = shiftRight(c, kChunkShift) * (1 << kChunkShift);
  const Eigen::Vector3i hi = (lo.array() + ((1 << kChunkShift) - 1)).min(n.array() - 1).matrix();
  // The chunk and a margin of one cell (for the clear bits), clipped to the grid; outside it is
  // blocked.
  const Eigen::Vector3i elo = lo.array() - 1, ehi = hi.array() + 1;
  const Eigen::Vector3i ext = ehi - elo + Eigen::Vector3i::Ones();
  const Eigen::Vector3i clo = elo.cwiseMax(0), chi = ehi.cwiseMin(n - Eigen::Vector3i::Ones());
  const Eigen::Vector3i cext = chi - clo + Eigen::Vector3i::Ones();
  const size_t cells = static_cast<size_t>(ext.prod());
  const bool may = source_->mayBeBlocked(clo, chi);
  const Eigen::Vector3i blo = shiftRight(lo, kBrickShift);
  const Eigen::Vector3i bhi = shiftRight(hi, kBrickShift);
  const auto brickIndexOf = [&](int bx, int by, int bz) {
    return bx + bricks_size_.x() * (by + int64_t{bricks_size_.y()} * bz);
  };
  if (!may && clo == elo && chi == ehi && ((hi - lo).array() == (1 << kChunkShift) - 1).all()) {
    // Free with its margin, away from the grid's faces: every brick is the shared clear one.
    for (int bz = blo.z(); bz <= bhi.z(); ++bz)
      for (int by = blo.y(); by <= bhi.y(); ++by)
        for (int bx = blo.x(); bx <= bhi.x(); ++bx) table_[brickIndexOf(bx, by, bz)] = kClearBrick;
    return kClearBrick;
  }
  scratch_.assign(cells, 1);
  {
    std::vector<uint8_t>& inner = dilated_;
    inner.assign(static_cast<size_t>(cext.prod()), 0);
    if (may) source_->blocked(clo, chi, inner.data());
    const Eigen::Vector3i off = clo - elo;
    for (int z = 0; z < cext.z(); ++z) {
      for (int y = 0; y < cext.y(); ++y) {
        std::memcpy(&scratch_[static_cast<size_t>(
                        off.x() + ext.x() * (off.y() + y + ext.y() * int64_t{off.z() + z}))],
                    &inner[static_cast<size_t>(cext.x() * (y + int64_t{cext.y()} * z))],
                    static_cast<size_t>(cext.x()));
      }
    }
  }
  // Dilate the blocked cells by the 3 x 3 x 3 box, one axis at a time: a cell is clear when
  // nothing within one step along every axis is blocked.
  const auto at = [&](int x, int y, int z) {
    return static_cast<size_t>(x + ext.x() * (y + int64_t{ext.y()} * z));
  };
  dilated_ = scratch_;
  std::vector<uint8_t> tmp(cells, 1);
  for (int z = 0; z < ext.z(); ++z)
    for (int y = 0; y < ext.y(); ++y)
      for (int x = 1; x + 1 < ext.x(); ++x)
        tmp[at(x, y, z)] =
            dilated_[at(x - 1, y, z)] | dilated_[at(x, y, z)] | dilated_[at(x + 1, y, z)];
  for (int z = 0; z < ext.z(); ++z)
    for (int y = 1; y + 1 < ext.y(); ++y)
      for (int x = 0; x < ext.x(); ++x)
        dilated_[at(x, y, z)] = tmp[at(x, y - 1, z)] | tmp[at(x, y, z)] | tmp[at(x, y + 1, z)];
  for (int z = 1; z + 1 < ext.z(); ++z)
    for (int y = 0; y < ext.y(); ++y)
      for (int x = 0; x < ext.x(); ++x)
        tmp[at(x, y, z)] =
            dilated_[at(x, y, z - 1)] | dilated_[at(x, y, z)] | dilated_[at(x, y, z + 1)];

  // Pack the chunk's bricks.
  uint32_t wanted = kUnknown;
  for (int bz = blo.z(); bz <= bhi.z(); ++bz) {
    for (int by = blo.y(); by <= bhi.y(); ++by) {
      for (int bx = blo.x(); bx <= bhi.x(); ++bx) {
        Brick b;
        b.blocked.fill(~uint64_t{0});
        for (int k = 0; k < 8; ++k) {
          const int z = (bz << kBrickShift) + k;
          if (z > hi.z()) break;
          uint64_t blocked_bits = ~uint64_t{0}, clear_bits = 0;
          for (int j = 0; j < 8; ++j) {
            const int y = (by << kBrickShift) + j;
            if (y > hi.y()) break;
            for (int i = 0; i < 8; ++i) {
              const int x = (bx << kBrickShift) + i;
              if (x > hi.x()) break;
              const size_t e = at(x - elo.x(), y - elo.y(), z - elo.z());
              const uint64_t bit = uint64_t{1} << (i | (j << 3));
              if (!scratch_[e]) blocked_bits &= ~bit;
              if (!tmp[e]) clear_bits |= bit;
            }
          }
          b.blocked[k] = blocked_bits;
          b.clear[k] = clear_bits;
        }
        uint32_t entry;
        const auto all = [](const std::array<uint64_t, 8>& w, uint64_t v) {
          return std::all_of(w.begin(), w.end(), [&](uint64_t x) { return x == v; });
        };
        if (all(b.blocked, 0) && all(b.clear, ~uint64_t{0})) {
          entry = kClearBrick;
        } else if (all(b.blocked, ~uint64_t{0})) {
          entry = kBlockedBrick;
        } else {
          if ((brick_count_ & (kPageSize - 1)) == 0) {
            bricks_.push_back(std::make_unique<Brick[]>(kPageSize));
          }
          entry = brick_count_++;
          bricks_[entry >> kPageShift][entry & (kPageSize - 1)] = b;
        }
        table_[brickIndexOf(bx, by, bz)] = entry;
        if (shiftRight(c, kBrickShift) == Eigen::Vector3i(bx, by, bz)) wanted = entry;
      }
    }
  }
  return wanted;
}

uint32_t BrickGrid::freeNeighbourhood(const Eigen::Vector3i& c) const {
  uint32_t mask = 0;
  const int iy = c.y() & 7, iz = c.z() & 7;
  if (iy > 0 && iy < 7 && iz > 0 && iz < 7 && contains(c)) {
    // The three layers and rows share c's brick along y and z: one brick (two at an x face).
    const int ix = c.x() & 7;
    if (ix > 0 && ix < 7) {
      const Brick& b = brick(c);
      const int shift = (ix - 1) + ((iy - 1) << 3);
      for (int dz = 0; dz < 3; ++dz) {
        const uint64_t free = ~b.blocked[iz - 1 + dz] >> shift;
        mask |= static_cast<uint32_t>(
            ((free & 7) | ((free >> 8) & 7) << 3 | ((free >> 16) & 7) << 6) << (9 * dz));
      }
      return mask;
    }
  }
  // At a brick's face: each row from the bricks holding it, each brick looked up once (rows of
  // the same layer of bricks share them).
  const Eigen::Vector3i& n = geometry_.size();
  const int x = c.x(), ix = x & 7;
  for (int dz = -1; dz <= 1; ++dz) {
    const int z = c.z() + dz;
    if (z < 0 || z >= n.z()) continue;
    const Brick* middle = nullptr;
    const Brick* left = nullptr;
    const Brick* right = nullptr;
    int brick_y = -1;
    for (int dy = -1; dy <= 1; ++dy) {
      const int y = c.y() + dy;
      if (y < 0 || y >= n.y()) continue;
      if ((y >> 3) != brick_y) {
        brick_y = y >> 3;
        middle = &brick({x, y, z});
        left = ix == 0 && x > 0 ? &brick({x - 1, y, z}) : nullptr;
        right = ix == 7 && x + 1 < n.x() ? &brick({x + 1, y, z}) : nullptr;
      }
      const int row = (y & 7) << 3;
      const uint64_t here = ~middle->blocked[z & 7] >> row;
      uint32_t bits;
      if (ix >= 1 && ix <= 6) {
        bits = static_cast<uint32_t>((here >> (ix - 1)) & 7);
      } else if (ix == 0) {
        bits = static_cast<uint32_t>(here & 3) << 1;
        if (left) bits |= static_cast<uint32_t>((~left->blocked[z & 7] >> (row + 7)) & 1);
      } else {
        bits = static_cast<uint32_t>((here >> 6) & 3);
        if (right) bits |= static_cast<uint32_t>((~right->blocked[z & 7] >> row) & 1) << 2;
      }
      mask |= bits << (3 * (dy + 1) + 9 * (dz + 1));
    }
  }
  return mask;
}

OccupancyGrid BrickGrid::toOccupancyGrid() const {
  OccupancyGrid grid(geometry_);
  const Eigen::Vector3i& n = geometry_.size();
  Eigen::Vector3i c;
  for (c.z() = 0; c.z() < n.z(); ++c.z()) {
    for (c.y() = 0; c.y() < n.y(); ++c.y()) {
      for (c.x() = 0; c.x() < n.x(); ++c.x()) {
        if (isBlocked(c)) grid.setOccupiedAt(geometry_.flatIndex(c));
      }
    }
  }
  return grid;
}

int64_t BrickGrid::bytes() const {
  return int64_t{bricks_size_.x()} * bricks_size_.y() * bricks_size_.z() *
             int64_t{sizeof(uint32_t)} +
         static_cast<int64_t>(bricks_.size()) * kPageSize * int64_t{sizeof(Brick)};
}

}  // namespace uavsim::planning
