#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace uavsim::sim {

// The cost model of the loaders: every input whose memory or time grows with a number
// in it is checked against these limits before anything is allocated, and refused with
// a located error that gives the estimate (README, "Limits"). `--allow-large` lifts
// them all; it is for a machine known to have the memory.
struct InputLimits {
  // Planner grid: bounds / planner.resolution cells. Jump point search (planner.search: jps, the
  // default with 26 neighbours) and the sampling planners read a grid computed by chunk where
  // they go (sim::LazyWorldGrid): whatever its size it costs tables of about
  // kLazyGridBytesPerCell, and the search about kJpsBytesPerReachedCell for each cell it reaches,
  // at most 8 a budgeted expansion (planning::JumpPointSearch), so the grid is bounded only by
  // its 32-bit indices, kMaxLazyGridCells. A* (planner.search: astar) and the smoothing of every
  // planner cost what the objects and the search touch (zeroed pages, the distance field on demand
  // above 2^22 cells or when the objects are few; measured: 1e8 cells of a 1 km x 1 km x 100 m
  // world at 1 m, peak 70 MB), up to kMaxGridCells. The ant-colony and potential-field planners,
  // the online map (a range sensor) and re-planning keep arrays over every cell, about
  // kGridBytesPerCell each (measured: 493 MB peak for 1.67e7 cells, A* at 0.3 m over 100 x 100 x
  // 45 m before the field was on demand), up to kMaxDenseGridCells.
  static constexpr std::int64_t kMaxGridCells = std::int64_t{1} << 27;
  static constexpr std::int64_t kMaxDenseGridCells = std::int64_t{1} << 25;
  static constexpr std::int64_t kMaxLazyGridCells = (std::int64_t{1} << 31) - 1;
  static constexpr double kGridBytesPerCell = 30.0;
  // The address space a grid of kMaxGridCells reserves per cell (occupancy and inflated grid 1 byte
  // each, A*'s node 16 and heap slot 4), mapped only where its objects and the search go.
  static constexpr double kGridReservedBytesPerCell = 22.0;
  // The memory model of a search, checked against peak RSS (tests/apps/planner_memory_test.cc):
  // a grid computed where the search goes holds tables of 4 bytes per brick of 512 cells (its
  // bricks, the search's records) and per chunk of 4096 (occupancy, parts): kLazyGridBytesPerCell
  // of the whole grid. Jump point search holds an 8-byte record, two bits of its own and two bits
  // of grid for each cell it reaches, by bricks of 512 (kJpsBytesPerReachedCell), and
  // kJpsBytesPerNode for each cell it enters into the open list (the node, its copy of the record
  // and its heap entries); A* a 16-byte node, a
  // 4-byte heap slot and its share of the heap for each cell it reaches (kAStarBytesPerReachedCell:
  // 21.0 bytes a cell measured with all of a 128^3 map reached); a dense grid (a Moving AI map)
  // kDenseGridBytesPerCell of the whole grid, as its pages are touched.
  static constexpr double kLazyGridBytesPerCell = 0.02;
  static constexpr double kJpsBytesPerReachedCell = 8.5;
  static constexpr double kJpsBytesPerNode = 100.0;
  static constexpr double kAStarBytesPerReachedCell = 22.0;
  static constexpr double kDenseGridBytesPerCell = 1.0;
  // What one planning run may need at most: every map of the Moving AI benchmark under it runs by
  // default.
  static constexpr double kMaxPlannerBytes = 4e9;
  // Expansions of one A* search (each maps about 20 bytes of nodes and a heap slot): about 10 s
  // and half a GB; the 1 km goto at 1 m expands 2.7e5.
  static constexpr std::int64_t kMaxAStarExpansions = std::int64_t{1} << 24;
  // Capsules of one power line (1 m chords: a conductor of 10 km) and of a whole world.
  static constexpr std::int64_t kMaxCapsulesPerLine = 10000;
  static constexpr std::int64_t kMaxCapsulesPerWorld = 100000;
  // Triangles of one mesh file, or of the surface of one voxel file.
  static constexpr std::int64_t kMaxTrianglesPerMesh = 500000;
  static constexpr double kMaxMeshFileBytes = 256e6;
  // Bytes of one scenario or world YAML file.
  static constexpr std::int64_t kMaxYamlFileBytes = 8000000;
  // Occupied cells of one voxel file, and its grid (cell keys are 64-bit).
  static constexpr std::int64_t kMaxVoxelsPerFile = 200000;
  static constexpr std::int64_t kMaxVoxelGridCells = std::int64_t{1} << 40;
  // Ants x iterations of the ant-colony planners.
  static constexpr std::int64_t kMaxAntWalks = 1000000;
  // mission.waypoints (each a leg's plan) and a patrol's laps; the reference holds one piece per
  // leg flown, at most kMaxRouteLegs (an until_reserve patrol's laps stop there).
  static constexpr std::int64_t kMaxWaypoints = 1000;
  static constexpr std::int64_t kMaxPatrolLaps = 10000;
  static constexpr std::int64_t kMaxRouteLegs = 100000;
  // Beams of one range sensor scan (horizontal x vertical): each is cast at every scan.
  static constexpr std::int64_t kMaxRangeBeamsPerScan = 1000000;
  // Beams of one flight (per scan x rate_hz x max_time): about 1.7 us each (a 1e6-beam scan
  // took 1.7 s), so some 30 minutes.
  static constexpr std::int64_t kMaxRangeBeamsPerFlight = std::int64_t{1} << 30;
  // Moving obstacles x physics steps of one flight: 5000 birds flew 10.7 s in 9.8 s (about
  // 0.18 us an obstacle step), so some 13 minutes.
  static constexpr std::int64_t kMaxObstacleSteps = std::int64_t{1} << 32;
  // Physics steps of one flight (max_time x physics_hz): about 0.4 us each in free flight, so
  // some minutes; and the rows it keeps (max_time x log_hz, plus one per step with detail_log),
  // about kLogBytesPerRow each (measured: 2.8 GB peak for 5e6 rows at 100 Hz).
  static constexpr std::int64_t kMaxPhysicsSteps = std::int64_t{1} << 30;
  static constexpr std::int64_t kMaxLogRows = std::int64_t{1} << 20;
  static constexpr double kLogBytesPerRow = 550.0;
  // Seconds a sampling planner may be given.
  static constexpr double kMaxSamplingTime_s = 3600.0;
  // The least planner.ompl.range and motion_resolution, as a fraction of the world's diagonal.
  static constexpr double kMinSamplingStepFraction = 1e-4;
  // Inspection samples of a world's targets (vehicle.payload.camera; 64 bytes each, and a
  // run's best view of each another 16), and the sample views of one flight (samples x frames),
  // each a frustum test and, for those in view, a ray cast.
  static constexpr std::int64_t kMaxInspectionSamples = std::int64_t{1} << 21;
  static constexpr std::int64_t kMaxInspectionViews = std::int64_t{1} << 32;
  // Runs of a batch.
  static constexpr std::int64_t kMaxRuns = 10000000;
  // compare --bootstrap (each resample is kept for its percentiles: 1e9 ran out of memory) and
  // bench-planner --runs (each a plan of up to its time limit).
  static constexpr int kMaxBootstrapResamples = 1000000;
  static constexpr int kMaxBenchRuns = 100000;
  // Candidates of one `uavsim tune` (--budget): each is a batch folder and a row of tune.json.
  static constexpr int kMaxTuneBudget = 100000;
  // Names in files (objects, lines, pads, scenarios): bytes of UTF-8.
  static constexpr std::size_t kMaxNameBytes = 128;
  // Geometry may reach this far beyond the world's bounds: the larger of the constant
  // and the fraction of the bounds' largest extent.
  static constexpr double kBoundsMarginMin_m = 10.0;
  static constexpr double kBoundsMarginFraction = 0.5;
};

// The memory model above for a search over a grid of `cells` cells: jump point search on a grid
// computed where it goes, or A*; plus the whole grid as dense bytes when `dense_grid` (a Moving AI
// map); with a budget of max_expansions (0: none, everything reachable).
double searchBytes(double cells, bool jump_point, bool dense_grid, std::int64_t max_expansions);

// What one load may take: allow_large (--allow-large) lifts the limits above. Each load is given
// its own, so that loads in one process with different allowances do not interfere.
struct LoadOptions {
  bool allow_large = false;
};

// The margin beyond the bounds [min_W, max_W] that geometry may reach.
double boundsMargin_m(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W);

// "1.0e9" style, for estimates in messages.
std::string formatCount(double count);
// "about 5 GB" style.
std::string formatBytes(double bytes);

}  // namespace uavsim::sim
