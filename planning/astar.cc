#include "planning/astar.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "planning/thread_spare.h"

namespace uavsim::planning {
namespace {

constexpr int kMoves = 26;
constexpr int kParentShift = 27;
constexpr uint32_t kLegalMask = (1u << kMoves) - 1;
constexpr uint32_t kKnownBit = 1u << 26;
constexpr uint32_t kParentMask = 31u << kParentShift;
constexpr uint32_t kNotInHeap = 0;
// One cell in fixed point. Step costs are rounded up so that the floor of the Euclidean
// distance never exceeds a path's cost (exact admissibility and consistency).
constexpr double kScale = 4294967296.0;  // 2^32
const int64_t kStepCost[4] = {0, int64_t{1} << 32,
                              static_cast<int64_t>(std::ceil(std::sqrt(2.0) * kScale)),
                              static_cast<int64_t>(std::ceil(std::sqrt(3.0) * kScale))};

struct Move {
  Eigen::Vector3i offset;
  int order;          // nonzero components: 1 face, 2 edge, 3 corner
  uint32_t required;  // moves whose target cells must be free (the spanned box), itself included
};

int moveIndex(int dx, int dy, int dz) {
  const int code = (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);  // 0..26, 13 is no move
  return code < 13 ? code : code - 1;
}

const std::array<Move, kMoves>& moves() {
  static const std::array<Move, kMoves> table = [] {
    std::array<Move, kMoves> t{};
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          Move& m = t[moveIndex(dx, dy, dz)];
          m.offset = {dx, dy, dz};
          m.order = (dx != 0) + (dy != 0) + (dz != 0);
          // The box spanned by the move holds the cells whose offset keeps a subset of the
          // move's nonzero components.
          for (int sub = 1; sub < 8; ++sub) {
            const int sx = (sub & 1) ? dx : 0, sy = (sub & 2) ? dy : 0, sz = (sub & 4) ? dz : 0;
            if (sx == 0 && sy == 0 && sz == 0) continue;
            m.required |= 1u << moveIndex(sx, sy, sz);
          }
        }
      }
    }
    return t;
  }();
  return table;
}

uint32_t activeMoves(Connectivity connectivity) {
  uint32_t mask = 0;
  for (int d = 0; d < kMoves; ++d) {
    if (moves()[d].order <= (connectivity == Connectivity::k6    ? 1
                             : connectivity == Connectivity::k18 ? 2
                                                                 : 3)) {
      mask |= 1u << d;
    }
  }
  return mask;
}

}  // namespace

struct AStar::Spare {
  ZeroedArray<Node> nodes;
  ZeroedArray<uint32_t> heap_pos;
  std::vector<Entry> heap;  // empty, with its capacity
  int64_t count = 0;
  uint32_t generation = 0;  // the last one its nodes were stamped with
};

AStar::~AStar() {
  if (!nodes_ || layout_.bricked || layout_.count > kBrickedMinCells) return;
  Spare* s = ThreadSpare<Spare>::get();
  if (s == nullptr || (s->nodes && s->count > layout_.count)) return;  // keep the larger
  s->nodes = std::move(nodes_);
  s->heap_pos = std::move(heap_pos_);
  s->heap = std::move(heap_);
  s->count = layout_.count;
  s->generation = generation_;
}

void AStar::takeMemory() {
  Spare* s = ThreadSpare<Spare>::get();
  if (s != nullptr && s->nodes && s->count >= layout_.count) {
    nodes_ = std::move(s->nodes);
    heap_pos_ = std::move(s->heap_pos);
    heap_ = std::move(s->heap);
    generation_ = s->generation;
    epoch_ = generation_ + 1;  // 0 after 2^32 generations: plan() then forgets every stamp
    return;
  }
  nodes_ = zeroedArray<Node>(static_cast<size_t>(layout_.count));
  heap_pos_ = zeroedArray<uint32_t>(static_cast<size_t>(layout_.count));
}

AStar::AStar(const OccupancyGrid& grid, const AStarOptions& options)
    : geometry_(grid.geometry()),
      options_(options),
      snapshot_(grid),
      blocked_(snapshot_.data().data()),
      active_moves_(activeMoves(options.connectivity)),
      layout_(nodeLayout(grid.size(), options.node_order)) {
  const Eigen::Vector3i n = geometry_.size();
  const int64_t plane = int64_t{n.x()} * n.y();
  for (int d = 0; d < kMoves; ++d) {
    const Eigen::Vector3i& o = moves()[d].offset;
    step_offset_[d] = o.x() + int64_t{n.x()} * o.y() + plane * o.z();
    const auto& sh = layout_.shift;
    brick_step_[d] = o.x() + o.y() * (1 << sh[0]) + o.z() * (1 << (sh[0] + sh[1]));
  }
  switch (options.heuristic) {
    case Heuristic::kZero:
      heuristic_weight_ = {0, 0, 0};
      break;
    case Heuristic::kEuclidean:
      linear_heuristic_ = false;
      break;
    case Heuristic::kOctile:
      if (options.connectivity == Connectivity::k26) {
        heuristic_weight_ = {kStepCost[1], kStepCost[2] - kStepCost[1],
                             kStepCost[3] - kStepCost[2]};
      } else if (options.connectivity == Connectivity::k6) {
        heuristic_weight_ = {kStepCost[1], kStepCost[1], kStepCost[1]};
      } else {
        linear_heuristic_ = false;
      }
      break;
  }
}

AStar::Layout AStar::nodeLayout(const Eigen::Vector3i& size, NodeOrder order) {
  Layout flat;
  flat.bricks_x = size.x();
  flat.bricks_xy = int64_t{size.x()} * size.y();
  flat.count = flat.bricks_xy * size.z();
  if (order == NodeOrder::kFlat) return flat;
  // Rows of nodes no longer than a page keep a row's neighbours on shared pages.
  if (order == NodeOrder::kAutomatic &&
      (flat.count <= kBrickedMinCells || int64_t{size.x()} * int64_t{sizeof(Node)} <= 4096)) {
    return flat;
  }
  Layout layout;
  layout.bricked = true;
  int64_t bricks[3];
  int64_t count = 1;
  for (int a = 0; a < 3; ++a) {
    int shift = 0;
    while (shift < 3 && (1 << shift) < size[a]) ++shift;
    layout.shift[a] = shift;
    bricks[a] = (size[a] + (1 << shift) - 1) >> shift;
    count *= bricks[a] << shift;
  }
  if (count > std::numeric_limits<int32_t>::max()) return flat;
  layout.bricks_x = bricks[0];
  layout.bricks_xy = bricks[0] * bricks[1];
  layout.count = count;
  return layout;
}

uint32_t AStar::legalMoves(const Eigen::Vector3i& cell, int64_t index) const {
  const Eigen::Vector3i& n = geometry_.size();
  const auto& table = moves();
  uint32_t free = 0;
  if ((cell.array() > 0).all() && (cell.array() < n.array() - 1).all()) {
    for (int d = 0; d < kMoves; ++d) {
      free |= uint32_t{blocked_[static_cast<size_t>(index + step_offset_[d])] == 0} << d;
    }
  } else {  // outside the grid counts as blocked
    for (int d = 0; d < kMoves; ++d) {
      if (geometry_.contains(cell + table[d].offset)) {
        free |= uint32_t{blocked_[static_cast<size_t>(index + step_offset_[d])] == 0} << d;
      }
    }
  }
  if (free == kLegalMask) return active_moves_;
  uint32_t legal = 0;
  for (int d = 0; d < kMoves; ++d) {
    const uint32_t req = table[d].required;
    legal |= uint32_t{(free & req) == req} << d;
  }
  return legal & active_moves_;
}

int64_t AStar::heuristic(const Eigen::Vector3i& cell) const {
  int a = std::abs(cell.x() - goal_.x());
  int b = std::abs(cell.y() - goal_.y());
  int c = std::abs(cell.z() - goal_.z());
  switch (options_.heuristic) {
    case Heuristic::kZero:
      return 0;
    case Heuristic::kEuclidean: {
      const double e = std::sqrt(static_cast<double>(a) * a + static_cast<double>(b) * b +
                                 static_cast<double>(c) * c);
      return static_cast<int64_t>(e * kScale);  // floor: never above any path's cost
    }
    case Heuristic::kOctile:
      break;
  }
  // Sort so that a >= b >= c.
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  switch (options_.connectivity) {
    case Connectivity::k6:
      return kStepCost[1] * (int64_t{a} + b + c);
    case Connectivity::k18: {
      if (a >= b + c) return kStepCost[2] * (int64_t{b} + c) + kStepCost[1] * (a - b - c);
      const int64_t s = int64_t{a} + b + c;
      return kStepCost[2] * (s / 2) + kStepCost[1] * (s % 2);
    }
    case Connectivity::k26:
      break;
  }
  return kStepCost[3] * c + kStepCost[2] * (b - c) + kStepCost[1] * (a - b);
}

namespace {
// Heap order: smaller f first, then larger g (deeper nodes: fewer expansions on ties), as one
// branch-free 128-bit comparison. Both are >= 0.
template <typename E>
unsigned __int128 key(const E& e) {
  return (static_cast<unsigned __int128>(e.f) << 64) | ~static_cast<uint64_t>(e.g);
}
constexpr size_t kArity = 4;
}  // namespace

void AStar::siftUp(size_t hole, const Entry& entry) {
  const auto k = key(entry);
  while (hole > 0) {
    const size_t parent = (hole - 1) / kArity;
    if (!(k < key(heap_[parent]))) break;
    heap_[hole] = heap_[parent];
    heap_pos_[heap_[hole].node] = static_cast<uint32_t>(hole + 1);
    hole = parent;
  }
  heap_[hole] = entry;
  heap_pos_[entry.node] = static_cast<uint32_t>(hole + 1);
}

void AStar::push(const Entry& entry) {
  heap_.push_back(entry);
  siftUp(heap_.size() - 1, entry);
}

AStar::Entry AStar::pop() {
  const Entry top = heap_.front();
  heap_pos_[top.node] = kNotInHeap;
  const Entry last = heap_.back();
  heap_.pop_back();
  const size_t size = heap_.size();
  if (size == 0) return top;
  const auto k = key(last);
  size_t hole = 0;
  while (true) {
    const size_t first = kArity * hole + 1;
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
    heap_pos_[heap_[hole].node] = static_cast<uint32_t>(hole + 1);
    hole = best;
  }
  heap_[hole] = last;
  heap_pos_[last.node] = static_cast<uint32_t>(hole + 1);
  return top;
}

AStarResult AStar::planWorld(const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W) {
  const auto start = geometry_.cellContaining(start_W);
  const auto goal = geometry_.cellContaining(goal_W);
  if (!start) {
    AStarResult result;
    result.status = PlannerStatus::kStartOutside;
    return result;
  }
  if (!goal) {
    AStarResult result;
    result.status = PlannerStatus::kGoalOutside;
    return result;
  }
  return plan(*start, *goal);
}

// The search itself, with the node layout fixed at compile time (the flat layout's inner loop
// stays as lean as before bricks existed). Returns whether the goal was reached.
template <bool kBricked>
bool AStar::search(const Eigen::Vector3i& start, int32_t start_index, int32_t goal_index,
                   int64_t* nodes_expanded) {
  const uint32_t gen = generation_;
  const Eigen::Vector3i goal = goal_;
  const Eigen::Vector3i size = geometry_.size();
  const int32_t plane = size.x() * size.y();  // < 2^31: the grid has fewer cells
  const auto& table = moves();

  const auto h = [&](const Eigen::Vector3i& c) -> int64_t {
    if (!linear_heuristic_) return heuristic(c);
    int a = std::abs(c.x() - goal.x()), b = std::abs(c.y() - goal.y()),
        e = std::abs(c.z() - goal.z());
    if (a < b) std::swap(a, b);
    if (b < e) std::swap(b, e);
    if (a < b) std::swap(a, b);
    return heuristic_weight_[0] * a + heuristic_weight_[1] * b + heuristic_weight_[2] * e;
  };

  const int32_t start_node = node(start);
  Node& s = nodes_[start_node];
  if (s.stamp < epoch_) s.bits = 0;  // left by an earlier AStar's search
  s.g = 0;
  s.stamp = gen;
  push({h(start), 0, start_index, start_node});
  // One comparison an expansion, with or without a budget or a termination condition: `limit` is
  // the budget, or with a condition that may stop the next expansion at which to look at it.
  const int64_t budget =
      options_.max_expansions > 0 ? options_.max_expansions : std::numeric_limits<int64_t>::max();
  const bool may_stop = stop_ != nullptr && stop_->canStop();
  int64_t limit = may_stop ? std::min<int64_t>(budget, 0) : budget;
  bool reached = false;
  while (!heap_.empty()) {
    const Entry top = pop();
    if (top.index == goal_index) {
      reached = true;
      break;
    }
    if (*nodes_expanded >= limit) {
      if (*nodes_expanded >= budget) {
        search_limited_ = true;
        break;
      }
      if (stop_->stopped()) {
        search_stopped_ = true;
        break;
      }
      limit = std::min(budget, limit + PlannerTermination::kCheckEvery);
    }
    ++*nodes_expanded;
    const int k = top.index / plane;
    const int rest = top.index - k * plane;
    const int j = rest / size.x();
    const Eigen::Vector3i cell(rest - j * size.x(), j, k);
    // All 26 neighbours of a cell off its brick's faces share its brick: a fixed node step.
    const auto& sh = layout_.shift;
    const auto off_faces = [](int c, int shift) {
      const unsigned m = (1u << shift) - 1;
      return (static_cast<unsigned>(c) & m) - 1u < m - 1u;
    };
    const bool in_brick = kBricked && off_faces(cell.x(), sh[0]) && off_faces(cell.y(), sh[1]) &&
                          off_faces(cell.z(), sh[2]);
    uint32_t bits = nodes_[top.node].bits;
    if (!(bits & kKnownBit)) {
      bits = (bits & kParentMask) | kKnownBit | legalMoves(cell, top.index);
      nodes_[top.node].bits = bits;
    }
    uint32_t legal = bits & kLegalMask;
    while (legal != 0) {
      const int d = std::countr_zero(legal);
      legal &= legal - 1;
      const int32_t vi = static_cast<int32_t>(top.index + step_offset_[d]);
      const Eigen::Vector3i vc = cell + table[d].offset;
      const int32_t vn = !kBricked ? vi : in_brick ? top.node + brick_step_[d] : node(vc);
      Node& v = nodes_[vn];
      const int64_t g = top.g + kStepCost[table[d].order];
      const bool seen = v.stamp == gen;
      if (seen && v.g <= g) continue;
      if (v.stamp < epoch_) v.bits = 0;  // left by an earlier AStar's search
      v.stamp = gen;
      v.g = g;
      v.bits = (v.bits & ~kParentMask) | (uint32_t(d) << kParentShift);
      const Entry entry{g + h(vc), g, vi, vn};
      // An open node moves up in place; a new (or, never with these consistent heuristics
      // but kept for safety, a closed) node is pushed.
      if (seen && heap_pos_[vn] != kNotInHeap) {
        siftUp(heap_pos_[vn] - 1, entry);
      } else {
        push(entry);
      }
    }
  }
  return reached;
}

AStarResult AStar::plan(const Eigen::Vector3i& start, const Eigen::Vector3i& goal,
                        const PlannerTermination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  AStarResult result;
  const auto finish = [&](PlannerStatus status) -> AStarResult {
    result.status = status;
    result.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return std::move(result);
  };
  if (!geometry_.contains(start)) return finish(PlannerStatus::kStartOutside);
  if (!geometry_.contains(goal)) return finish(PlannerStatus::kGoalOutside);
  const int32_t start_index = static_cast<int32_t>(geometry_.flatIndex(start));
  const int32_t goal_index = static_cast<int32_t>(geometry_.flatIndex(goal));
  if (blocked_[start_index]) return finish(PlannerStatus::kStartBlocked);
  if (blocked_[goal_index]) return finish(PlannerStatus::kGoalBlocked);
  if (start == goal) {  // what a search would return, without its memory (a hover's plan)
    result.path.push_back(start);
    result.cost_m = 0.0;
    return finish(PlannerStatus::kFound);
  }
  if (!nodes_) takeMemory();  // the first search takes the per-cell memory

  if (++generation_ == 0) {
    // After 2^32 generations the stamps could alias: forget every node, once.
    std::fill_n(nodes_.get(), layout_.count, Node{});
    generation_ = 1;
    epoch_ = 1;
  }
  goal_ = goal;
  search_limited_ = false;
  search_stopped_ = false;
  stop_ = &stop;
  const bool reached = layout_.bricked
                           ? search<true>(start, start_index, goal_index, &result.nodes_expanded)
                           : search<false>(start, start_index, goal_index, &result.nodes_expanded);
  // The search may have stopped with nodes still open.
  for (const Entry& e : heap_) heap_pos_[e.node] = kNotInHeap;
  heap_.clear();
  stop_ = nullptr;
  if (!reached) {
    return finish(search_limited_   ? PlannerStatus::kSearchLimit
                  : search_stopped_ ? PlannerStatus::kStopped
                                    : PlannerStatus::kNoPath);
  }

  // Walk the parent moves back from the goal.
  const auto& table = moves();
  std::array<int64_t, 4> order_count{};
  Eigen::Vector3i cell = goal;
  result.path.push_back(cell);
  while (cell != start) {
    const int d = static_cast<int>(nodes_[node(cell)].bits >> kParentShift);
    cell -= table[d].offset;
    ++order_count[table[d].order];
    result.path.push_back(cell);
  }
  std::reverse(result.path.begin(), result.path.end());
  result.cost_m =
      geometry_.resolution_m() * (double(order_count[1]) + std::sqrt(2.0) * double(order_count[2]) +
                                  std::sqrt(3.0) * double(order_count[3]));
  return finish(PlannerStatus::kFound);
}

}  // namespace uavsim::planning
