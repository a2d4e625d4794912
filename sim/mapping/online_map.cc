#include "sim/mapping/online_map.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <fstream>
#if defined(__x86_64__)
#include <immintrin.h>
#endif
#include <limits>
#include <sstream>

namespace uavsim::sim {
namespace {

octomap::point3d toOcto(const Eigen::Vector3d& p) {
  return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z()));
}

}  // namespace

struct OnlineMap::Impl {
  explicit Impl(double resolution_m) : tree(resolution_m) {}
  // OctoMap's key arithmetic and sensor model; its nodes are made only when the map is written.
  octomap::OcTree tree;
  std::vector<octomap::point3d> ends;
  // Discretised scans: an open-addressing table of the distinct end cells' packed keys (kEmpty:
  // a free slot) with their index in discrete_ends, their centres, and whether a hit ends there.
  // Kept from scan to scan, so a scan allocates nothing.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  std::vector<std::uint64_t> end_keys;
  std::vector<std::uint32_t> end_slots;
  std::vector<Eigen::Vector3d> discrete_ends;
  std::vector<std::uint8_t> discrete_hits;
  // Key of grid cell (0, 0, 0), the grid's size in cells and its flat strides.
  octomap::OcTreeKey origin_key;
  int size[3] = {0, 0, 0};
  std::int64_t stride[3] = {0, 0, 0};
  float hit_log = 0.0f;
  float miss_log = 0.0f;
  float lo = 0.0f;
  float hi = 0.0f;
  float threshold = 0.0f;

  octomap::OcTreeKey keyOf(std::int64_t flat) const {
    const std::int64_t x = flat % size[0];
    const std::int64_t y = (flat / size[0]) % size[1];
    const std::int64_t z = flat / stride[2];
    return octomap::OcTreeKey(static_cast<octomap::key_type>(origin_key[0] + x),
                              static_cast<octomap::key_type>(origin_key[1] + y),
                              static_cast<octomap::key_type>(origin_key[2] + z));
  }
};

OnlineMap::OnlineMap(const planning::OccupancyGrid& prior)
    : impl_(std::make_unique<Impl>(prior.resolution_m())),
      prior_(prior),
      grid_(prior),
      observed_(static_cast<std::size_t>(prior.cellCount()), 0),
      sensed_(static_cast<std::size_t>(prior.cellCount()), 0),
      log_odds_(static_cast<std::size_t>(prior.cellCount()), 0.0f),
      free_clamped_(static_cast<std::size_t>(prior.cellCount() + 63) / 64, 0),
      visit_(static_cast<std::size_t>(prior.cellCount()), 0) {
  const planning::GridGeometry& g = prior.geometry();
  const double res = g.resolution_m();
  // The shift that puts the grid's origin on a multiple of the resolution.
  const Eigen::Vector3d origin_M = (g.origin_W().array() / res).round() * res;
  offset_W_ = g.origin_W() - origin_M;
  Impl& m = *impl_;
  const octomap::OcTree& tree = m.tree;
  tree.coordToKeyChecked(toOcto(origin_M + Eigen::Vector3d::Constant(0.5 * res)), m.origin_key);
  for (int k = 0; k < 3; ++k) m.size[k] = g.size()[k];
  m.stride[0] = 1;
  m.stride[1] = m.size[0];
  m.stride[2] = std::int64_t{m.size[0]} * m.size[1];
  m.hit_log = tree.getProbHitLog();
  m.miss_log = tree.getProbMissLog();
  m.lo = tree.getClampingThresMinLog();
  m.hi = tree.getClampingThresMaxLog();
  m.threshold = tree.getOccupancyThresLog();
  // The prior, as certain as the sensor model allows.
  for (std::int64_t i = 0; i < prior.cellCount(); ++i) {
    if (!prior.occupiedAt(i)) continue;
    const std::size_t c = static_cast<std::size_t>(i);
    observed_[c] = 1;
    sensed_[c] = 1;
    log_odds_[c] = m.hi;
  }
}

OnlineMap::~OnlineMap() = default;

std::span<const std::int64_t> OnlineMap::changedSince(std::uint64_t revision) const {
  if (revision >= changes_.size()) return {};
  return std::span<const std::int64_t>(changes_).subspan(static_cast<std::size_t>(revision));
}

void OnlineMap::update(std::int64_t flat, bool occupied) {
  const Impl& m = *impl_;
  const std::size_t i = static_cast<std::size_t>(flat);
  const float was = log_odds_[i];
  const float now = std::clamp(was + (occupied ? m.hit_log : m.miss_log), m.lo, m.hi);
  if (now == was) return;  // clamped: OctoMap would not change the node either
  log_odds_[i] = now;
  observed_[i] = 1;
  const std::uint64_t bit = std::uint64_t{1} << (i & 63);
  if (now <= m.lo) {
    free_clamped_[i >> 6] |= bit;
  } else {
    free_clamped_[i >> 6] &= ~bit;
  }
  const std::uint8_t state = now > m.threshold ? 1 : 0;
  if (state == sensed_[i]) return;
  sensed_[i] = state;
  const bool cell = state || prior_.occupiedAt(flat);
  if (cell != grid_.occupiedAt(flat)) {
    grid_.setOccupiedAt(flat, cell);
    changes_.push_back(flat);
  }
}

namespace {

// One ray's traversal: the state computeRayKeys starts from, in the grid's cells.
struct RayWalk {
  double t[3];    // the ray's parameter at its next crossing of each axis (tMax)
  double d[3];    // between two crossings (tDelta)
  double length;  // beyond it the ray has ended
  int step[3];    // -1, 0 or 1
  int c[3];       // the cell, in the grid's indices (outside it too)
  int end[3];     // the end's cell: the ray stops on entering it
  int leave[3];   // c[i] == leave[i]: out of the grid for good
  int enter[3];   // c[i] == enter[i]: the axis comes into the grid
  int outside;    // axes on which c is outside the grid
  std::int64_t flat;
  std::int64_t flat_step[3];
};

constexpr int kNever = std::numeric_limits<int>::min();

// The grid in the octree's keys, and the scan's origin.
struct WalkFrame {
  const octomap::OcTree& tree;
  octomap::OcTreeKey origin_key;  // of grid cell (0, 0, 0)
  int size[3];
  std::int64_t stride[3];
  octomap::point3d origin;
  octomap::OcTreeKey key_origin;
  // computeRayKeys's first border of each axis, for rays of negative and of positive step (the
  // same for every ray of a scan).
  double border[3][2];
};

// computeRayKeys's initialisation for the ray from f.origin to `end`; false when it crosses no
// cell of the grid. Always inlined, so that it is compiled for the instructions of its caller
// (the same IEEE operations either way).
__attribute__((always_inline)) inline bool startWalk(const WalkFrame& f,
                                                     const octomap::point3d& end, RayWalk& w) {
  const octomap::OcTree& tree = f.tree;
  const octomap::point3d& origin = f.origin;
  octomap::OcTreeKey key_end;
  // Rays with an end beyond the octree's keys are skipped, as computeRayKeys skips them
  // (without its warning on stderr for each).
  if (!tree.coordToKeyChecked(end, key_end)) return false;
  if (f.key_origin == key_end) return false;
  octomap::point3d direction = (end - origin);
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  w.length = length;
  w.outside = 0;
  for (unsigned i = 0; i < 3; ++i) {
    if (direction(i) > 0.0) {
      w.step[i] = 1;
    } else if (direction(i) < 0.0) {
      w.step[i] = -1;
    } else {
      w.step[i] = 0;
    }
    if (w.step[i] != 0) {
      w.t[i] = (f.border[i][w.step[i] > 0] - origin(i)) / direction(i);
      w.d[i] = tree.getResolution() / std::fabs(direction(i));
    } else {
      w.t[i] = std::numeric_limits<double>::max();
      w.d[i] = std::numeric_limits<double>::max();
    }
    const int k0 = static_cast<int>(f.origin_key[i]);
    w.c[i] = static_cast<int>(f.key_origin[i]) - k0;
    w.end[i] = static_cast<int>(key_end[i]) - k0;
    const bool out = w.c[i] < 0 || w.c[i] >= f.size[i];
    // Outside the grid on this axis and not heading in: no cell of the ray is in it.
    if (out && (w.c[i] < 0 ? w.step[i] <= 0 : w.step[i] >= 0)) return false;
    w.outside += out;
    w.leave[i] = w.step[i] < 0 ? -1 : w.step[i] > 0 ? f.size[i] : kNever;
    w.enter[i] = w.step[i] < 0 ? f.size[i] - 1 : w.step[i] > 0 ? 0 : kNever;
    w.flat_step[i] = w.step[i] * f.stride[i];
  }
  w.flat = w.c[0] * f.stride[0] + w.c[1] * f.stride[1] + w.c[2] * f.stride[2];
  return true;
}

// The cells after the first, in order, to clear(flat) those inside the grid: computeRayKeys's
// loop with its branches.
template <typename Clear>
void walkScalar(RayWalk& w, const Clear& clear) {
  double tx = w.t[0], ty = w.t[1], tz = w.t[2];
  const double dx = w.d[0], dy = w.d[1], dz = w.d[2];
  int cx = w.c[0], cy = w.c[1], cz = w.c[2];
  int outside = w.outside;
  std::int64_t flat = w.flat;
  // One step along an axis: computeRayKeys's order of tests (the end's key, then the length),
  // then the grid's.
#define UAVSIM_RAY_STEP(t, d, cc, i)                                \
  {                                                                 \
    t += d;                                                         \
    cc += w.step[i];                                                \
    if (cx == w.end[0] && cy == w.end[1] && cz == w.end[2]) return; \
    if (std::min(std::min(tx, ty), tz) > w.length) return;          \
    if (cc == w.leave[i]) return;                                   \
    outside -= cc == w.enter[i];                                    \
    flat += w.flat_step[i];                                         \
  }
  for (;;) {
    if (tx < ty) {
      if (tx < tz) {
        UAVSIM_RAY_STEP(tx, dx, cx, 0)
      } else {
        UAVSIM_RAY_STEP(tz, dz, cz, 2)
      }
    } else if (ty < tz) {
      UAVSIM_RAY_STEP(ty, dy, cy, 1)
    } else {
      UAVSIM_RAY_STEP(tz, dz, cz, 2)
    }
    if (outside == 0) clear(flat);
  }
#undef UAVSIM_RAY_STEP
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define UAVSIM_RAY_LANES 1
using v4d = double __attribute__((vector_size(32)));
using v4l = std::int64_t __attribute__((vector_size(32)));

// Each axis's cells left to the grid's face, in 21-bit fields of one word with a guard bit each:
// a step on an axis subtracts one from its field, and clears its guard bit when it leaves the grid.
constexpr int kFieldBits = 21;
constexpr std::int64_t kGuard = std::int64_t{1} << (kFieldBits - 1);
constexpr std::int64_t kGuards = kGuard | kGuard << kFieldBits | kGuard << (2 * kFieldBits);

// Whether walkLanes can take the rays from f.origin: the origin in the grid and the grid's sides
// within the fields.
bool lanesFit(const WalkFrame& f) {
  for (int i = 0; i < 3; ++i) {
    const int c = static_cast<int>(f.key_origin[i]) - static_cast<int>(f.origin_key[i]);
    if (c < 0 || c >= f.size[i] || f.size[i] >= kGuard) return false;
  }
  return true;
}

// The next ray of `ends` from index r on that crosses the grid, started and its first cell
// updated, as a lane takes it; false when none is left.
struct Lane {
  double t[3], d[3], length;
  std::int64_t faces, flat, end_flat, flat_step[3];
};

template <typename Clear>
__attribute__((noinline, target("avx2"))) bool nextLane(const WalkFrame& f,
                                                        const std::vector<octomap::point3d>& ends,
                                                        std::size_t& r, const Clear& clear,
                                                        Lane& lane) {
  RayWalk w;
  bool found = false;
  while (!found && r < ends.size()) found = startWalk(f, ends[r++], w);
  if (!found) return false;
  clear(w.flat);
  std::int64_t faces = 0;
  bool end_in = true;
  for (int i = 0; i < 3; ++i) {
    lane.t[i] = w.t[i];
    lane.d[i] = w.d[i];
    lane.flat_step[i] = w.flat_step[i];
    const std::int64_t left = w.step[i] > 0   ? f.size[i] - 1 - w.c[i]
                              : w.step[i] < 0 ? w.c[i]
                                              : kGuard - 1;
    faces |= (kGuard + left) << (kFieldBits * i);
    end_in &= w.end[i] >= 0 && w.end[i] < f.size[i];
  }
  lane.length = w.length;
  lane.faces = faces;
  lane.flat = w.flat;
  lane.end_flat =
      end_in ? w.end[0] * f.stride[0] + w.end[1] * f.stride[1] + w.end[2] * f.stride[2] : -1;
  return true;
}

// Four rays at once (AVX2) from an origin in the grid, lane for lane the arithmetic of
// walkScalar, its branches as masks: the rays to `ends` go through the lanes, the next taken when
// a lane's ray stops. A walk that starts in the grid is in it until it leaves for good, so a lane
// keeps only what its tests need: the flat index (the end's cell is entered when the index is the
// end's, -1 for an end outside the grid) and the cells left to the faces (the fields above).
template <typename Clear>
__attribute__((target("avx2"))) void walkLanes(const WalkFrame& f,
                                               const std::vector<octomap::point3d>& ends,
                                               const std::uint64_t* clamped, const Clear& clear) {
  std::size_t r = 0;
  // (Lanes without a ray step on, their cells unused.)
  v4d tx = {}, ty = {}, tz = {}, dx = {}, dy = {}, dz = {}, len = {};
  v4l faces = {}, flat = {}, end_flat = {}, fx = {}, fy = {}, fz = {};
  int alive = 0;  // bit l: lane l has a ray
  // A lane is written with constant indices (a macro, not a loop), so that the lanes' vectors
  // stay in registers.
#define UAVSIM_LOAD_LANE(l)                                                   \
  {                                                                           \
    Lane n;                                                                   \
    if (nextLane(f, ends, r, clear, n)) {                                     \
      alive |= 1 << l;                                                        \
      tx[l] = n.t[0], ty[l] = n.t[1], tz[l] = n.t[2];                         \
      dx[l] = n.d[0], dy[l] = n.d[1], dz[l] = n.d[2];                         \
      len[l] = n.length;                                                      \
      faces[l] = n.faces;                                                     \
      flat[l] = n.flat;                                                       \
      end_flat[l] = n.end_flat;                                               \
      fx[l] = n.flat_step[0], fy[l] = n.flat_step[1], fz[l] = n.flat_step[2]; \
    } else {                                                                  \
      alive &= ~(1 << l);                                                     \
    }                                                                         \
  }
  UAVSIM_LOAD_LANE(0)
  UAVSIM_LOAD_LANE(1)
  UAVSIM_LOAD_LANE(2)
  UAVSIM_LOAD_LANE(3)
  const v4l unit_x = {1, 1, 1, 1};
  const v4l unit_y = unit_x << kFieldBits;
  const v4l unit_z = unit_x << (2 * kFieldBits);
  const v4l guards = {kGuards, kGuards, kGuards, kGuards};
  while (alive != 0) {
    // computeRayKeys's choice of axis: x if tx < ty and tx < tz, else y if ty < tz, else z.
    const v4l xy = tx < ty;
    const v4l mx = xy & (tx < tz);
    const v4l my = ~xy & (ty < tz);
    const v4l mz = ~(mx | my);
    tx += reinterpret_cast<v4d>(reinterpret_cast<v4l>(dx) & mx);
    ty += reinterpret_cast<v4d>(reinterpret_cast<v4l>(dy) & my);
    tz += reinterpret_cast<v4d>(reinterpret_cast<v4l>(dz) & mz);
    faces -= (unit_x & mx) | (unit_y & my) | (unit_z & mz);
    flat += (fx & mx) | (fy & my) | (fz & mz);
    const __m256d tmin =
        _mm256_min_pd(_mm256_min_pd(reinterpret_cast<__m256d>(tx), reinterpret_cast<__m256d>(ty)),
                      reinterpret_cast<__m256d>(tz));
    // The end's cell, the length, the grid's face.
    const v4l stop =
        (flat == end_flat) | (reinterpret_cast<v4d>(tmin) > len) | ((faces & guards) != guards);
    const int stops = _mm256_movemask_pd(reinterpret_cast<__m256d>(stop)) & alive;
    const std::int64_t at[4] = {flat[0], flat[1], flat[2], flat[3]};
    if (stops == 0 && alive == 15) {
      // Most steps: four rays on, none stopping, all on cells clamped free, whose updates change
      // nothing; read without a branch.
      std::uint64_t all = 1;
      for (int l = 0; l < 4; ++l) {
        const std::uint64_t i = static_cast<std::uint64_t>(at[l]);
        all &= clamped[i >> 6] >> (i & 63);
      }
      if (all & 1) continue;
    }
#define UAVSIM_LANE_STEP(l) \
  if ((alive >> l) & 1) {   \
    if ((stops >> l) & 1) { \
      UAVSIM_LOAD_LANE(l)   \
    } else {                \
      clear(at[l]);         \
    }                       \
  }
    UAVSIM_LANE_STEP(0)
    UAVSIM_LANE_STEP(1)
    UAVSIM_LANE_STEP(2)
    UAVSIM_LANE_STEP(3)
#undef UAVSIM_LANE_STEP
  }
#undef UAVSIM_LOAD_LANE
}
#endif

}  // namespace

// OctoMap's computeRayKeys (Amanatides & Woo's traversal in the octree's keys) from one origin to
// many ends, its arithmetic kept operation for operation so that every ray crosses the very same
// cells, with each cell's update made in place of collecting the keys; cells outside the grid are
// not mapped, and once a ray has left the grid it is not followed further. Four rays go at once
// where the processor has AVX2.
void OnlineMap::clearRays(const octomap::point3d& origin,
                          const std::vector<octomap::point3d>& ends) {
  const Impl& m = *impl_;
  const octomap::OcTree& tree = m.tree;
  octomap::OcTreeKey key_origin;
  // An origin beyond the octree's keys: computeRayKeys skips every ray.
  if (!tree.coordToKeyChecked(origin, key_origin)) return;
  const std::uint64_t* clamped = free_clamped_.data();
  const auto clear = [&](std::int64_t flat) {
    const std::size_t i = static_cast<std::size_t>(flat);
    // Clamped free already: the update would change nothing (and this scan's hits, made first,
    // leave no cell there).
    if ((clamped[i >> 6] >> (i & 63)) & 1) return;
    if (visit_[i] == scan_) return;
    visit_[i] = scan_;
    update(flat, false);
  };
  WalkFrame f{tree,
              m.origin_key,
              {m.size[0], m.size[1], m.size[2]},
              {m.stride[0], m.stride[1], m.stride[2]},
              origin,
              key_origin,
              {}};
  for (int i = 0; i < 3; ++i) {
    for (const int step : {-1, 1}) {
      double border = tree.keyToCoord(key_origin[i]);
      border += static_cast<float>(step * tree.getResolution() * 0.5);
      f.border[i][step > 0] = border;
    }
  }
#ifdef UAVSIM_RAY_LANES
  static const bool lanes = __builtin_cpu_supports("avx2");
  if (lanes && !scalar_walk_ && lanesFit(f)) {
    walkLanes(f, ends, clamped, clear);
    return;
  }
#endif
  for (const octomap::point3d& end : ends) {
    RayWalk w;
    if (!startWalk(f, end, w)) continue;
    if (w.outside == 0) clear(w.flat);
    walkScalar(w, clear);
  }
}

void OnlineMap::insertScan(const Eigen::Vector3d& origin_W,
                           const std::vector<Eigen::Vector3d>& end_W,
                           const std::vector<std::uint8_t>& hit, bool discretize) {
  if (discretize) {
    // OctoMap's computeDiscreteUpdate: one ray per distinct end cell, to its centre; a cell that
    // is both a hit's end and a free ray's stays a hit's.
    Impl& m = *impl_;
    // At most half full: a power of two at least twice the beams.
    std::size_t slots = 64;
    while (slots < 2 * end_W.size()) slots *= 2;
    m.end_keys.assign(slots, Impl::kEmpty);
    m.end_slots.resize(slots);
    m.discrete_ends.clear();
    m.discrete_hits.clear();
    const int shift = 64 - std::countr_zero(slots);
    for (std::size_t r = 0; r < end_W.size(); ++r) {
      octomap::OcTreeKey k;
      if (!m.tree.coordToKeyChecked(toOcto(end_W[r] - offset_W_), k)) continue;
      const std::uint64_t packed =
          std::uint64_t{k[0]} | std::uint64_t{k[1]} << 16 | std::uint64_t{k[2]} << 32;
      // Fibonacci hashing, then linear probing.
      std::size_t i = static_cast<std::size_t>((packed * 0x9E3779B97F4A7C15ull) >> shift);
      while (m.end_keys[i] != Impl::kEmpty && m.end_keys[i] != packed) i = (i + 1) & (slots - 1);
      if (m.end_keys[i] == Impl::kEmpty) {
        m.end_keys[i] = packed;
        m.end_slots[i] = static_cast<std::uint32_t>(m.discrete_ends.size());
        const octomap::point3d c = m.tree.keyToCoord(k);
        m.discrete_ends.push_back(Eigen::Vector3d(c.x(), c.y(), c.z()) + offset_W_);
        m.discrete_hits.push_back(hit[r]);
      } else {
        m.discrete_hits[m.end_slots[i]] |= hit[r];
      }
    }
    insertScan(origin_W, m.discrete_ends, m.discrete_hits, false);
    return;
  }
  Impl& m = *impl_;
  const octomap::OcTree& tree = m.tree;
  if (++scan_ == 0) {  // wrapped: forget the visits of 2^32 scans ago
    std::fill(visit_.begin(), visit_.end(), 0);
    scan_ = 1;
  }
  const auto flatOf = [&](const octomap::OcTreeKey& k) -> std::int64_t {
    int c[3];
    for (int i = 0; i < 3; ++i) {
      c[i] = static_cast<int>(k[i]) - static_cast<int>(m.origin_key[i]);
      if (c[i] < 0 || c[i] >= m.size[i]) return -1;
    }
    return c[0] * m.stride[0] + c[1] * m.stride[1] + c[2] * m.stride[2];
  };
  const octomap::point3d origin = toOcto(origin_W - offset_W_);
  // The hits first, so that a cell both hit and crossed in this scan counts as hit.
  std::vector<octomap::point3d>& ends = m.ends;
  ends.clear();
  for (std::size_t r = 0; r < end_W.size(); ++r) {
    ends.push_back(toOcto(end_W[r] - offset_W_));
    octomap::OcTreeKey k;
    if (!hit[r] || !tree.coordToKeyChecked(ends.back(), k)) continue;
    const std::int64_t flat = flatOf(k);
    if (flat < 0 || visit_[static_cast<std::size_t>(flat)] == scan_) continue;
    visit_[static_cast<std::size_t>(flat)] = scan_;
    update(flat, true);
  }
  clearRays(origin, ends);
}

std::int64_t OnlineMap::sensedOccupiedCount() const {
  std::int64_t n = 0;
  for (std::uint8_t s : sensed_) n += s;
  return n;
}

bool OnlineMap::writeBinary(const std::string& path) const {
  std::ofstream file(path, std::ios_base::out | std::ios_base::binary);
  if (!file.is_open()) return false;
  file << binary();
  return file.good();
}

std::string OnlineMap::binary() const {
  // Every observed cell a leaf with its log-odds: the tree that setting them scan by scan gives.
  octomap::OcTree tree(impl_->tree.getResolution());
  for (std::size_t i = 0; i < observed_.size(); ++i) {
    if (observed_[i]) {
      tree.setNodeValue(impl_->keyOf(static_cast<std::int64_t>(i)), log_odds_[i], true);
    }
  }
  tree.updateInnerOccupancy();
  // AbstractOccupancyOcTree::writeBinaryConst()'s header and data, byte for byte, without the
  // " done." that Debian's liboctomap (built with its debug output) prints on stderr.
  std::ostringstream out;
  out << "# Octomap OcTree binary file"  // AbstractOccupancyOcTree::binaryFileHeader (protected)
      << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << tree.getTreeType() << "\nsize " << tree.size() << "\nres " << tree.getResolution()
      << "\ndata\n";
  tree.writeBinaryData(out);
  return out.str();
}

}  // namespace uavsim::sim
