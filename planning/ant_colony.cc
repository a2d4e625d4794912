#include "planning/ant_colony.h"

#include <bit>
#include <cassert>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "core/require.h"
#include "planning/grid_moves.h"

namespace uavsim::planning {
namespace {

using Clock = std::chrono::steady_clock;

// Uniform doubles in [0, 1) from the raw 64-bit output, identical on every platform (the
// standard distributions are implementation-defined).
class UniformStream {
 public:
  explicit UniformStream(uint64_t seed) : engine_(seed) {}
  double next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

// Pheromone on directed edges, only those that received a deposit: open addressing with
// linear probing on 64-bit keys (0 marks an empty slot).
class EdgePheromone {
 public:
  EdgePheromone() : keys_(1024, 0), values_(1024, 0.0) {}

  static uint64_t key(int64_t cell, int move) {
    return ((static_cast<uint64_t>(cell) << 5) | static_cast<uint64_t>(move)) + 1;
  }
  double get(uint64_t key) const {
    for (size_t i = slot(key);; i = (i + 1) & mask()) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == 0) return 0.0;
    }
  }
  void add(uint64_t key, double value) {
    if (2 * (count_ + 1) > keys_.size()) grow();
    size_t i = slot(key);
    while (keys_[i] != 0 && keys_[i] != key) i = (i + 1) & mask();
    if (keys_[i] == 0) {
      keys_[i] = key;
      ++count_;
    }
    values_[i] += value;
  }
  void scaleAll(double factor) {
    for (double& v : values_) v *= factor;
  }
  size_t size() const { return count_; }

 private:
  size_t mask() const { return keys_.size() - 1; }
  size_t slot(uint64_t key) const {
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >>
                               (64 - std::countr_zero(keys_.size())));
  }
  void grow() {
    std::vector<uint64_t> keys(keys_.size() * 2, 0);
    std::vector<double> values(values_.size() * 2, 0.0);
    std::swap(keys, keys_);
    std::swap(values, values_);
    count_ = 0;
    for (size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] != 0) add(keys[i], values[i]);
    }
  }

  std::vector<uint64_t> keys_;
  std::vector<double> values_;
  size_t count_ = 0;
};

struct Candidate {
  int move;
  int64_t cell;
  int md;
  double fixed;  // eta^beta, times (eps + R)^-gamma for the intent heuristic
  double repulsion;
};

}  // namespace

void AntColonyOptions::validate() const {
  constexpr const char* kOwner = "ant colony";
  requireInRange(ants, 1, kMaxAnts, kOwner, "ants");
  requireAtLeast(iterations, 1, kOwner, "iterations");
  requireAtLeast(stall_iterations, 1, kOwner, "stall_iterations");
  requireNonNegative(alpha, kOwner, "alpha");
  requireNonNegative(beta, kOwner, "beta");
  requireNonNegative(gamma, kOwner, "gamma");
  requireInRange(rho, 0.0, 1.0, kOwner, "rho", Ends::kOpenLow);
  requirePositive(q, kOwner, "q");
  requireNonNegative(omega, kOwner, "omega");
  requireNonNegative(elitist_weight, kOwner, "elitist_weight");
  requireAtLeast(max_steps, 0, kOwner, "max_steps");  // 0 chooses it from the grid size
}

AntColony::AntColony(const OccupancyGrid& grid, const AntColonyOptions& o)
    : grid_(grid), options_(o), field_(grid, o.field) {
  o.validate();
}

AntColonyResult AntColony::plan(const Eigen::Vector3i& start, const Eigen::Vector3i& goal,
                                uint64_t seed, const PlannerTermination& stop) const {
  const auto t0 = Clock::now();
  AntColonyResult result;
  const auto finish = [&](PlannerStatus status) {
    result.status = status;
    result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return result;
  };
  const GridGeometry& g = grid_.geometry();
  if (!g.contains(start)) return finish(PlannerStatus::kStartOutside);
  if (!g.contains(goal)) return finish(PlannerStatus::kGoalOutside);
  if (grid_.occupied(start)) return finish(PlannerStatus::kStartBlocked);
  if (grid_.occupied(goal)) return finish(PlannerStatus::kGoalBlocked);
  const double res = g.resolution_m();
  const DistanceField& distance = field_.distance();
  if (start == goal) {
    result.path = {start};
    result.length_m = 0.0;
    result.clearance_m = distance.distance_m(start);
    result.cost = options_.omega > 0 && std::isfinite(result.clearance_m)
                      ? options_.omega / result.clearance_m
                      : 0.0;
    result.best_iteration = 0;
    return finish(PlannerStatus::kFound);
  }

  const AntColonyOptions& o = options_;
  const auto& moves = gridMoves();
  std::array<int64_t, kMoveCount> step{};
  for (int d = 0; d < kMoveCount; ++d) {
    const Eigen::Vector3i& m = moves[d].offset;
    step[d] = m.x() + int64_t{g.size().x()} * (m.y() + int64_t{g.size().y()} * m.z());
  }
  const int64_t goal_index = g.flatIndex(goal);
  const int64_t start_index = g.flatIndex(start);
  const int max_steps =
      o.max_steps > 0 ? o.max_steps : 10 * (g.size().x() + g.size().y() + g.size().z()) + 1000;
  const bool use_field = o.gamma > 0.0;
  const bool intent = o.field.heuristic == FieldHeuristic::kIntent;

  // What the walk needs per cell, side by side in memory; the terms that do not depend on the
  // current cell are computed on first use.
  constexpr uint32_t kUnknown = 1u << 31;    // legal moves not computed yet
  constexpr uint32_t kDeposited = 1u << 30;  // some edge out of the cell holds a deposit
  constexpr uint32_t kLegalMask = (1u << kMoveCount) - 1;
  struct CellState {
    double fixed = -1.0;        // eta^beta, times (eps + R)^-gamma for the intent heuristic
    double repulsion = 1.0;     // R (1 when the field is off)
    uint32_t visited = 0;       // id of the last ant that entered the cell
    uint32_t flags = kUnknown;  // legal moves (bits 0-25), kUnknown, kDeposited
  };
  std::vector<CellState> state(static_cast<size_t>(g.cellCount()));
  const auto fixedTerm = [&](CellState& c, const Eigen::Vector3i& cell) {
    if (c.fixed < 0.0) {
      const double eta = 1.0 / (cell - goal).cast<double>().norm();
      c.fixed = std::pow(eta, o.beta);
      if (use_field) {
        c.repulsion = field_.repulsion(cell);
        if (intent) {
          c.fixed *=
              std::isfinite(c.repulsion) ? std::pow(o.field.epsilon + c.repulsion, -o.gamma) : 0.0;
        }
      }
    }
    return c.fixed;
  };
  // A^gamma = (MD_b + min MD)^-gamma, tabulated over the integers it can take.
  const int md_max = 2 * (g.size().x() + g.size().y() + g.size().z()) + 8;
  std::vector<double> attraction_pow;
  if (use_field && intent) {
    attraction_pow.resize(md_max + 1);
    for (int k = 1; k <= md_max; ++k)
      attraction_pow[k] = std::pow(static_cast<double>(k), -o.gamma);
  }

  const double l0_m = octileDistance_cells(start, goal) * res;
  double tau0 = o.q / (o.rho * l0_m);
  double scale = 1.0;  // true pheromone = scale * (tau0 + stored)
  EdgePheromone stored;
  UniformStream random(seed);
  uint32_t ant_id = 0;
  const auto legalAt = [&](int64_t index, const Eigen::Vector3i& cell) {
    uint32_t& m = state[index].flags;
    if (m & kUnknown) m = (m & kDeposited) | legalMoves(grid_, cell);
    return m & kLegalMask;
  };

  struct Tour {
    std::vector<int64_t> cells;
    std::vector<Eigen::Vector3i> coords;  // of cells
    std::vector<int> moves;               // moves[i] enters state[i + 1]
    double length_m = 0.0;
    double clearance_m = 0.0;
    double cost = 0.0;
  };
  std::vector<Tour> arrived;
  Tour best;
  bool have_best = false;
  std::vector<Candidate> candidates;
  candidates.reserve(kMoveCount);
  std::vector<double> weights(kMoveCount);

  const auto walk = [&](Tour& tour) {
    tour.cells.assign(1, start_index);
    tour.coords.assign(1, start);
    tour.moves.clear();
    ++ant_id;
    state[start_index].visited = ant_id;
    for (int steps = 0; steps < max_steps; ++steps) {
      const int64_t a = tour.cells.back();
      const Eigen::Vector3i a_cell = tour.coords.back();
      uint32_t legal = legalAt(a, a_cell);
      candidates.clear();
      int goal_move = -1;
      int best_md = std::numeric_limits<int>::max();
      for (; legal != 0; legal &= legal - 1) {
        const int d = std::countr_zero(legal);
        const int64_t b = a + step[d];
        CellState& cb = state[b];
        if (cb.visited == ant_id) continue;
        if (b == goal_index) {
          goal_move = d;
          break;
        }
        const Eigen::Vector3i b_cell = a_cell + moves[d].offset;
        const double f = fixedTerm(cb, b_cell);
        if (use_field && !std::isfinite(cb.repulsion)) continue;  // prohibited
        const int md = PotentialField::manhattan(b_cell, goal);
        best_md = std::min(best_md, md);
        candidates.push_back({d, b, md, f, cb.repulsion});
      }
      if (goal_move >= 0) {
        tour.cells.push_back(goal_index);
        tour.coords.push_back(goal);
        tour.moves.push_back(goal_move);
        ++result.ant_steps;
        return true;
      }
      if (candidates.empty()) {  // dead end: back off one cell, which stays visited
        tour.cells.pop_back();
        tour.coords.pop_back();
        if (tour.cells.empty()) return false;
        tour.moves.pop_back();
        continue;
      }
      double total = 0.0;
      const bool deposited = (state[a].flags & kDeposited) != 0;
      for (size_t c = 0; c < candidates.size(); ++c) {
        const Candidate& k = candidates[c];
        double tau = tau0 + (deposited ? stored.get(EdgePheromone::key(a, k.move)) : 0.0);
        if (o.alpha != 1.0) tau = std::pow(tau, o.alpha);
        double w = tau * k.fixed;
        if (use_field) {
          if (intent) {
            w *= attraction_pow[k.md + best_md];
          } else {
            const double phi =
                field_.heuristic(PotentialField::attraction(k.md, best_md), k.repulsion);
            w *= std::pow(phi, o.gamma);
          }
        }
        weights[c] = w;
        total += w;
      }
      size_t pick = candidates.size() - 1;
      if (total > 0.0 && std::isfinite(total)) {
        double r = random.next() * total;
        for (size_t c = 0; c < candidates.size(); ++c) {
          r -= weights[c];
          if (r < 0.0) {
            pick = c;
            break;
          }
        }
      } else {  // every weight underflowed: choose uniformly
        pick =
            std::min(candidates.size() - 1,
                     static_cast<size_t>(random.next() * static_cast<double>(candidates.size())));
      }
      const Candidate& chosen = candidates[pick];
      state[chosen.cell].visited = ant_id;
      tour.cells.push_back(chosen.cell);
      tour.coords.push_back(tour.coords.back() + moves[chosen.move].offset);
      tour.moves.push_back(chosen.move);
      ++result.ant_steps;
    }
    return false;
  };
  const auto deposit = [&](const Tour& tour, double amount) {
    const double v = amount / scale;
    for (size_t i = 0; i < tour.moves.size(); ++i) {
      stored.add(EdgePheromone::key(tour.cells[i], tour.moves[i]), v);
      state[tour.cells[i]].flags |= kDeposited;
    }
  };

  // Drops detours: wherever a later cell of the tour is a legal move from an earlier one, the
  // cells between go. The tour stays a path of the graph and only gets shorter.
  std::vector<int32_t> tour_position(static_cast<size_t>(g.cellCount()), 0);
  const auto prune = [&](Tour& t) {
    const size_t n = t.cells.size();
    for (size_t j = 0; j < n; ++j) tour_position[t.cells[j]] = static_cast<int32_t>(j);
    size_t out = 0;
    for (size_t i = 0; i < n; ++out) {
      t.cells[out] = t.cells[i];
      t.coords[out] = t.coords[i];
      if (out > 0) t.moves[out - 1] = t.moves[i - 1];
      if (i + 1 == n) break;
      // The farthest later tour cell that is a legal move away (entries at or before i may
      // have been overwritten, entries after i are intact).
      size_t next = i + 1;
      int next_move = -1;
      for (uint32_t legal = legalAt(t.cells[i], t.coords[i]); legal != 0; legal &= legal - 1) {
        const int m = std::countr_zero(legal);
        const int64_t b = t.cells[i] + step[m];
        const size_t j = static_cast<size_t>(tour_position[b]);
        if (j > next && j < n && t.cells[j] == b) {
          next = j;
          next_move = m;
        }
      }
      if (next_move >= 0) t.moves[next - 1] = next_move;
      i = next;
    }
    t.cells.resize(out + 1);
    t.coords.resize(out + 1);
    t.moves.resize(out);
  };

  Tour tour;
  const bool may_stop = stop.canStop();
  bool stopped = false;
  for (int it = 1; it <= o.iterations; ++it) {
    if (may_stop && stop.stopped()) {
      stopped = true;
      break;
    }
    arrived.clear();
    for (int k = 0; k < o.ants; ++k) {
      if (!walk(tour)) continue;
      ++result.ants_arrived;
      prune(tour);
      tour.length_m = 0.0;
      tour.clearance_m = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < tour.cells.size(); ++i) {
        tour.clearance_m = std::min(tour.clearance_m, distance.distanceAt_m(tour.cells[i]));
        if (i > 0) tour.length_m += moves[tour.moves[i - 1]].length_cells * res;
      }
      tour.cost =
          tour.length_m +
          (o.omega > 0 && std::isfinite(tour.clearance_m) ? o.omega / tour.clearance_m : 0.0);
      if (!have_best || tour.cost < best.cost) {
        best = tour;
        have_best = true;
        result.best_iteration = it;
      }
      arrived.push_back(tour);
    }
    result.iterations = it;
    // Evaporation of every edge at once, then the deposits.
    scale *= 1.0 - o.rho;
    if (scale < 1e-200 || o.rho == 1.0) {
      stored.scaleAll(scale);
      tau0 *= scale;
      scale = 1.0;
      if (o.rho == 1.0) {
        stored = EdgePheromone();
        tau0 = o.q / (o.rho * l0_m);
      }
    }
    for (const Tour& t : arrived) deposit(t, o.q / t.cost);
    if (have_best && o.elitist_weight > 0) deposit(best, o.elitist_weight * o.q / best.cost);
    result.best_cost_per_iteration.push_back(have_best ? best.cost
                                                       : std::numeric_limits<double>::infinity());
    if (have_best && it - result.best_iteration >= o.stall_iterations) break;
  }
  if (!have_best) return finish(stopped ? PlannerStatus::kStopped : PlannerStatus::kNoPath);
  result.path = best.coords;
  result.length_m = best.length_m;
  result.clearance_m = best.clearance_m;
  result.cost = best.cost;
  return finish(PlannerStatus::kFound);
}

}  // namespace uavsim::planning
