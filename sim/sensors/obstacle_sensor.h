#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "control/reactive_avoidance.h"
#include "sim/base/normal_stream.h"
#include "sim/sensors/obstacle_sensor_options.h"

namespace uavsim::sim {

// One dynamic obstacle as it truly is at a step.
struct TrackedTruth {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // centre
  double bounding_radius_m = 0.0;
};

// The range-limited obstacle sensor and its tracker, which give the reactive layer the
// dynamic obstacles through a noisy path:
// - measurement k is taken at the first step with t_s >= k / rate_hz (k = 0, 1, ...,
//   1e-9 s tolerance; a step that passes several takes one and skips the rest);
// - obstacle i is seen when its centre is within range_m of the true vehicle position.
//   The sensor measures it relative to the vehicle, and the tracker places that on the
//   vehicle's own estimate: z = p_est_W + (p_obs_W - p_true_W) + sigma_m * n, n ~ N(0, I);
// - each seen obstacle has an alpha-beta track (position, velocity). A new track starts
//   at its first measurement with zero velocity; then, dt the time since its last one,
//     p- = p + v dt,  r = z - p-,  p = p- + kAlpha r,  v = v + (kBeta / dt) r;
// - a track is dropped at a measurement that does not see its obstacle (out of range);
//   every measurement updates or drops every track, so none can go stale. An obstacle
//   back in range starts a new track;
// - tracks() are extrapolated at constant velocity to the t_s of the last update(), so
//   between measurements the reactive layer sees no stale positions.
// Each measurement draws three deviates (x, y, z) from the "obstacle_sensor" stream for every
// obstacle of the list in its order, seen or not, so one obstacle's range does not shift
// another's noise.
class ObstacleSensor {
 public:
  // Benedict-Bordner gains, beta = alpha^2 / (2 - alpha): the pair that minimises noise
  // plus transient error for a constant-velocity target. alpha = 0.25 because the reactive
  // layer extrapolates the velocity up to its horizon (2 s), which magnifies velocity noise:
  // at steady state the position noise is 0.44 sigma and the velocity noise 0.054 sigma *
  // rate_hz (1.1 mm/s per mm of sigma at 20 Hz; alpha = 0.5 gives 4). The price is lag:
  // errors decay by sqrt(1 - alpha) = 0.87 per measurement, to 1 % in 1.6 s at 20 Hz.
  static constexpr double kAlpha = 0.25;
  static constexpr double kBeta = kAlpha * kAlpha / (2.0 - kAlpha);

  // seed: the run's "obstacle_sensor" stream (sim/random_streams.h). Throws InvalidValue
  // unless params.validate() passes.
  ObstacleSensor(const ObstacleSensorParams& params, std::uint64_t seed);

  // Called every physics step (t_s non-decreasing) with the true and estimated vehicle
  // positions and the obstacles, always in the same order: a track's id is the index
  // of its obstacle in this list. Returns whether it measured at this step.
  bool update(double t_s, const Eigen::Vector3d& p_true_W, const Eigen::Vector3d& p_est_W,
              const std::vector<TrackedTruth>& obstacles);

  // The obstacles tracked now, in order of id.
  const std::vector<control::SensedObstacle>& tracks() const { return tracks_; }
  const ObstacleSensorParams& params() const { return params_; }

 private:
  struct Track {
    bool live = false;
    double t_s = 0.0;  // of its last measurement
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  };

  ObstacleSensorParams params_;
  NormalStream normal_;
  std::uint64_t next_k_ = 0;    // index of the next measurement
  std::vector<Track> filters_;  // one per obstacle, by index
  std::vector<control::SensedObstacle> tracks_;
};

}  // namespace uavsim::sim
