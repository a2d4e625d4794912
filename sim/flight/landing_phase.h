#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>

#include "planning/descent_trajectory.h"
#include "planning/trajectory.h"
#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/flight_result.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// The phases of a land mission, a small state machine of its own:
//   kApproach    flying the planned reference to the approach point, then holding there
//   kDescending  the final descent over the pad: the pad and the ground leave clearance
//   kTouchedDown the first contact with the pad or the ground: motors off, the flight goes on
//                kAfterTouchdown_s to show the vehicle rests, then ends
// Other missions stay in kNone. The descent's reference is appended to the planned one.
class LandingPhase {
 public:
  enum class Phase { kNone, kApproach, kDescending, kTouchedDown };

  // The vehicle hovers kApproachHold_s at the approach point before the descent, whose
  // reference ends kDescentOvershoot_m below the touchdown height (so that the vehicle meets
  // the pad at the descent speed).
  static constexpr double kApproachHold_s = 1.0;
  static constexpr double kDescentOvershoot_m = 0.3;
  static constexpr double kAfterTouchdown_s = 1.0;

  // Throws LoadError for a land mission whose pad the world lacks.
  LandingPhase(const Scenario& scenario, const planning::Trajectory& reference);
  LandingPhase(const LandingPhase&) = delete;  // track() refers into this object
  LandingPhase& operator=(const LandingPhase&) = delete;

  Phase phase() const { return phase_; }
  bool landing() const { return phase_ != Phase::kNone; }
  bool touchedDown() const { return phase_ == Phase::kTouchedDown; }
  // What the vehicle tracks: the planned reference, then (landing) the descent.
  const planning::Trajectory& track() const;
  // Landing: the summary so far (the pad's name until touchdown).
  const std::optional<LandingSummary>& summary() const { return summary_; }

  // Before the control step at d.t_s: the descent begins (d.descent_pad: the pad and the
  // ground leave clearance), at its time in the reference or, `at_once` (a caller's
  // controller flies), now.
  void advance(const FlightModel& model, FlightData& d, bool at_once = false);
  // Whether the flight has shown long enough that the vehicle rests after touchdown.
  bool finished(double t_s) const;
  // After the physics step ending at t_next_s, when it saw contacts (d.contacts; d.x the state
  // after it): whether this is the touchdown (the pad's contact, or the ground's when off the
  // pad); if so, records it. v_before_W: the velocity before the step, the touchdown speed.
  bool touchdown(const FlightModel& model, const FlightData& d, const Eigen::Vector3d& v_before_W,
                 double t_next_s);

 private:
  const planning::Trajectory& reference_;
  const LandingPad* pad_ = nullptr;
  std::optional<planning::DescentTrajectory> descent_;
  std::optional<planning::ChainedTrajectory> chained_;
  double descent_start_s_ = std::numeric_limits<double>::infinity();
  std::optional<double> touchdown_s_;
  std::optional<LandingSummary> summary_;
  Phase phase_ = Phase::kNone;
};

}  // namespace uavsim::sim
