#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <tuple>

#include "planning/lazy_occupancy.h"
#include "planning/occupancy_grid.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/mission/world_grid.h"
#include "sim/scenario/inspection_targets.h"
#include "sim/scenario/world.h"
#include "sim/world/world_range.h"

namespace uavsim::sim {

// What is built of one world once, and read by everything that flies in it: its exact clearance
// geometry (FCL), its voxelisations at the planners' resolutions, the planning grid of its known
// part and the range sensor's scene (Embree). Each is built the first time it is asked for and
// kept; a model is immutable to its readers and may be shared by every run of a batch and every
// thread (its caches fill under a lock). It holds its own copy of the world (meshes are shared,
// not copied), so it outlives the scenario it came from.
class WorldModel {
 public:
  // `base`: the model of a world this one adds objects to (a batch run's random obstacles, after
  // the base world's objects): its range scene serves this world's first objects.
  explicit WorldModel(World world, std::shared_ptr<const WorldModel> base = nullptr);
  ~WorldModel();
  WorldModel(const WorldModel&) = delete;
  WorldModel& operator=(const WorldModel&) = delete;

  const World& world() const { return world_; }
  // What the planner knows before the flight (knownPart): the world itself when every object is
  // known.
  const World& known() const { return known_ ? *known_ : world_; }

  // The clearance geometry of world(), and of known() (the same object when every object is
  // known).
  const ClearanceMonitor::Geometry& clearance() const;
  const ClearanceMonitor::Geometry& knownClearance() const;
  // voxelizeWorld(world()) and voxelizeWorld(known()) at `resolution_m`.
  const planning::OccupancyGrid& occupancy(double resolution_m) const;
  const planning::OccupancyGrid& knownOccupancy(double resolution_m) const;
  // buildWorldGrid(known(), resolution_m, inflation_m), from knownOccupancy(resolution_m).
  const WorldGrid& knownGrid(double resolution_m, double inflation_m) const;
  // buildLazyWorldGrid(known(), resolution_m, inflation_m): its occupancy (computed by chunk as
  // queries reach it, shared) with a distance field and blocked grid of the caller's own (a
  // BrickGrid fills as it is queried: one per thread).
  LazyWorldGrid knownLazyGrid(double resolution_m, double inflation_m) const;
  // The range sensor's scene of the world seen with `wires`; a based model's is its base's (it
  // holds the base's objects only: worldCaster adds the rest).
  const WorldRangeScene& rangeScene(const WireModel& wires) const;
  // The inspection targets' samples (sampleInspectionTargets), drawn with run seed 0 so that every
  // run in the world scores the same points; a based model's are its base's (a batch's random
  // obstacles are never targets).
  const InspectionSamples& inspectionSamples() const;

 private:
  struct Caches;
  World world_;
  std::unique_ptr<const World> known_;
  std::shared_ptr<const WorldModel> base_;
  std::unique_ptr<Caches> caches_;
};

}  // namespace uavsim::sim
