#include "planning/jump_point_search.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "planning/grid_moves.h"

namespace uavsim::planning {
namespace {

constexpr int kMoves = 26;
constexpr uint32_t kAllMoves = (1u << kMoves) - 1;
constexpr uint32_t kAllFree = (1u << 27) - 1;  // the 27 cells of a neighbourhood
// As AStar: one cell is 2^32, step costs rounded up.
constexpr double kScale = 4294967296.0;
const int64_t kStepCost[4] = {0, int64_t{1} << 32,
                              static_cast<int64_t>(std::ceil(std::sqrt(2.0) * kScale)),
                              static_cast<int64_t>(std::ceil(std::sqrt(3.0) * kScale))};

int moveIndex(int dx, int dy, int dz) {
  const int code = gridMoveSlot(dx, dy, dz);
  return code < 13 ? code : code - 1;
}

// The moves and the pruning tables, in neighbourhood bits (gridMoveSlot) around a cell x.
struct Tables {
  std::array<Eigen::Vector3i, kMoves> offset;
  std::array<int, kMoves> order{};  // nonzero components
  // Cells that must be free for move d from x: its spanned box, the target included.
  std::array<uint32_t, kMoves> box{};
  // The same seen from the target x: the box of the move that arrived at x, with x and the
  // cell it came from.
  std::array<uint32_t, kMoves> arrival{};
  // Moves inside d (every component zero or d's): its natural neighbours, d included.
  std::array<uint32_t, kMoves> natural{};
  // The natural neighbours but d itself, edges before faces: the jumps from every cell of a jump.
  std::array<std::vector<int>, kMoves> inner;
  // For x reached by move a, the moves b that may be forced, each with the replacements of the
  // pair (a, b) (cells that must be free for each): one move, or two moves that cost less or cost
  // the same and start with a greater move, from x - a to x + b within x's 3 x 3 x 3 cells.
  struct Candidate {
    int move;
    std::vector<uint32_t> replacements;
  };
  std::array<std::vector<Candidate>, kMoves> candidates;
};

uint32_t slotBit(const Eigen::Vector3i& o) { return 1u << gridMoveSlot(o.x(), o.y(), o.z()); }

bool inCube(const Eigen::Vector3i& o) { return (o.array().abs() <= 1).all(); }

// The cells (relative to x) of the box of move m from the cell at `from` (relative to x).
uint32_t boxFrom(const Eigen::Vector3i& from, const Eigen::Vector3i& m) {
  uint32_t mask = 0;
  for (int sub = 1; sub < 8; ++sub) {
    const Eigen::Vector3i s((sub & 1) ? m.x() : 0, (sub & 2) ? m.y() : 0, (sub & 4) ? m.z() : 0);
    if (s == Eigen::Vector3i::Zero()) continue;
    mask |= slotBit(from + s);
  }
  return mask;
}

// Moves ordered for the greatest-path argument: more diagonal first, then by index.
bool greater(const Tables& t, int a, int b) {
  return t.order[a] != t.order[b] ? t.order[a] > t.order[b] : a > b;
}

const Tables& tables() {
  static const Tables t = [] {
    Tables t;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const int d = moveIndex(dx, dy, dz);
          t.offset[d] = {dx, dy, dz};
          t.order[d] = (dx != 0) + (dy != 0) + (dz != 0);
        }
      }
    }
    for (int d = 0; d < kMoves; ++d) {
      const Eigen::Vector3i& o = t.offset[d];
      t.box[d] = boxFrom(Eigen::Vector3i::Zero(), o);
      t.arrival[d] = boxFrom(-o, o) | slotBit(-o);
      for (int e = 0; e < kMoves; ++e) {
        const Eigen::Vector3i& p = t.offset[e];
        bool inside = true;
        for (int i = 0; i < 3; ++i) inside = inside && (p[i] == 0 || p[i] == o[i]);
        if (inside) t.natural[d] |= 1u << e;
        if (inside && e != d) t.inner[d].push_back(e);
      }
      std::stable_sort(t.inner[d].begin(), t.inner[d].end(),
                       [&](int a, int b) { return t.order[a] > t.order[b]; });
    }
    const auto cost = [&](int d) { return std::sqrt(static_cast<double>(t.order[d])); };
    for (int a = 0; a < kMoves; ++a) {
      const Eigen::Vector3i p = -t.offset[a];  // the cell x was reached from
      for (int b = 0; b < kMoves; ++b) {
        if (t.natural[a] & (1u << b)) continue;
        const Eigen::Vector3i v = t.offset[a] + t.offset[b];
        if (v == Eigen::Vector3i::Zero()) continue;  // straight back: never on a shortest path
        Tables::Candidate c{b, {}};
        if (inCube(v)) c.replacements.push_back(boxFrom(p, v) | slotBit(p));
        const double pair = cost(a) + cost(b);
        for (int a2 = 0; a2 < kMoves; ++a2) {
          const Eigen::Vector3i r = p + t.offset[a2];
          if (r == Eigen::Vector3i::Zero() || !inCube(r)) continue;
          const Eigen::Vector3i b2v = v - t.offset[a2];
          if (b2v == Eigen::Vector3i::Zero() || !inCube(b2v)) continue;
          const int b2 = moveIndex(b2v.x(), b2v.y(), b2v.z());
          const double alt = cost(a2) + cost(b2);
          // Sums of two of 1, sqrt 2, sqrt 3 are equal only for the same two: no rounding here.
          const bool cheaper = alt < pair - 1e-9;
          const bool same = std::abs(alt - pair) < 1e-9;
          if (!(cheaper || (same && greater(t, a2, a)))) continue;
          c.replacements.push_back(boxFrom(p, t.offset[a2]) | boxFrom(r, t.offset[b2]) |
                                   slotBit(p));
        }
        t.candidates[a].push_back(std::move(c));
      }
    }
    return t;
  }();
  return t;
}

constexpr int kForcedCacheBits = 15;

}  // namespace

JumpPointSearch::JumpPointSearch(const BrickGrid& grid, const AStarOptions& options)
    : grid_(grid), options_(options) {
  if (options.connectivity != Connectivity::k26) {
    throw std::invalid_argument(
        "JumpPointSearch: jump point search is built for 26 neighbours; use AStar for 6 or 18");
  }
  tables();
  heuristic_weight_ = {kStepCost[1], kStepCost[2] - kStepCost[1], kStepCost[3] - kStepCost[2]};
  if (options.heuristic == Heuristic::kZero) heuristic_weight_ = {0, 0, 0};
  euclidean_ = options.heuristic == Heuristic::kEuclidean;
  forced_cache_.assign(size_t{1} << kForcedCacheBits, 0);
  heap_.resize(kHeapRoot);
  for (int a = 0; a < 3; ++a) bricks_size_[a] = (grid.size()[a] + 7) >> 3;
  seen_table_ = zeroedArray<uint32_t>(
      static_cast<size_t>(int64_t{bricks_size_.x()} * bricks_size_.y() * bricks_size_.z()));
}

int64_t JumpPointSearch::euclideanHeuristic(int a, int b, int c) {
  const double e = std::sqrt(static_cast<double>(a) * a + static_cast<double>(b) * b +
                             static_cast<double>(c) * c);
  return static_cast<int64_t>(e * kScale);  // floor, as AStar's
}

uint32_t JumpPointSearch::forced(int move, uint32_t free) {
  const uint64_t key = (static_cast<uint64_t>(move) << 27) | free;
  uint64_t& entry = forced_cache_[(key * 0x9E3779B97F4A7C15ull) >> (64 - kForcedCacheBits)];
  if ((entry >> 32) == key) return static_cast<uint32_t>(entry);
  const Tables& t = tables();
  uint32_t result = 0;
  for (const Tables::Candidate& c : t.candidates[move]) {
    if ((free & t.box[c.move]) != t.box[c.move]) continue;
    bool replaced = false;
    for (uint32_t r : c.replacements) {
      if ((free & r) == r) {
        replaced = true;
        break;
      }
    }
    if (!replaced) result |= 1u << c.move;
  }
  entry = (key << 32) | result;
  return result;
}

int32_t JumpPointSearch::newNode(int32_t cell, uint64_t seen) {
  const int32_t id = static_cast<int32_t>(nodes_.size());
  nodes_.push_back(Node{0, cell, -1, 0, 0, 0, false});
  node_seen_.push_back(seen);
  return id;
}

int32_t JumpPointSearch::nodeOf(const Eigen::Vector3i& cell, const SeenBrick& records,
                                bool* inserted) {
  *inserted = false;
  if (cell == goal_) {  // a probe reaches the goal without a record there
    if (goal_node_ < 0) {
      goal_node_ = newNode(goal_cell_, kNone);
      *inserted = true;
    }
    return goal_node_;
  }
  if (cell == start_) return 0;  // its word stays a cost
  uint64_t& word = wordOrNone(records, seenOffset(cell));
  if (word & kNodeTag) return static_cast<int32_t>(word >> 8);
  *inserted = true;
  const int32_t id = newNode(static_cast<int32_t>(grid_.geometry().flatIndex(cell)), word);
  word = (static_cast<uint64_t>(id) << 8) | kNodeTag;
  return id;
}

namespace {
// As AStar's heap: smaller f first, then larger g.
template <typename E>
unsigned __int128 key(const E& e) {
  return (static_cast<unsigned __int128>(e.f) << 64) | e.g_tie;
}
constexpr size_t kArity = 4;
}  // namespace

void JumpPointSearch::push(const Entry& entry) {
  heap_.push_back(entry);
  size_t hole = heap_.size() - 1;
  const auto k = key(entry);
  while (hole > kHeapRoot) {
    const size_t parent = (hole - kHeapRoot - 1) / kArity + kHeapRoot;
    if (!(k < key(heap_[parent]))) break;
    heap_[hole] = heap_[parent];
    hole = parent;
  }
  heap_[hole] = entry;
}

JumpPointSearch::Entry JumpPointSearch::pop() {
  const Entry top = heap_[kHeapRoot];
  const Entry last = heap_.back();
  heap_.pop_back();
  const size_t size = heap_.size();
  if (size == kHeapRoot) return top;
  const auto k = key(last);
  size_t hole = kHeapRoot;
  while (true) {
    const size_t first = kArity * (hole - kHeapRoot) + kHeapRoot + 1;
    if (first >= size) break;
    size_t best = first;
    auto best_key = key(heap_[first]);
    const size_t end = std::min(first + kArity, size);
    for (size_t c = first + 1; c < end; ++c) {
      const auto ck = key(heap_[c]);
      if (ck < best_key) {
        best_key = ck;
        best = c;
      }
    }
    if (!(best_key < k)) break;
    heap_[hole] = heap_[best];
    hole = best;
  }
  heap_[hole] = last;
  return top;
}

void JumpPointSearch::reach(const Eigen::Vector3i& cell, int64_t g, int64_t f, int move,
                            int32_t parent, uint32_t jumped, const SeenBrick& records) {
  bool inserted = false;
  const int32_t id = nodeOf(cell, records, &inserted);
  Node& v = nodes_[static_cast<size_t>(id)];
  const uint32_t bit = 1u << move;
  if (inserted || f < v.f) {  // an entry with a larger f (g) left in the heap is skipped
    v.f = f;
    v.parent = parent;
    v.moves = bit;
    v.expanded = 0;
    v.jumped = jumped;
    v.open = true;
    push({f, tie(g), id});
  } else if (f == v.f && !(v.moves & bit)) {
    v.moves |= bit;
    v.jumped |= jumped;
    if (!v.open) {  // expanded already: again, for this move
      v.open = true;
      push({f, tie(g), id});
    }
  } else {
    return;
  }
  if (cell == goal_) bound_ = std::min(bound_, g);
}

template <int kOrder>
bool JumpPointSearch::jump(Eigen::Vector3i y, uint32_t free, int move, int64_t g, int32_t parent,
                           BrickCursor cursor) {
  const Tables& t = tables();
  const Eigen::Vector3i step = t.offset[move];
  const int64_t step_cost = kStepCost[kOrder];
  constexpr int limit = kJumpLimit[kOrder];
  const uint32_t box = t.box[move];
  const uint32_t bit = 1u << move;
  for (int n = 1;; ++n) {
    if ((free & box) != box) return false;  // the step's box is not free
    y += step;                              // inside: the box was free, the cell included
    g += step_cost;
    ++scanned_;
    enter(cursor, y);
    free = neighbourhood(cursor, y);
    // Reached before at a lower cost, or at this cost by this move: so is everything this jump
    // would reach from here.
    if (g < kNotSeen) {
      const size_t o = seenOffset(y);
      const uint64_t g_u = static_cast<uint64_t>(g);
      if (!hasWord(cursor.seen, o)) {  // reached first: written, not read
        cursor.seen.bits[o >> 6] |= uint64_t{1} << (o & 63);
        cursor.seen.words[o] = (g_u << 8) | (static_cast<uint64_t>(move) << 2);
      } else {
        uint64_t& best = this->best(cursor.seen.words[o]);
        const uint64_t best_g = best >> 8;
        if (g_u > best_g || (g_u == best_g && ((best >> 2) & 31) == static_cast<uint64_t>(move))) {
          return false;
        }
        if (g_u < best_g) {
          best = (g_u << 8) | (static_cast<uint64_t>(move) << 2);
        }
      }
    }
    const int64_t f = g + heuristic(y);
    if (y.x() == goal_.x() && y.y() == goal_.y() && y.z() == goal_.z()) {
      reach(y, g, f, move, parent, 0, cursor.seen);
      return true;
    }
    if (f >= bound_) return false;  // nothing from here on can beat the goal's cost
    if (free != kAllFree && forced(move, free) != 0) {
      reach(y, g, f, move, parent, 0, cursor.seen);
      return true;
    }
    if (n >= limit || f > f_stop_) {
      reach(y, g, f, move, parent, 0, cursor.seen);
      return false;
    }
    bool found = false;
    if constexpr (kOrder > 1) {
      for (int inner : t.inner[move]) {
        if ((free & t.box[inner]) != t.box[inner]) continue;  // its first step is not free
        found = (t.order[inner] == 2 ? jump<2>(y, free, inner, g, parent, cursor)
                                     : jump<1>(y, free, inner, g, parent, cursor)) ||
                found;
      }
    }
    if (found) {
      // As in JPS, a jump whose inner jumps found a jump point stops there: its cell goes to the
      // open list, with those inner jumps done.
      reach(y, g, f, move, parent, t.natural[move] & ~bit, cursor.seen);
      return true;
    }
  }
}

void JumpPointSearch::probe(Eigen::Vector3i y, uint32_t free, int64_t g, int32_t parent) {
  const Tables& t = tables();
  // Each step's cell remembers that a probe went on from it and was blocked: a later probe
  // reaching it would follow the same steps, so each cell is walked once a query.
  int move = 0;
  BrickCursor cursor;
  while (y != goal_) {
    enter(cursor, y);
    if (!markProbed(cursor.seen, seenOffset(y))) break;
    const Eigen::Vector3i step = (goal_ - y).cwiseSign();
    move = moveIndex(step.x(), step.y(), step.z());
    if ((free & t.box[move]) != t.box[move]) break;
    y += step;
    g += kStepCost[t.order[move]];
    ++scanned_;
    // No record yet (the goal's brick gets none from a probe): the cursor's bits while in its
    // brick.
    const bool same_brick = (y.x() >> 3) == cursor.brick.x() && (y.y() >> 3) == cursor.brick.y() &&
                            (y.z() >> 3) == cursor.brick.z();
    free = same_brick ? neighbourhood(cursor, y) : neighbourhood(y);
  }
  if (y == goal_ && g < bound_) reach(y, g, g, move, parent, 0, SeenBrick{nullptr, nullptr});
}

void JumpPointSearch::evenSteps(const Eigen::Vector3i& offset,
                                std::vector<Eigen::Vector3i>* steps) {
  steps->clear();
  // Axes by the size of the offset along them: a >= b >= c. The path takes a steps, b of them
  // along the second axis too, and c of those along the third too (c corner, b - c edge and
  // a - b face moves: the jump's), each set spread evenly by rounding.
  std::array<int, 3> axis = {0, 1, 2};
  std::sort(axis.begin(), axis.end(),
            [&](int p, int q) { return std::abs(offset[p]) > std::abs(offset[q]); });
  const int64_t a = std::abs(offset[axis[0]]), b = std::abs(offset[axis[1]]),
                c = std::abs(offset[axis[2]]);
  int64_t second = 0, third = 0;
  for (int64_t i = 1; i <= a; ++i) {
    Eigen::Vector3i step = Eigen::Vector3i::Zero();
    step[axis[0]] = offset[axis[0]] > 0 ? 1 : -1;
    const int64_t second_now = (2 * b * i + a) / (2 * a);
    if (second_now > second) {
      second = second_now;
      step[axis[1]] = offset[axis[1]] > 0 ? 1 : -1;
      const int64_t third_now = (2 * c * second + b) / (2 * b);
      if (third_now > third) {
        third = third_now;
        step[axis[2]] = offset[axis[2]] > 0 ? 1 : -1;
      }
    }
    steps->push_back(step);
  }
}

void JumpPointSearch::expand(int32_t id) {
  const Tables& t = tables();
  Node& node = nodes_[static_cast<size_t>(id)];
  const uint32_t active = node.moves & ~node.expanded;
  node.expanded |= node.moves;
  const Eigen::Vector3i cell = grid_.geometry().cellFromFlat(node.cell);
  const uint32_t free = neighbourhood(cell);
  uint32_t next = 0;
  if (active & kStartBit) {
    next = kAllMoves;
  } else {
    for (uint32_t m = active; m != 0; m &= m - 1) {
      const int a = std::countr_zero(m);
      next |= t.natural[a] | (free == kAllFree ? 0 : forced(a, free));
    }
  }
  next &= ~node.jumped;
  node.jumped |= next;
  const int64_t f = node.f;  // `node` may move while jumps add nodes
  const int64_t g = f - heuristic(cell);
  f_stop_ = f + std::max(kSlack, (f - f_start_) / kSlackDivisor);
  // The most diagonal path straight to the goal: when it is free the goal is reached at this
  // node's f, the least left, and the search ends without jumping.
  if (active != 0) probe(cell, free, g, id);
  BrickCursor cursor;
  if (next != 0) enter(cursor, cell);
  for (uint32_t m = next; m != 0; m &= m - 1) {
    const int move = std::countr_zero(m);
    const int order = t.order[move];
    if (order == 1) {
      jump<1>(cell, free, move, g, id, cursor);
    } else if (order == 2) {
      jump<2>(cell, free, move, g, id, cursor);
    } else {
      jump<3>(cell, free, move, g, id, cursor);
    }
  }
}

void JumpPointSearch::newSeenBrick(uint32_t& entry, int64_t brick) {
  const size_t slot = seen_bricks_.size();
  if (slot == seen_capacity_) {  // the next page, twice the last
    const size_t bricks = kSeenPageBricks << seen_words_.size();
    for (const auto& [pages, words] :
         {std::pair{&seen_words_, bricks * 512}, std::pair{&seen_bits_, bricks * kSeenBits}}) {
      pages->emplace_back(HugePageAllocator<uint64_t>().allocate(words), PageDeleter{words});
    }
    seen_capacity_ += bricks;
  }
  seen_bricks_.push_back(brick);
  std::fill_n(seenRecords(slot).bits, kSeenBits, 0);
  entry = static_cast<uint32_t>(slot + 1);
}

void JumpPointSearch::resetQuery() {
  for (int64_t b : seen_bricks_) seen_table_[static_cast<size_t>(b)] = 0;
  seen_bricks_.clear();
  nodes_.clear();
  node_seen_.clear();
  goal_node_ = -1;
  heap_.resize(kHeapRoot);
}

AStarResult JumpPointSearch::planWorld(const Eigen::Vector3d& start_W,
                                       const Eigen::Vector3d& goal_W) {
  const auto start = geometry().cellContaining(start_W);
  const auto goal = geometry().cellContaining(goal_W);
  if (!start || !goal) {
    AStarResult result;
    result.status = !start ? PlannerStatus::kStartOutside : PlannerStatus::kGoalOutside;
    return result;
  }
  return plan(*start, *goal);
}

AStarResult JumpPointSearch::plan(const Eigen::Vector3i& start, const Eigen::Vector3i& goal,
                                  const PlannerTermination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  AStarResult result;
  const auto finish = [&](PlannerStatus status) -> AStarResult {
    result.status = status;
    result.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return std::move(result);
  };
  const GridGeometry& geometry = grid_.geometry();
  if (!geometry.contains(start)) return finish(PlannerStatus::kStartOutside);
  if (!geometry.contains(goal)) return finish(PlannerStatus::kGoalOutside);
  if (grid_.isBlocked(start)) return finish(PlannerStatus::kStartBlocked);
  if (grid_.isBlocked(goal)) return finish(PlannerStatus::kGoalBlocked);
  if (start == goal) {
    result.path.push_back(start);
    result.cost_m = 0.0;
    return finish(PlannerStatus::kFound);
  }
  goal_ = goal;
  start_ = start;
  goal_cell_ = static_cast<int32_t>(geometry.flatIndex(goal));
  bound_ = std::numeric_limits<int64_t>::max();
  scanned_ = 0;
  const int32_t start_id = newNode(static_cast<int32_t>(geometry.flatIndex(start)), kNone);
  nodes_[static_cast<size_t>(start_id)].moves = kStartBit;
  f_start_ = heuristic(start);
  nodes_[static_cast<size_t>(start_id)].f = f_start_;
  push({f_start_, tie(0), start_id});
  // The budget bounds the expansions, and with them what the search may reach and hold.
  const int64_t budget =
      options_.max_expansions > 0 ? options_.max_expansions : std::numeric_limits<int64_t>::max();
  const size_t brick_budget =
      static_cast<size_t>(std::max<int64_t>(1, budget / kBudgetCellsPerBrick));
  const size_t node_budget =
      static_cast<size_t>(std::min<int64_t>(budget / kBudgetExpansionsPerNode, int64_t{1} << 31));
  const int64_t scan_budget =
      budget > std::numeric_limits<int64_t>::max() / kBudgetScansPerExpansion
          ? std::numeric_limits<int64_t>::max()
          : budget * kBudgetScansPerExpansion;
  int32_t goal_id = -1;
  bool limited = false;
  bool stopped = false;
  // The next expansion at which to look at `stop` (never, for a condition that cannot stop).
  int64_t next_look = stop.canStop() ? 0 : std::numeric_limits<int64_t>::max();
  while (heap_.size() > kHeapRoot) {
    const Entry top = pop();
    Node& node = nodes_[static_cast<size_t>(top.node)];
    if (top.f != node.f) continue;  // left behind by a better cost
    node.open = false;
    if (node.cell == goal_cell_) {
      goal_id = top.node;
      break;
    }
    if (result.nodes_expanded >= budget || seen_bricks_.size() > brick_budget ||
        nodes_.size() > node_budget || scanned_ > scan_budget) {
      limited = true;
      break;
    }
    if (result.nodes_expanded >= next_look) {
      if (stop.stopped()) {
        stopped = true;
        break;
      }
      next_look += PlannerTermination::kCheckEvery;
    }
    ++result.nodes_expanded;
    expand(top.node);
  }
  result.cells_scanned = scanned_;
  result.cells_reached = static_cast<int64_t>(seen_bricks_.size()) * 512;
  if (goal_id < 0) {
    resetQuery();
    return finish(limited   ? PlannerStatus::kSearchLimit
                  : stopped ? PlannerStatus::kStopped
                            : PlannerStatus::kNoPath);
  }
  // The jump points back to the start, and between each two a path of the jump's cost: the
  // moves of the jump interleaved evenly (close to the straight segment, which the shortcut after
  // the search can then often take) when all of them are legal, else the jump's own cells (it went
  // along the most diagonal move first, so each step is the sign of what is left).
  std::vector<int32_t> chain;
  for (int32_t id = goal_id; id >= 0; id = nodes_[static_cast<size_t>(id)].parent) {
    chain.push_back(nodes_[static_cast<size_t>(id)].cell);
  }
  std::reverse(chain.begin(), chain.end());
  const Tables& t = tables();
  std::array<int64_t, 4> order_count{};
  Eigen::Vector3i cell = geometry.cellFromFlat(chain.front());
  result.path.push_back(cell);
  std::vector<Eigen::Vector3i> even;
  for (size_t i = 1; i < chain.size(); ++i) {
    const Eigen::Vector3i to = geometry.cellFromFlat(chain[i]);
    evenSteps(to - cell, &even);
    bool legal = true;
    Eigen::Vector3i c = cell;
    for (const Eigen::Vector3i& step : even) {
      const int move = moveIndex(step.x(), step.y(), step.z());
      if ((neighbourhood(c) & t.box[move]) != t.box[move]) {
        legal = false;
        break;
      }
      c += step;
    }
    if (legal) {
      for (const Eigen::Vector3i& step : even) {
        cell += step;
        ++order_count[step.cwiseAbs().sum()];
        result.path.push_back(cell);
      }
      continue;
    }
    while (cell != to) {
      const Eigen::Vector3i step = (to - cell).cwiseSign();
      cell += step;
      ++order_count[step.cwiseAbs().sum()];
      result.path.push_back(cell);
    }
  }
  result.cost_m =
      geometry.resolution_m() * (double(order_count[1]) + std::sqrt(2.0) * double(order_count[2]) +
                                 std::sqrt(3.0) * double(order_count[3]));
  resetQuery();
  return finish(PlannerStatus::kFound);
}

}  // namespace uavsim::planning
