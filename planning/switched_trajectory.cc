#include "planning/switched_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavsim::planning {

SwitchedTrajectory::SwitchedTrajectory(const Trajectory& first) {
  pieces_.push_back({0.0, &first});
}

const Trajectory& SwitchedTrajectory::switchAt(double t_s, std::unique_ptr<const Trajectory> next) {
  if (!next || !std::isfinite(t_s)) {
    throw std::invalid_argument("SwitchedTrajectory::switchAt: needs a trajectory and a time");
  }
  // The first piece stays: it covers every time before the first switch.
  while (pieces_.size() > 1 && pieces_.back().start_s >= t_s) pieces_.pop_back();
  const Trajectory& added = *next;
  owned_.push_back(std::move(next));
  pieces_.push_back({t_s, &added});
  return added;
}

std::pair<const Trajectory*, double> SwitchedTrajectory::pieceAt(double t_s) const {
  auto it = std::upper_bound(pieces_.begin() + 1, pieces_.end(), t_s,
                             [](double t, const Piece& p) { return t < p.start_s; });
  const Piece& p = *(it - 1);
  return {p.trajectory, t_s - p.start_s};
}

TrajectorySample SwitchedTrajectory::sample(double t_s) const {
  const auto [piece, local_s] = pieceAt(t_s);
  return piece->sample(local_s);
}

double SwitchedTrajectory::duration_s() const {
  return pieces_.back().start_s + pieces_.back().trajectory->duration_s();
}

double SwitchedTrajectory::length_m() const {
  double length = 0.0;
  for (size_t i = 0; i + 1 < pieces_.size(); ++i) {
    length +=
        flownLength_m(*pieces_[i].trajectory, 0.0, pieces_[i + 1].start_s - pieces_[i].start_s);
  }
  return length + pieces_.back().trajectory->length_m();
}

double flownLength_m(const Trajectory& t, double t0_s, double t1_s, double step_s) {
  double length = 0.0;
  Eigen::Vector3d previous = t.sample(t0_s).p_W;
  for (double s = t0_s + step_s; s < t1_s + step_s; s += step_s) {
    const Eigen::Vector3d p = t.sample(std::min(s, t1_s)).p_W;
    length += (p - previous).norm();
    previous = p;
  }
  return length;
}

}  // namespace uavsim::planning
