#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/inspection_summary.h"
#include "sim/flight/rate_clock.h"
#include "sim/physics/ray_caster.h"

namespace uavsim::sim {

// Stage "camera" (vehicle.payload.camera; docs/inspection.md): every step the gimbal slews
// towards its mode's aim within its rate limit (under `conductors`, chosen at each frame: the
// conductors within reach, in groups that fit a frame, one group a frame in turn); at rate_hz a
// frame is taken from the true pose composed with the gimbal's, and every target sample of the
// world (WorldModel::inspectionSamples) is scored on it: seen when inside the frustum, its GSD,
// incidence and blur within scenario `inspection`, and unoccluded (a ray cast at the world's scene
// stops short of it). A sample keeps its best frame (the smallest GSD). Frames are scored as they
// are taken: the state they need (velocity, rates, the gimbal's slew) is at hand, and nothing is
// kept of a frame after it.
//
// Reads: d.n, d.t_s, d.x. Writes nothing of FlightData.
class CameraStage {
 public:
  explicit CameraStage(const FlightModel& model);

  void update(const FlightModel& model, FlightData& d);

  InspectionSummary summary() const;
  std::vector<CoverageRow> coverage() const;

  // The camera's pose at the last frame (optical frame: z along the axis); identity before one.
  const Eigen::Isometry3d& lastFrame_WC() const { return last_X_WC_; }

 private:
  void slew(const FlightData& d, double dt_s);
  void takeFrame(const FlightData& d);
  // kConductors: aims at the next group of the conductors within reach of c_W; false (the aim
  // kept) when none is.
  bool aimAtConductors(const Eigen::Vector3d& c_W);
  // kNearestUnseen: aims at the nearest sample no frame has seen that a frame at c_W could
  // resolve and has in view (docs/inspection.md).
  void aimAtNearestUnseen(const Eigen::Vector3d& c_W);

  const CameraParams camera_;
  const InspectionCriteria criteria_;
  const GimbalPointing pointing_;  // kMission resolved
  const InspectionSamples& samples_;
  // kConductors: the polylines of every conductor of the targets' power lines.
  std::vector<const std::vector<Eigen::Vector3d>*> conductors_;
  std::size_t sweep_ = 0;  // frames aimed at conductors: the group aimed at next
  RayCaster caster_;
  RateClock clock_;
  double dt_s_;
  double max_range_m_;  // beyond it no GSD is within criteria_.gsd_mm
  // The gimbal's stabilised pointing (world yaw, pitch down positive) and its last rates.
  double yaw_rad_ = 0.0, pitch_rad_ = 0.0;
  double yaw_rate_radps_ = 0.0, pitch_rate_radps_ = 0.0;
  Eigen::Vector3d aim_W_ = Eigen::Vector3d::Zero();
  bool has_aim_ = false;
  Eigen::Isometry3d last_X_WC_ = Eigen::Isometry3d::Identity();
  std::vector<double> best_gsd_m_;  // +inf: not seen
  std::vector<double> best_time_s_;
  std::vector<int> target_frames_;
  std::vector<std::pair<double, std::size_t>> resolvable_;  // nearest_unseen: (range^2, sample)
  std::vector<std::int64_t> target_seen_at_;  // the last frame that saw the target
  std::int64_t frames_ = 0;
  int blurred_frames_ = 0;
};

}  // namespace uavsim::sim
