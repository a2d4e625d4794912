#include "sim/mapping/online_map.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <fstream>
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
  octomap::OcTree tree;
  octomap::KeyRay ray;
  std::vector<octomap::point3d> ends;
  // Key of grid cell (0, 0, 0).
  octomap::OcTreeKey origin_key;
  bool inner_stale = false;  // leaves changed since the inner nodes were last updated
};

OnlineMap::OnlineMap(const planning::OccupancyGrid& prior)
    : impl_(std::make_unique<Impl>(prior.resolution_m())),
      prior_(prior),
      grid_(prior),
      sensed_(static_cast<std::size_t>(prior.cellCount()), 0),
      log_odds_(static_cast<std::size_t>(prior.cellCount()), 0.0f),
      visit_(static_cast<std::size_t>(prior.cellCount()), 0) {
  const planning::GridGeometry& g = prior.geometry();
  const double res = g.resolution_m();
  // The shift that puts the grid's origin on a multiple of the resolution.
  const Eigen::Vector3d origin_M = (g.origin_W().array() / res).round() * res;
  offset_W_ = g.origin_W() - origin_M;
  octomap::OcTree& tree = impl_->tree;
  tree.coordToKeyChecked(toOcto(origin_M + Eigen::Vector3d::Constant(0.5 * res)),
                         impl_->origin_key);
  // Only the grid's volume is mapped (a half cell inside its faces, so that float rounding does
  // not leak a neighbour in).
  octomap::point3d bbx_min = toOcto(origin_M + Eigen::Vector3d::Constant(0.25 * res));
  octomap::point3d bbx_max =
      toOcto(origin_M + res * g.size().cast<double>() - Eigen::Vector3d::Constant(0.25 * res));
  tree.setBBXMin(bbx_min);
  tree.setBBXMax(bbx_max);
  tree.useBBXLimit(true);
  // The prior, as certain as the sensor model allows.
  for (std::int64_t i = 0; i < prior.cellCount(); ++i) {
    if (!prior.occupiedAt(i)) continue;
    const Eigen::Vector3i c = g.cellFromFlat(i);
    octomap::OcTreeKey key(static_cast<octomap::key_type>(impl_->origin_key[0] + c.x()),
                           static_cast<octomap::key_type>(impl_->origin_key[1] + c.y()),
                           static_cast<octomap::key_type>(impl_->origin_key[2] + c.z()));
    tree.setNodeValue(key, tree.getClampingThresMaxLog(), true);
    sensed_[static_cast<std::size_t>(i)] = 1;
    log_odds_[static_cast<std::size_t>(i)] = tree.getClampingThresMaxLog();
  }
  tree.updateInnerOccupancy();
}

OnlineMap::~OnlineMap() = default;

std::span<const std::int64_t> OnlineMap::changedSince(std::uint64_t revision) const {
  if (revision >= changes_.size()) return {};
  return std::span<const std::int64_t>(changes_).subspan(static_cast<std::size_t>(revision));
}

void OnlineMap::insertScan(const Eigen::Vector3d& origin_W,
                           const std::vector<Eigen::Vector3d>& end_W,
                           const std::vector<std::uint8_t>& hit) {
  octomap::OcTree& tree = impl_->tree;
  const planning::GridGeometry& g = grid_.geometry();
  const octomap::OcTreeKey& k0 = impl_->origin_key;
  if (++scan_ == 0) {  // wrapped: forget the visits of 2^32 scans ago
    std::fill(visit_.begin(), visit_.end(), 0);
    scan_ = 1;
  }
  const float hit_log = tree.getProbHitLog();
  const float miss_log = tree.getProbMissLog();
  const float lo = tree.getClampingThresMinLog();
  const float hi = tree.getClampingThresMaxLog();
  const float threshold = tree.getOccupancyThresLog();
  const auto flatOf = [&](const octomap::OcTreeKey& k) -> std::int64_t {
    const Eigen::Vector3i c(k[0] - k0[0], k[1] - k0[1], k[2] - k0[2]);
    return g.contains(c) ? g.flatIndex(c) : -1;
  };
  const auto update = [&](const octomap::OcTreeKey& k, std::int64_t flat, bool occupied) {
    const std::size_t i = static_cast<std::size_t>(flat);
    const float was = log_odds_[i];
    const float now = std::clamp(was + (occupied ? hit_log : miss_log), lo, hi);
    if (now == was) return;  // clamped: OctoMap would not change the node either
    log_odds_[i] = now;
    tree.setNodeValue(k, now, true);
    const std::uint8_t state = now > threshold ? 1 : 0;
    if (state == sensed_[i]) return;
    sensed_[i] = state;
    const bool cell = state || prior_.occupiedAt(flat);
    if (cell != grid_.occupiedAt(flat)) {
      grid_.setOccupiedAt(flat, cell);
      changes_.push_back(flat);
    }
  };
  const octomap::point3d origin = toOcto(origin_W - offset_W_);
  // The hits first, so that a cell both hit and crossed in this scan counts as hit.
  std::vector<octomap::point3d>& ends = impl_->ends;
  ends.clear();
  for (std::size_t r = 0; r < end_W.size(); ++r) {
    ends.push_back(toOcto(end_W[r] - offset_W_));
    octomap::OcTreeKey k;
    if (!hit[r] || !tree.coordToKeyChecked(ends.back(), k)) continue;
    const std::int64_t flat = flatOf(k);
    if (flat < 0 || visit_[static_cast<std::size_t>(flat)] == scan_) continue;
    visit_[static_cast<std::size_t>(flat)] = scan_;
    update(k, flat, true);
  }
  // A ray with an end beyond the octree's keys is skipped, as computeRayKeys would, but checked
  // here first: computeRayKeys writes a warning to stderr for each (282,240 lines in one run).
  octomap::OcTreeKey origin_key, end_key;
  const bool origin_in_keys = tree.coordToKeyChecked(origin, origin_key);
  for (std::size_t r = 0; r < end_W.size(); ++r) {
    if (!origin_in_keys || !tree.coordToKeyChecked(ends[r], end_key)) continue;
    if (!tree.computeRayKeys(origin, ends[r], impl_->ray)) continue;
    for (const octomap::OcTreeKey& k : impl_->ray) {
      const std::int64_t flat = flatOf(k);
      if (flat < 0 || visit_[static_cast<std::size_t>(flat)] == scan_) continue;
      visit_[static_cast<std::size_t>(flat)] = scan_;
      update(k, flat, false);
    }
  }
  // The inner nodes are brought up to date only when the tree is written: the planner reads
  // the grid, and a whole-tree pass per scan was a quarter of a mapped flight's time.
  impl_->inner_stale = true;
}

std::int64_t OnlineMap::sensedOccupiedCount() const {
  std::int64_t n = 0;
  for (std::uint8_t s : sensed_) n += s;
  return n;
}

void OnlineMap::updateInnerNodes() const {
  if (!impl_->inner_stale) return;
  impl_->tree.updateInnerOccupancy();
  impl_->inner_stale = false;
}

bool OnlineMap::writeBinary(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  out << binary();
  return static_cast<bool>(out.flush());
}

std::string OnlineMap::binary() const {
  updateInnerNodes();
  // AbstractOccupancyOcTree::writeBinaryConst()'s header and data, byte for byte, without the
  // " done." that Debian's liboctomap (built with its debug output) prints on stderr.
  const octomap::OcTree& tree = impl_->tree;
  std::ostringstream out;
  out << "# Octomap OcTree binary file"  // AbstractOccupancyOcTree::binaryFileHeader (protected)
      << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << tree.getTreeType() << "\nsize " << tree.size() << "\nres " << tree.getResolution()
      << "\ndata\n";
  tree.writeBinaryData(out);
  return out.str();
}

}  // namespace uavsim::sim
