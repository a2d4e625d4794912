#include "sim/mission/world_model.h"

#include <utility>
#include <vector>

#include "sim/base/random_streams.h"

namespace uavsim::sim {

struct WorldModel::Caches {
  std::mutex mutex;  // held while an entry is built: the readers that want it wait for it
  std::unique_ptr<const ClearanceMonitor::Geometry> clearance;
  std::unique_ptr<const ClearanceMonitor::Geometry> known_clearance;
  std::map<std::pair<bool, double>, std::unique_ptr<const planning::OccupancyGrid>> occupancy;
  std::map<std::pair<double, double>, std::unique_ptr<const WorldGrid>> known_grid;
  std::map<double, std::shared_ptr<const planning::LazyOccupancy>> known_lazy;
  std::vector<std::pair<WireModel, std::unique_ptr<const WorldRangeScene>>> range;
  std::unique_ptr<const InspectionSamples> inspection;
};

WorldModel::WorldModel(World world, std::shared_ptr<const WorldModel> base)
    : world_(std::move(world)), base_(std::move(base)), caches_(std::make_unique<Caches>()) {
  if (world_.hasUnknownObjects()) known_ = std::make_unique<const World>(knownPart(world_));
}

WorldModel::~WorldModel() = default;

const ClearanceMonitor::Geometry& WorldModel::clearance() const {
  const std::lock_guard<std::mutex> lock(caches_->mutex);
  if (!caches_->clearance) {
    caches_->clearance = std::make_unique<const ClearanceMonitor::Geometry>(world_);
  }
  return *caches_->clearance;
}

const ClearanceMonitor::Geometry& WorldModel::knownClearance() const {
  if (!known_) return clearance();
  const std::lock_guard<std::mutex> lock(caches_->mutex);
  if (!caches_->known_clearance) {
    caches_->known_clearance = std::make_unique<const ClearanceMonitor::Geometry>(*known_);
  }
  return *caches_->known_clearance;
}

const planning::OccupancyGrid& WorldModel::occupancy(double resolution_m) const {
  const std::lock_guard<std::mutex> lock(caches_->mutex);
  auto& grid = caches_->occupancy[{false, resolution_m}];
  if (!grid) {
    grid = std::make_unique<const planning::OccupancyGrid>(voxelizeWorld(world_, resolution_m));
  }
  return *grid;
}

const planning::OccupancyGrid& WorldModel::knownOccupancy(double resolution_m) const {
  if (!known_) return occupancy(resolution_m);
  const std::lock_guard<std::mutex> lock(caches_->mutex);
  auto& grid = caches_->occupancy[{true, resolution_m}];
  if (!grid) {
    grid = std::make_unique<const planning::OccupancyGrid>(voxelizeWorld(*known_, resolution_m));
  }
  return *grid;
}

const WorldGrid& WorldModel::knownGrid(double resolution_m, double inflation_m) const {
  const planning::OccupancyGrid& occupied = knownOccupancy(resolution_m);
  const std::lock_guard<std::mutex> lock(caches_->mutex);
  auto& grid = caches_->known_grid[{resolution_m, inflation_m}];
  if (!grid) {
    grid = std::make_unique<const WorldGrid>(
        buildWorldGrid(occupied, known().ground_height_m, inflation_m));
  }
  return *grid;
}

LazyWorldGrid WorldModel::knownLazyGrid(double resolution_m, double inflation_m) const {
  std::shared_ptr<const planning::LazyOccupancy> occupancy;
  {
    const std::lock_guard<std::mutex> lock(caches_->mutex);
    auto& lazy = caches_->known_lazy[resolution_m];
    if (!lazy) lazy = lazyWorldOccupancy(known(), resolution_m);
    occupancy = lazy;
  }
  return lazyWorldGrid(std::move(occupancy), known().ground_height_m, inflation_m);
}

const WorldRangeScene& WorldModel::rangeScene(const WireModel& wires) const {
  if (base_) return base_->rangeScene(wires);
  const std::lock_guard<std::mutex> lock(caches_->mutex);
  for (const auto& [w, scene] : caches_->range) {
    if (w == wires) return *scene;
  }
  caches_->range.emplace_back(
      wires, std::make_unique<const WorldRangeScene>(worldRangeScene(world_, wires)));
  return *caches_->range.back().second;
}

const InspectionSamples& WorldModel::inspectionSamples() const {
  if (base_) return base_->inspectionSamples();
  const std::lock_guard<std::mutex> lock(caches_->mutex);
  if (!caches_->inspection) {
    caches_->inspection = std::make_unique<const InspectionSamples>(
        sampleInspectionTargets(world_, streamSeed(0, streams::kInspection)));
  }
  return *caches_->inspection;
}

}  // namespace uavsim::sim
