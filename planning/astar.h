#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "planning/grid_geometry.h"
#include "planning/occupancy_grid.h"
#include "planning/planner_status.h"

namespace uavsim::planning {

// Which neighbours a cell has: the 6 sharing a face, the 18 sharing a face or an edge, or the
// 26 sharing a face, an edge or a corner. Steps cost 1, sqrt 2 and sqrt 3 times the resolution.
enum class Connectivity { k6 = 6, k18 = 18, k26 = 26 };

enum class Heuristic {
  // The exact obstacle-free distance of the lattice: 3D octile for 26 neighbours
  // (sqrt3 dmin + sqrt2 (dmid - dmin) + (dmax - dmid)), its analogue for 18, Manhattan for 6.
  // Admissible and consistent; the tightest such heuristic that ignores obstacles.
  kOctile,
  kEuclidean,  // admissible and consistent, but weaker: expands more nodes
  kZero,       // Dijkstra's algorithm
};

struct AStarOptions {
  Connectivity connectivity = Connectivity::k26;
  Heuristic heuristic = Heuristic::kOctile;
};

struct AStarResult {
  PlannerStatus status = PlannerStatus::kNoPath;
  // Cells from start to goal, both included; empty unless found.
  std::vector<Eigen::Vector3i> path;
  // Length of `path` in metres (sum of its steps); +infinity unless found.
  double cost_m = std::numeric_limits<double>::infinity();
  // Nodes taken off the open list and expanded (the goal is not expanded).
  int64_t nodes_expanded = 0;
  double time_ms = 0;

  bool found() const { return status == PlannerStatus::kFound; }
};

// Optimal grid A*: F = g + h with g the cost accumulated from the start (not the straight-line
// distance from the start, which the inspection study writes and which is not A*), on a
// snapshot of an occupancy grid taken at construction. A diagonal step is legal only if every
// cell of the box it spans is free (no corner or edge cutting, the Moving AI rule); cells
// outside the grid are blocked.
//
// Internals, all for speed and exactness: costs are fixed point (2^-32 cell units, step costs
// rounded up), so equal costs tie exactly and the heuristics are exactly consistent; a returned
// path is optimal to within 2.4e-10 cell per step. Each cell's legal moves are a bit mask
// computed once. The open list is a 4-ary heap of (f, g, cell) with decrease-key (a position
// per cell), so it never holds stale entries; ties prefer larger g, and the search is
// deterministic. Search memory is reused across queries through generation stamps: a query
// touches only the cells it reaches and allocates nothing once the heap has grown. Memory:
// 20 bytes per cell. plan() mutates that memory: use one AStar per thread.
class AStar {
 public:
  explicit AStar(const OccupancyGrid& grid, const AStarOptions& options = {});

  const GridGeometry& geometry() const { return geometry_; }
  const AStarOptions& options() const { return options_; }

  // Never throws for an outcome: outside, blocked and unreachable queries return a status.
  AStarResult plan(const Eigen::Vector3i& start, const Eigen::Vector3i& goal);
  // The same between the cells containing two points (GridGeometry::cellContaining).
  AStarResult planWorld(const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W);

 private:
  struct Node {
    int64_t g;       // fixed-point cost from the start; valid when stamp == generation_
    uint32_t stamp;  // generation of the query that last touched this node
    uint32_t bits;   // bits 0-25: legal moves, 26: blocked (both fixed); 27-31: parent move
  };
  struct Entry {
    int64_t f;
    int64_t g;
    int32_t index;
  };

  int64_t heuristic(const Eigen::Vector3i& cell) const;
  void push(const Entry& entry);
  void siftUp(size_t hole, const Entry& entry);
  Entry pop();

  GridGeometry geometry_;
  AStarOptions options_;
  std::vector<Node> nodes_;
  std::vector<Entry> heap_;         // 4-ary min-heap on (f, -g)
  std::vector<uint32_t> heap_pos_;  // slot in heap_ of an open node, for decrease-key
  uint32_t generation_ = 0;
  Eigen::Vector3i goal_{0, 0, 0};
  // For the heuristics that are linear in the sorted |offset| (octile 26, Manhattan, zero):
  // h = w[0] dmax + w[1] dmid + w[2] dmin.
  bool linear_heuristic_ = true;
  std::array<int64_t, 3> heuristic_weight_{};
  std::array<int64_t, 26> step_offset_{};  // flat index offset of each move
};

}  // namespace uavsim::planning
