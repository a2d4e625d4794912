#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>

#include "sim/base/normal_stream.h"
#include "sim/sensors/gps_options.h"

namespace uavsim::sim {

// One GPS position fix and the time the receiver took it (not the time it arrived).
struct GpsFix {
  double t_measured_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double sigma_m = 0.0;  // the noise's standard deviation of this fix, per axis
};

// A GPS receiver sampled by the physics loop:
// - fix k is measured at the first step with t_s >= k / rate_hz (k = 0, 1, ..., 1e-9 s
//   tolerance), from the true position at that step: p_W = p_true_W + b_W + sigma_m * n,
//   n ~ N(0, I). A step that passes several fix times takes one fix and skips the rest;
// - b_W is a random walk, 0 at the first fix, then b_W += bias_walk * sqrt(dt) * n_b per
//   fix, dt the time since the previous fix (1 / rate_hz), so Var(b) = bias_walk^2 * t;
// - a fix is delivered at the first step with t_s >= t_measured_s + latency_s. If several
//   are due at one step (steps coarser than the fix interval), the newest is returned and
//   the older ones are dropped: a receiver reports its latest solution, not a backlog.
// Each fix draws six deviates from the "gps" stream, whatever the parameters: n_b x, y, z,
// then n x, y, z. Dropouts draw from a generator of their own (seeded from the same seed), so
// a fix's noise is the same with and without them; without dropouts nothing draws from it.
class GpsSensor {
 public:
  // seed: the run's "gps" stream (sim/random_streams.h). Throws InvalidValue unless
  // params.validate() passes.
  GpsSensor(const GpsParams& params, std::uint64_t seed);

  // Called every physics step with the true position at t_s (t_s non-decreasing).
  // Returns the fix delivered at this step, if any.
  std::optional<GpsFix> update(double t_s, const Eigen::Vector3d& p_true_W);

  // The bias of the most recent fix measured (not necessarily delivered yet).
  const Eigen::Vector3d& bias_W() const { return bias_W_; }
  const GpsParams& params() const { return params_; }

 private:
  GpsParams params_;
  NormalStream normal_;
  Eigen::Vector3d bias_W_ = Eigen::Vector3d::Zero();
  std::uint64_t next_k_ = 0;               // index of the next fix to measure
  std::optional<double> last_measured_s_;  // for the bias walk's dt
  std::deque<GpsFix> in_flight_;           // measured, not yet delivered; oldest first
  std::mt19937_64 dropout_rng_;
  std::uint64_t outage_left_ = 0;  // fixes still to be lost
};

}  // namespace uavsim::sim
