#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>

namespace uavsim::planning {

// When a planner's search must stop, whatever it has found (OMPL's PlannerTerminationCondition):
// at a deadline, when a flag another thread sets is up (or any condition), or at whichever comes
// first. The default never stops, and a search given it runs as it would without one.
//
// The search loops look at it every kCheckEvery expansions (A*, jump point search, the
// potential-field descent), every iteration (the ant colony), or as often as OMPL's loop does
// (the sampling planners): a stop is late by at most that much work. A search it stopped ends
// with PlannerStatus::kStopped, or, for a planner that improves a path over time (the ant
// colony, the sampling planners), with the best path found before the stop.
class PlannerTermination {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::int64_t kCheckEvery = 1024;

  PlannerTermination() = default;

  static PlannerTermination never() { return {}; }
  static PlannerTermination at(Clock::time_point deadline) {
    PlannerTermination t;
    t.deadline_ = deadline;
    return t;
  }
  // At `allowance` from now.
  static PlannerTermination after(std::chrono::duration<double> allowance) {
    return at(Clock::now() + std::chrono::duration_cast<Clock::duration>(allowance));
  }
  // When `flag` is true; the flag must outlive the search.
  static PlannerTermination when(const std::atomic<bool>& flag) {
    return when([&flag] { return flag.load(std::memory_order_relaxed); });
  }
  // When `condition` returns true (called from the searching thread, and for PRM* from OMPL's
  // polling thread too).
  static PlannerTermination when(std::function<bool()> condition) {
    PlannerTermination t;
    t.condition_ = std::move(condition);
    return t;
  }
  // This condition or `deadline`, whichever comes first.
  PlannerTermination orAt(Clock::time_point deadline) const {
    PlannerTermination t = *this;
    t.deadline_ = deadline_ && *deadline_ < deadline ? *deadline_ : deadline;
    return t;
  }

  // False for a condition that never stops a search: the loops then skip looking at it.
  bool canStop() const { return deadline_.has_value() || condition_ != nullptr; }
  bool stopped() const {
    if (condition_ && condition_()) return true;
    return deadline_ && Clock::now() >= *deadline_;
  }

 private:
  std::optional<Clock::time_point> deadline_;
  std::function<bool()> condition_;
};

}  // namespace uavsim::planning
