#include "planning/distance_field.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace uavsim::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One Felzenszwalb-Huttenlocher pass: out[q] = min_p (q - p)^2 + f[p] over a line of n
// samples. v, z are scratch of size n and n + 1.
void lowerEnvelope(const double* f, int n, double* out, int* v, double* z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    const double fq = f[q] + static_cast<double>(q) * q;
    double s;
    while (true) {
      const int p = v[k];
      s = (fq - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;  // z[0] = -inf stops this at k = 0
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    std::fill(out, out + n, kInf);
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    out[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

namespace {

// The y and z passes: lowerEnvelope along every line of n samples `stride` apart, the lines
// starting at a * outer_stride + b. Lines with consecutive b are processed kBatch at a time so
// that the strided loads and stores read and write contiguous runs (the same arithmetic, in a
// cache-friendly order). T is the storage: float when every value is an integer below 2^24
// (then exact), double otherwise.
template <typename T>
void envelopePass(T* sq, int n, int64_t stride, int64_t lines_outer, int64_t outer_stride,
                  int64_t lines_inner) {
  constexpr int64_t kBatch = 64;
  std::vector<double> f(static_cast<size_t>(n) * kBatch), out(n), z(n + 1);
  std::vector<int> v(n);
  std::vector<uint8_t> finite(kBatch);
  for (int64_t a = 0; a < lines_outer; ++a) {
    for (int64_t b0 = 0; b0 < lines_inner; b0 += kBatch) {
      const int64_t width = std::min(kBatch, lines_inner - b0);
      const int64_t base = a * outer_stride + b0;
      std::fill(finite.begin(), finite.end(), 0);
      for (int q = 0; q < n; ++q) {
        const T* row = sq + base + q * stride;
        for (int64_t w = 0; w < width; ++w) {
          const double value = static_cast<double>(row[w]);
          f[static_cast<size_t>(w) * n + q] = value;
          finite[w] |= value != kInf;
        }
      }
      for (int64_t w = 0; w < width; ++w) {
        if (!finite[w]) continue;  // a line without obstacles stays infinite
        lowerEnvelope(f.data() + w * n, n, out.data(), v.data(), z.data());
        for (int q = 0; q < n; ++q) sq[base + q * stride + w] = static_cast<T>(out[q]);
      }
    }
  }
}

}  // namespace

DistanceField::DistanceField(const OccupancyGrid& grid, Storage storage)
    : geometry_(grid.geometry()), has_obstacles_(grid.occupiedCount() > 0) {
  // Without obstacles every distance is +infinity: nothing is stored (see squaredDistance_cells).
  if (!has_obstacles_) return;
  if (storage == Storage::kOnDemand ||
      (storage == Storage::kAutomatic && grid.cellCount() > kDenseMaxCells)) {
    nearest_ = std::make_shared<const NearestOccupied>(grid);
    return;
  }
  const int nx = geometry_.size().x(), ny = geometry_.size().y(), nz = geometry_.size().z();
  const int64_t plane = int64_t{nx} * ny;
  const std::span<const uint8_t> occ = grid.data();

  const auto compute = [&](auto* sq) {
    using T = std::remove_pointer_t<decltype(sq)>;
    // x: the 1D distance to the nearest occupied cell of the row, by two sweeps.
    std::vector<double> line(nx);
    for (int64_t row = 0; row < plane / nx * nz; ++row) {
      const int64_t base = row * nx;
      double d = kInf;
      for (int i = 0; i < nx; ++i) {
        d = occ[base + i] ? 0.0 : d + 1.0;
        line[i] = d;
      }
      d = kInf;
      for (int i = nx - 1; i >= 0; --i) {
        d = occ[base + i] ? 0.0 : d + 1.0;
        const double m = std::min(line[i], d);
        sq[base + i] = static_cast<T>(m == kInf ? kInf : m * m);
      }
    }
    // y and z: envelopes along strided lines.
    if (ny > 1) envelopePass(sq, ny, nx, nz, plane, nx);
    if (nz > 1) envelopePass(sq, nz, plane, 1, 0, plane);
  };
  sq_cells_.resize(static_cast<size_t>(grid.cellCount()));
  // Every value is a sum of at most three squared extents: exact in float below 2^24.
  const double largest = double(nx) * nx + double(ny) * ny + double(nz) * nz;
  if (largest < 16777216.0) {
    compute(sq_cells_.data());
  } else {
    std::vector<double> sq(static_cast<size_t>(grid.cellCount()));
    compute(sq.data());
    for (size_t i = 0; i < sq.size(); ++i) sq_cells_[i] = static_cast<float>(sq[i]);
  }
}

DistanceField::DistanceField(std::shared_ptr<const LazyOccupancy> occupancy)
    : geometry_(occupancy->geometry()), has_obstacles_(occupancy->anyOccupied()) {
  if (has_obstacles_) lazy_ = std::move(occupancy);
}

void DistanceField::lattice(const Eigen::Vector3d& p_W, Eigen::Vector3i* i0, Eigen::Vector3i* i1,
                            Eigen::Vector3d* t, Eigen::Vector3i* clamped) const {
  const Eigen::Vector3d u =
      (p_W - geometry_.origin_W()) / geometry_.resolution_m() - Eigen::Vector3d::Constant(0.5);
  for (int a = 0; a < 3; ++a) {
    const int n = geometry_.size()[a];
    const double hi = n - 1;
    (*clamped)[a] = !(u[a] > 0 && u[a] < hi);
    const double c = std::clamp(std::isnan(u[a]) ? 0.0 : u[a], 0.0, hi);
    const int lo = std::min(static_cast<int>(std::floor(c)), std::max(0, n - 2));
    (*i0)[a] = lo;
    (*i1)[a] = std::min(lo + 1, n - 1);
    (*t)[a] = c - lo;
  }
}

double DistanceField::interpolate_m(const Eigen::Vector3d& p_W) const {
  if (!has_obstacles_) return kInf;
  Eigen::Vector3i i0, i1, clamped;
  Eigen::Vector3d t;
  lattice(p_W, &i0, &i1, &t, &clamped);
  double value = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3i c(corner & 1 ? i1.x() : i0.x(), corner & 2 ? i1.y() : i0.y(),
                            corner & 4 ? i1.z() : i0.z());
    const double w = (corner & 1 ? t.x() : 1 - t.x()) * (corner & 2 ? t.y() : 1 - t.y()) *
                     (corner & 4 ? t.z() : 1 - t.z());
    if (w != 0) value += w * distance_m(c);
  }
  return value;
}

Eigen::Vector3d DistanceField::gradient(const Eigen::Vector3d& p_W) const {
  Eigen::Vector3d grad = Eigen::Vector3d::Zero();
  if (!has_obstacles_) return grad;
  Eigen::Vector3i i0, i1, clamped;
  Eigen::Vector3d t;
  lattice(p_W, &i0, &i1, &t, &clamped);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3i c(corner & 1 ? i1.x() : i0.x(), corner & 2 ? i1.y() : i0.y(),
                            corner & 4 ? i1.z() : i0.z());
    const double d = distance_m(c);
    for (int a = 0; a < 3; ++a) {
      double w = (corner & (1 << a)) ? 1.0 : -1.0;  // d/dt of t or 1 - t
      for (int b = 0; b < 3; ++b) {
        if (b == a) continue;
        w *= (corner & (1 << b)) ? t[b] : 1 - t[b];
      }
      grad[a] += w * d;
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (clamped[a] || i0[a] == i1[a]) grad[a] = 0;
  }
  return grad / geometry_.resolution_m();
}

OccupancyGrid DistanceField::inflate(double radius_m) const {
  if (!(std::isfinite(radius_m) && radius_m >= 0)) {
    std::ostringstream msg;
    msg << "inflation radius must be a finite number of metres >= 0, got " << radius_m;
    throw std::invalid_argument(msg.str());
  }
  if (lazy_) {  // every cell: the dense grid, then as on demand
    OccupancyGrid grid(geometry_);
    const Eigen::Vector3i& n = geometry_.size();
    std::vector<uint8_t> layer(static_cast<size_t>(int64_t{n.x()} * n.y()));
    for (int z = 0; z < n.z(); ++z) {
      std::fill(layer.begin(), layer.end(), uint8_t{0});
      lazy_->fill({0, 0, z}, {n.x() - 1, n.y() - 1, z}, layer.data());
      for (size_t i = 0; i < layer.size(); ++i) {
        if (layer[i]) grid.setOccupiedAt(static_cast<int64_t>(i) + int64_t{z} * n.x() * n.y());
      }
    }
    return DistanceField(grid, Storage::kOnDemand).inflate(radius_m);
  }
  if (nearest_) {
    if (!stampingIsCheaper(static_cast<int64_t>(nearest_->border().size()), radius_m, geometry_)) {
      return DistanceField(nearest_->occupancy(), Storage::kDense).inflate(radius_m);
    }
    // The nearest occupied cell of a free cell borders free space (NearestOccupied), so the balls
    // around the border cover every cell the dense threshold blocks, and no other.
    OccupancyGrid blocked(nearest_->occupancy());
    const std::vector<Eigen::Vector3i> ball = inflationBall(radius_m, geometry_.resolution_m());
    for (const Eigen::Vector3i& c : nearest_->border()) {
      for (const Eigen::Vector3i& d : ball) {
        const Eigen::Vector3i b = c + d;
        if (geometry_.contains(b)) blocked.setOccupiedAt(geometry_.flatIndex(b));
      }
    }
    return blocked;
  }
  OccupancyGrid blocked(geometry_);
  const double r_cells = radius_m / geometry_.resolution_m();
  // Squared distances are integers: the largest blocked one is the largest integer strictly
  // below r^2, with a relative tolerance so that r = 1.5 m at 0.5 m blocks up to 8, not 9.
  const double r2 = r_cells * r_cells;
  const double limit = std::ceil(r2 * (1 - 1e-12)) - 1;
  for (size_t i = 0; i < sq_cells_.size(); ++i) {
    if (sq_cells_[i] == 0 || sq_cells_[i] <= limit) blocked.setOccupiedAt(static_cast<int64_t>(i));
  }
  return blocked;
}

bool DistanceField::stampingIsCheaper(int64_t cells, double radius_m,
                                      const GridGeometry& geometry) {
  // The ball's bounding cube, a bound on its cells.
  const double reach_cells = std::floor(radius_m / geometry.resolution_m()) + 1;
  return static_cast<double>(cells) * std::pow(2 * reach_cells + 1, 3) <=
         4.0 * static_cast<double>(geometry.cellCount());
}

std::vector<Eigen::Vector3i> DistanceField::inflationBall(double radius_m, double resolution_m) {
  const double r_cells = radius_m / resolution_m;
  const double limit = std::ceil(r_cells * r_cells * (1 - 1e-12)) - 1;
  const int reach = static_cast<int>(std::floor(std::sqrt(std::max(limit, 0.0))));
  std::vector<Eigen::Vector3i> ball;
  for (int k = -reach; k <= reach; ++k) {
    for (int j = -reach; j <= reach; ++j) {
      for (int i = -reach; i <= reach; ++i) {
        const int d2 = i * i + j * j + k * k;
        if (d2 == 0 || d2 <= limit) ball.emplace_back(i, j, k);
      }
    }
  }
  return ball;
}

}  // namespace uavsim::planning
