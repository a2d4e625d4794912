#include "sim/flight/estimation_stage.h"

#include <algorithm>

#include "sim/base/random_streams.h"

namespace uavsim::sim {
namespace {

// Every latency the GPS takes (GpsParams::validate()) is one the EKF fuses.
static_assert(GpsParams::kMaxLatency_s <= control::EkfEstimator::kMaxLatency_s);

control::EkfParams ekfParams(const ImuParams& imu, const GpsParams& gps) {
  control::EkfParams p;
  p.gyro_noise_radps = imu.gyro_noise_radps;
  p.accel_noise_mps2 = imu.accel_noise_mps2;
  p.gyro_bias_walk = imu.gyro_bias_walk;
  p.accel_bias_walk = imu.accel_bias_walk;
  // The vehicle starts at a surveyed point, at rest: its initial state is well known.
  p.initial_position_sigma_m = std::max(0.01, gps.sigma_m);
  p.initial_velocity_sigma_mps = 0.05;
  p.initial_gyro_bias_sigma_radps = 0.003;  // the gyros are calibrated at rest before take-off
  p.max_latency_s = gps.latency_s;          // none: nothing kept, a fix fused as it comes
  return p;
}

}  // namespace

EstimationStage::EstimationStage(const Scenario& s, const RigidState& x0)
    : use_ekf_(s.controller.estimator == Estimator::kEkf),
      imu_(s.disturbances.sensors.imu, streamSeed(s.sim.seed, streams::kImu)),
      gps_(s.disturbances.sensors.gps, streamSeed(s.sim.seed, streams::kGps)),
      ekf_(ekfParams(s.disturbances.sensors.imu, s.disturbances.sensors.gps),
           {x0.p_W, x0.v_W, x0.q_WB, x0.omega_B}),
      // A fix with no noise at all still needs a variance for the filter.
      gps_sigma_m_(std::max(s.disturbances.sensors.gps.sigma_m, 1e-4)) {}

void EstimationStage::update(FlightData& d) {
  const RigidState& x = d.x;
  if (!use_ekf_) {
    d.estimate = {x.p_W, x.v_W, x.q_WB, x.omega_B,
                  x.q_WB.conjugate() * (d.a_W + Eigen::Vector3d(0.0, 0.0, kStandardGravity_mps2))};
    return;
  }
  if (const std::optional<ImuSample> m = imu_.update(d.t_s, x.q_WB, x.omega_B, d.a_W)) {
    ekf_.predict(m->omega_B, m->f_B, m->dt_s);
  }
  if (const std::optional<GpsFix> fix = gps_.update(d.t_s, x.p_W)) {
    ekf_.correctPosition(fix->p_W, std::max(fix->sigma_m, gps_sigma_m_), fix->t_measured_s);
  }
  d.estimate = ekf_.estimate();
}

void EstimationStage::recordError(const FlightData& d) {
  if (use_ekf_) error_.add((d.estimate.p_W - d.x.p_W).norm());
}

std::optional<double> EstimationStage::rmse_m() const {
  if (!use_ekf_) return std::nullopt;
  return error_.rms();
}

}  // namespace uavsim::sim
