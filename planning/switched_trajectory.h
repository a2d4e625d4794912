#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "planning/trajectory.h"

namespace uavsim::planning {

// A reference that is rewritten while it is flown (re-planning): a first trajectory, then from
// each switch time on the trajectory switched to (its own t = 0 at the switch). Continuity
// across a switch is the caller's: switch to a trajectory that starts in the state the current
// one has there (a BrakingTrajectory of it, a new plan that starts where that one stops).
class SwitchedTrajectory final : public Trajectory {
 public:
  // Keeps a reference to `first`, which must outlive it.
  explicit SwitchedTrajectory(const Trajectory& first);

  // From t_s on, `next`. Pieces scheduled after t_s are dropped (kept alive: a later piece
  // may refer to an earlier one, never the other way). Returns `next`.
  const Trajectory& switchAt(double t_s, std::unique_ptr<const Trajectory> next);

  // The piece flown at t_s and its own time there.
  std::pair<const Trajectory*, double> pieceAt(double t_s) const;
  int switches() const { return static_cast<int>(pieces_.size()) - 1; }

  TrajectorySample sample(double t_s) const override;
  double duration_s() const override;
  // The length flown along the pieces in turn, each up to its switch.
  double length_m() const override;

 private:
  struct Piece {
    double start_s;
    const Trajectory* trajectory;
  };
  std::vector<Piece> pieces_;
  std::vector<std::unique_ptr<const Trajectory>> owned_;
};

// The length of `t` between its times t0_s and t1_s, sampled every step_s.
double flownLength_m(const Trajectory& t, double t0_s, double t1_s, double step_s = 0.02);

}  // namespace uavsim::planning
