#include "sim/mapping/online_map.h"

#include <octomap/OcTree.h>

#include <cmath>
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
  octomap::KeySet free_keys;
  octomap::KeySet hit_keys;
  // Key of grid cell (0, 0, 0).
  octomap::OcTreeKey origin_key;
};

OnlineMap::OnlineMap(const planning::OccupancyGrid& prior)
    : impl_(std::make_unique<Impl>(prior.resolution_m())),
      prior_(prior),
      grid_(prior),
      sensed_(static_cast<std::size_t>(prior.cellCount()), 0) {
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
    tree.updateNode(key, tree.getClampingThresMaxLog(), true);
    sensed_[static_cast<std::size_t>(i)] = 1;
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
  octomap::KeySet& free_keys = impl_->free_keys;
  octomap::KeySet& hit_keys = impl_->hit_keys;
  free_keys.clear();
  hit_keys.clear();
  const octomap::point3d origin = toOcto(origin_W - offset_W_);
  // What OctoMap's computeUpdate does, with each ray's own end kind: the keys a ray crosses are
  // free, its end cell occupied when it is a hit; a cell both hit and crossed is occupied.
  for (std::size_t i = 0; i < end_W.size(); ++i) {
    const octomap::point3d end = toOcto(end_W[i] - offset_W_);
    if (tree.computeRayKeys(origin, end, impl_->ray)) {
      for (const octomap::OcTreeKey& k : impl_->ray) {
        if (tree.inBBX(k)) free_keys.insert(k);
      }
    }
    octomap::OcTreeKey k;
    if (hit[i] && tree.coordToKeyChecked(end, k) && tree.inBBX(k)) hit_keys.insert(k);
  }
  const planning::GridGeometry& g = grid_.geometry();
  const auto sync = [&](const octomap::OcTreeKey& k, octomap::OcTreeNode* node) {
    const Eigen::Vector3i c(k[0] - impl_->origin_key[0], k[1] - impl_->origin_key[1],
                            k[2] - impl_->origin_key[2]);
    if (!g.contains(c)) return;
    const std::int64_t flat = g.flatIndex(c);
    const std::uint8_t now = tree.isNodeOccupied(node) ? 1 : 0;
    std::uint8_t& was = sensed_[static_cast<std::size_t>(flat)];
    if (now == was) return;
    was = now;
    const bool occupied = now || prior_.occupiedAt(flat);
    if (occupied != grid_.occupiedAt(flat)) {
      grid_.setOccupiedAt(flat, occupied);
      changes_.push_back(flat);
    }
  };
  for (const octomap::OcTreeKey& k : free_keys) {
    if (hit_keys.count(k)) continue;
    sync(k, tree.updateNode(k, false, true));
  }
  for (const octomap::OcTreeKey& k : hit_keys) sync(k, tree.updateNode(k, true, true));
  tree.updateInnerOccupancy();
}

std::int64_t OnlineMap::sensedOccupiedCount() const {
  std::int64_t n = 0;
  for (std::uint8_t s : sensed_) n += s;
  return n;
}

bool OnlineMap::writeBinary(const std::string& path) const {
  return impl_->tree.writeBinaryConst(path);
}

std::string OnlineMap::binary() const {
  std::ostringstream out;
  impl_->tree.writeBinaryConst(out);
  return out.str();
}

}  // namespace uavsim::sim
