#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "planning/astar.h"
#include "planning/brick_grid.h"
#include "planning/huge_page_allocator.h"

namespace uavsim::planning {

// Jump point search (Harabor and Grastien, "Online Graph Pruning for Pathfinding on Grid Maps",
// AAAI 2011), in 3D as Liu et al. use it for quadrotors ("Planning Dynamically Feasible
// Trajectories for Quadrotors Using Safe Flight Corridors in 3-D Complex Environments", RA-L
// 2017): the same graph as AStar with 26 neighbours (steps 1, sqrt 2, sqrt 3 times the
// resolution, a diagonal step legal only when the whole box it spans is free, outside the grid
// blocked), the same fixed-point costs and heuristics, and a path of the same cost, found with
// far fewer open-list operations.
//
// Why the cost is the same (the rule the tables are built from, not a list of cases): among the
// optimal paths to a cell take the one whose sequence of moves is greatest, comparing moves by
// how diagonal they are and then by a fixed index. None of its consecutive pairs of moves (a, b)
// can be replaced, inside the 3 x 3 x 3 cells around the cell between them, by one legal move
// or by two legal moves that cost less or cost the same and start with a greater move: that
// would give a shorter path or a greater one. So a search that follows, after a move a, only
// the moves b for which no such replacement is legal there, still finds that path. Those b are
// the moves inside a (every component zero or a's: its natural neighbours), plus, next to
// obstacles, forced neighbours. A run of cells with no forced neighbour is walked without the
// open list (a jump): straight along a face move; along an edge or corner move, with jumps along
// the moves inside it from every cell. A jump stops, and its cell goes to the open list, at a
// forced neighbour, at the goal, where an inner jump stopped at one of those (as in JPS), after
// kJumpLimit cells, or where f exceeds the f of the node it started from by more than kSlack (so
// that the open list, in f order, decides how far the search goes in open space, not the
// jumps). A cell reached again at the same cost by another move is expanded again for that
// move only.
//
// Three prunings beyond JPS, each of which removes only states that cannot be on that path:
// a jump stops at a cell an earlier jump reached at a lower cost (everything after it is reached
// cheaper through the earlier one), or at the same cost by the same move (the same walk); once
// the goal is reached at cost U nothing with f >= U is walked or pushed; and each expanded node
// first walks the most diagonal path to the goal (the sign of what is left, each step): when
// that is free the goal is reached at the node's f, the least left, which ends the search in open
// space after one expansion (each cell of such a walk is walked once a query).
//
// The first of them is why a straight jump reads each cell's word instead of only the clear
// bits (as Harabor and Grastien's block-based jumps, ICAPS 2014, read 64 cells a word): on
// Moving AI BC1's first 1000 problems, straight jumps that stepped over clear cells without
// their words expanded 2.0 times the nodes, stepped through 8 times the cells and took 2.3 times
// the CPU. Half the cells a jump steps through have a word already, and reading it is where the
// jumps stall; writing the words of a run of clear cells no jump reached yet a brick at a time
// (40% of the cells) gave the same searches and no gain. On BC1's first 1000 problems face moves
// take 91% of the 247 M steps; of their 224 M steps 119 M reach a cell first, 56 M reach it
// again cheaper and 32 M stop at a cheaper record, and in perf nearly half of the face jumps'
// time waits on three loads: the brick's bits, the cell's word and a node's copy of it.
//
// A found path is the cells from start to goal, each step a legal move; it may be another path
// than AStar's of the same cost. nodes_expanded counts the cells taken off the open list
// (jump points), cells_scanned the cells its jumps and walks stepped through.
//
// Memory: 8.25 bytes a cell its jumps reached (by 8 x 8 x 8 bricks, in pages reused across
// queries), a record per cell that entered the open list (found from the cell's 8 bytes, no
// hash), and what the grid computes where the jumps go.
// plan() mutates that memory: one per thread.
class JumpPointSearch {
 public:
  // Throws std::invalid_argument unless options.connectivity is k26 (other move sets: AStar).
  explicit JumpPointSearch(const BrickGrid& grid, const AStarOptions& options = {});

  const GridGeometry& geometry() const { return grid_.geometry(); }
  const AStarOptions& options() const { return options_; }

  // As AStar::plan: never throws for an outcome. With options.max_expansions = N > 0 the search
  // also stops (kSearchLimit) once it has reached more than 8 N cells (bricks of its 8-byte
  // records: N / 64), entered N / 4 cells into the open list, or stepped through 64 N cells, so
  // that its memory and time are bounded before it starts.
  AStarResult plan(const Eigen::Vector3i& start, const Eigen::Vector3i& goal,
                   const PlannerTermination& stop = PlannerTermination());
  AStarResult planWorld(const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W);

  // The longest jump along a face, an edge and a corner move (cells) before its end goes to the
  // open list, and how far above the f of the node it started from a jump may go: one cell (in
  // the costs' fixed point), or a quarter of how far that f is above the start's, whichever is
  // more. Past that its cell goes to the open list, to be taken up in f order. Measured on Moving
  // AI BC1 (its first 300 problems): lengths of 64 to 1000 and slacks of 0.25 to 1 cell cost the
  // same within 10%, lengths of 8 or no slack up to twice as much; with a goal sealed off in an
  // open 200^3 grid a fixed slack of one cell made 6.3e6 cells nodes (430 MB, 22 s), the
  // quarter 6e5 (131 MB, 3.6 s), and BC1 the same.
  static constexpr std::array<int, 4> kJumpLimit = {0, 256, 64, 64};
  static constexpr int64_t kSlack = int64_t{1} << 32;
  static constexpr int64_t kSlackDivisor = 4;
  static constexpr int64_t kBudgetCellsPerBrick = 64;  // bricks of 512 cells: 8 cells an expansion
  static constexpr int64_t kBudgetExpansionsPerNode = 4;
  static constexpr int64_t kBudgetScansPerExpansion = 64;

 private:
  // A brick's records (the words and bits below).
  struct SeenBrick {
    uint64_t* words;
    uint64_t* bits;
  };
  struct Node {
    int64_t f;          // g + the cell's heuristic (in g's order for the cell; the heap's key)
    int32_t cell;       // flat index
    int32_t parent;     // node the jump to this one started from; -1 for the start
    uint32_t moves;     // bits 0-25: moves it was reached by at cost g; kStartBit for the start
    uint32_t expanded;  // of `moves`, those already expanded
    uint32_t jumped;    // moves already jumped along from it at cost g
    bool open;          // an entry with cost g is in the heap
  };
  // 16 bytes, so that a node's four children in the heap fill one cache line (kHeapRoot): the
  // entry is current when f is its node's, and ties in f go to the larger g (as AStar's), here g
  // in units of 2^-20 cell (kTieShift, saturating), which decides only the order among equal f.
  struct Entry {
    int64_t f;
    uint32_t g_tie;  // smaller for a larger g (tie(g))
    int32_t node;
  };
  static constexpr int kTieShift = 12;
  // The 4-ary heap's root sits at heap_[3], so that each node's four children fill one 64-byte
  // line of the (64-byte aligned) array.
  static constexpr size_t kHeapRoot = 3;
  static uint32_t tie(int64_t g) {
    return ~static_cast<uint32_t>(std::min<int64_t>(g >> kTieShift, UINT32_MAX));
  }
  static constexpr uint32_t kStartBit = 1u << 26;

  // Called for every cell a jump steps through: inline, the octile sum without branches.
  int64_t heuristic(const Eigen::Vector3i& cell) const {
    const int a = std::abs(cell.x() - goal_.x());
    const int b = std::abs(cell.y() - goal_.y());
    const int c = std::abs(cell.z() - goal_.z());
    if (euclidean_) [[unlikely]]
      return euclideanHeuristic(a, b, c);
    const int hi = std::max(a, std::max(b, c)), lo = std::min(a, std::min(b, c));
    return heuristic_weight_[0] * hi + heuristic_weight_[1] * (a + b + c - hi - lo) +
           heuristic_weight_[2] * lo;
  }
  static int64_t euclideanHeuristic(int a, int b, int c);
  uint32_t forced(int move, uint32_t free_neighbourhood);
  void expand(int32_t node);
  // The steps of an evenly interleaved path of the jump's moves over `offset`.
  static void evenSteps(const Eigen::Vector3i& offset, std::vector<Eigen::Vector3i>* steps);
  void probe(Eigen::Vector3i from, uint32_t free, int64_t g, int32_t parent);
  // The cells around c that are inside and free (bit gridMoveSlot), all 27 when c is clear.
  uint32_t neighbourhood(const Eigen::Vector3i& c) const {
    return grid_.isClear(c) ? (1u << 27) - 1 : grid_.freeNeighbourhood(c);
  }
  // The cell entered the open list at cost g by `move` from the jump of `parent`, with the moves
  // `jumped` from it already done. `records`: the cell's brick's (unused for the goal).
  void reach(const Eigen::Vector3i& cell, int64_t g, int64_t f, int move, int32_t parent,
             uint32_t jumped, const SeenBrick& records);
  // The node of a cell, added when it has none yet.
  int32_t nodeOf(const Eigen::Vector3i& cell, const SeenBrick& records, bool* inserted);
  int32_t newNode(int32_t cell, uint64_t seen);
  void push(const Entry& entry);
  Entry pop();
  void resetQuery();
  // What a jump left in a cell this query, one word: the least cost it was reached at (bits
  // 8-63), the move it was first reached by at that cost (bits 2-6). kNone: not reached. Once the
  // cell has a node (but the start's and the goal's), the word is its node's index (bits 8-39)
  // with kNodeTag, and what it was is in node_seen_ (8 bytes a node, apart from the nodes: a jump
  // that crosses a node reads only those).
  static constexpr uint64_t kNodeTag = uint64_t{1} << 7;
  static constexpr uint64_t kNone = ~uint64_t{0} & ~kNodeTag;
  static constexpr int64_t kNotSeen = (int64_t{1} << 56) - 1;  // costs from here on are not kept
  // A brick's records: 512 words, one a cell (seenOffset), and 16 words of bits, layer z & 7 as
  // BrickGrid's: bits[z & 7] bit (x & 7) + 8 (y & 7) when the cell has a word this query,
  // bits[8 + (z & 7)] when probe() went on from it and was blocked. A word is written once its bit
  // is set, so a jump into a cell no jump reached, and a probe, read two lines of bits a brick,
  // not a word a cell, and a new brick clears 128 bytes.
  static constexpr size_t kSeenBits = 16;
  static bool hasWord(const SeenBrick& b, size_t o) { return (b.bits[o >> 6] >> (o & 63)) & 1; }
  // Marks cell o probed; false when it was already.
  static bool markProbed(const SeenBrick& b, size_t o) {
    uint64_t& layer = b.bits[8 + (o >> 6)];
    const uint64_t bit = uint64_t{1} << (o & 63);
    if (layer & bit) return false;
    layer |= bit;
    return true;
  }
  // The word of cell o, kNone when it had none.
  static uint64_t& wordOrNone(const SeenBrick& b, size_t o) {
    if (!hasWord(b, o)) {
      b.bits[o >> 6] |= uint64_t{1} << (o & 63);
      b.words[o] = kNone;
    }
    return b.words[o];
  }
  // The least cost and move of a cell's word: the word itself or its node's.
  uint64_t& best(uint64_t& word) {
    return (word & kNodeTag) ? node_seen_[static_cast<size_t>(word >> 8)] : word;
  }
  // The records of a brick (BrickGrid::brickIndex: the same bricks), the brick added when it has
  // none yet; and a cell's place in them.
  SeenBrick seenBase(int64_t brick) {
    uint32_t& entry = seen_table_[static_cast<size_t>(brick)];
    if (entry == 0) newSeenBrick(entry, brick);
    return seenRecords(entry - 1);
  }
  // Page p of the records holds kSeenPageBricks << p bricks: a slot's page is its bit width,
  // and pages never move, so nothing is copied as a query reaches more.
  static constexpr int kSeenPageShift = 6;
  static constexpr size_t kSeenPageBricks = size_t{1} << kSeenPageShift;
  SeenBrick seenRecords(size_t slot) const {
    const size_t q = (slot >> kSeenPageShift) + 1;
    const int page = std::bit_width(q) - 1;
    const size_t i = slot - (((size_t{1} << page) - 1) << kSeenPageShift);
    const size_t p = static_cast<size_t>(page);
    return {seen_words_[p].get() + i * 512, seen_bits_[p].get() + i * kSeenBits};
  }
  static size_t seenOffset(const Eigen::Vector3i& c) {
    return static_cast<size_t>((c.x() & 7) | ((c.y() & 7) << 3) | ((c.z() & 7) << 6));
  }
  // A walk's brick: its clear bits and records, looked up again only when a step leaves it.
  struct BrickCursor {
    Eigen::Vector3i brick{-1, -1, -1};
    const uint64_t* clear = nullptr;
    SeenBrick seen{nullptr, nullptr};
  };
  void enter(BrickCursor& k, const Eigen::Vector3i& c) {
    const Eigen::Vector3i b(c.x() >> 3, c.y() >> 3, c.z() >> 3);
    if (b.x() == k.brick.x() && b.y() == k.brick.y() && b.z() == k.brick.z()) return;
    k.brick = b;
    const int64_t i = grid_.brickIndex(c);
    k.clear = grid_.clearLayers(c, i);
    k.seen = seenBase(i);
  }
  // neighbourhood() of a cell inside the grid, in the cursor's brick.
  uint32_t neighbourhood(const BrickCursor& k, const Eigen::Vector3i& c) const {
    return ((k.clear[c.z() & 7] >> BrickGrid::cellBit(c)) & 1) ? (1u << 27) - 1
                                                               : grid_.freeNeighbourhood(c);
  }
  void newSeenBrick(uint32_t& entry, int64_t brick);
  // True when it stopped at the goal or a forced neighbour (itself or in an inner jump).
  // `free` is from's neighbourhood (what neighbourhood() returns); `cursor` from's brick or none
  // (an inner jump starts in its outer jump's brick, most steps without a lookup). kOrder: the
  // move's nonzero components (1 face, 2 edge, 3 corner), its cost and limit fixed at compile time.
  template <int kOrder>
  bool jump(Eigen::Vector3i from, uint32_t free, int move, int64_t g, int32_t parent,
            BrickCursor cursor);

  const BrickGrid& grid_;
  AStarOptions options_;
  Eigen::Vector3i start_{0, 0, 0};
  Eigen::Vector3i goal_{0, 0, 0};
  int32_t goal_cell_ = 0;
  int64_t bound_ = 0;  // the goal's best cost so far (its f); nothing at or above it is pushed
  int64_t scanned_ = 0;
  int64_t f_stop_ = 0;      // jumps of the node being expanded end where f goes above this
  int64_t f_start_ = 0;     // the start's f: the least cost the goal could have
  int32_t goal_node_ = -1;  // the start is node 0
  std::vector<Node, HugePageAllocator<Node>> nodes_;
  std::vector<uint64_t, HugePageAllocator<uint64_t>> node_seen_;
  std::vector<Entry, HugePageAllocator<Entry>> heap_;
  std::vector<uint64_t> forced_cache_;  // (move << 27 | neighbourhood) << 32 | forced moves
  // Per 8 x 8 x 8 brick of the grid, 1 + its slot in the pages (0: not reached this
  // query); the slots of the bricks reached, released after each query.
  Eigen::Vector3i bricks_size_;
  ZeroedArray<uint32_t> seen_table_;
  struct PageDeleter {
    size_t words = 0;
    void operator()(uint64_t* p) const { HugePageAllocator<uint64_t>().deallocate(p, words); }
  };
  using Page = std::unique_ptr<uint64_t[], PageDeleter>;
  std::vector<Page> seen_words_, seen_bits_;
  size_t seen_capacity_ = 0;  // bricks the pages hold
  std::vector<int64_t> seen_bricks_;
  std::array<int64_t, 3> heuristic_weight_{};
  bool euclidean_ = false;
};

}  // namespace uavsim::planning
