#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "planning/brick_grid.h"
#include "planning/distance_field.h"
#include "planning/lazy_occupancy.h"
#include "planning/occupancy_grid.h"
#include "sim/model/world.h"

namespace uavsim::sim {

// The world as the planners see it.
struct WorldGrid {
  planning::OccupancyGrid occupied;  // cells any geometry intersects
  planning::DistanceField distance;  // of every cell to the nearest occupied cell
  planning::OccupancyGrid blocked;   // what a planner may not enter (inflated)
};

// The same world for the grid search, computed by chunk where it is first asked for: the
// occupancy (the cells voxelizeWorld marks), its distance field (the same values) and the
// inflated grid (the cells buildWorldGrid blocks), each chunk the first time a query reaches it.
struct LazyWorldGrid {
  std::shared_ptr<const planning::LazyOccupancy> occupied;
  planning::DistanceField distance;
  planning::BrickGrid blocked;
};

// Voxelises every object, power line and landing pad over the world's bounds at
// `resolution_m`: a cell is occupied when any geometry intersects it (exact
// triangle/box overlap for meshes, exact primitive tests otherwise), so a 1.5 cm
// conductor still blocks every cell it passes through. Voxel objects whose resolution
// and origin match the grid map onto it cell for cell.
planning::OccupancyGrid voxelizeWorld(const World& world, double resolution_m);

// Adds the distance field and the inflated grid: a cell is blocked when its centre is
// closer than inflation_m + resolution/2 to an occupied cell's centre, or closer than
// inflation_m to the ground. Distances run between cell centres, while the geometry of
// an occupied cell may reach its face: the half cell keeps a free cell's centre at
// least inflation_m (safety radius plus vehicle radius) from geometry across a face,
// and at least inflation_m - 0.37 resolution across a corner.
WorldGrid buildWorldGrid(const World& world, double resolution_m, double inflation_m);

// The same from the world's occupancy at its resolution (a voxelisation made once and kept:
// WorldModel) and its ground.
WorldGrid buildWorldGrid(planning::OccupancyGrid occupied, std::optional<double> ground_height_m,
                         double inflation_m);

// buildWorldGrid's cells, and nothing computed before a query: a large world costs what its
// queries reach.
LazyWorldGrid buildLazyWorldGrid(const World& world, double resolution_m, double inflation_m);
// Its parts: the occupancy, computed by chunk (it may be shared by several threads and grids),
// and a grid on it with the world's ground.
std::shared_ptr<const planning::LazyOccupancy> lazyWorldOccupancy(const World& world,
                                                                  double resolution_m);
LazyWorldGrid lazyWorldGrid(std::shared_ptr<const planning::LazyOccupancy> occupancy,
                            std::optional<double> ground_height_m, double inflation_m);

// How many times this process has voxelised a world (voxelizeWorld), for the tests that count
// what a flight builds.
std::int64_t worldVoxelizations();

// The cells of `geometry` whose centres are closer than inflation_m to the ground (none without
// a ground): blocked whatever the occupancy.
planning::OccupancyGrid groundBand(const planning::GridGeometry& geometry,
                                   std::optional<double> ground_height_m, double inflation_m);

}  // namespace uavsim::sim
