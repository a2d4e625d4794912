#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "apps/python/stepped_flight.h"
#include "sim/scenario/scenario.h"

namespace uavsim::python {

// The tasks of the gymnasium environments (docs/python.md, "Reinforcement learning"): what an
// episode observes, how it is rewarded. No Python in here (the vector environment steps
// episodes on threads without the GIL).
enum class GymTask {
  kGoto,     // track the planned reference to the goal (goto missions)
  kHover,    // hold the goal against the wind
  kLanding,  // touch down on the mission's pad (land missions)
  kAvoid,    // reach the goal past obstacles, seen by the range sensor
};
enum class GymAction {
  kPosition,     // a setpoint offset from the estimated position and yaw, for the cascade
  kRates,        // collective thrust and body rates, for the cascade's rate loop and mixer
  kRotorThrusts  // each rotor's thrust, straight to the motors
};

// What an action a in [-1, 1]^4 commands: component i is low[i] + (a[i] + 1) / 2 (high[i] -
// low[i]); values outside [-1, 1] are clipped.
struct ActionScale {
  GymAction mode = GymAction::kPosition;
  std::array<std::string, 4> names;  // with the physical unit
  Eigen::Vector4d low = Eigen::Vector4d::Zero();
  Eigen::Vector4d high = Eigen::Vector4d::Zero();
};
// position_step_m: the largest setpoint offset per axis (kPosition).
ActionScale actionScale(GymAction mode, const sim::Scenario& scenario, double position_step_m);

// The observation: each raw value (names[i], in its physical unit) divided by scale[i], then
// clipped to [low[i], high[i]]; a non-finite value (a diverged state) reads 0.
struct ObservationLayout {
  std::vector<std::string> names;
  std::vector<double> scale;
  std::vector<double> low;
  std::vector<double> high;
  std::size_t size() const { return names.size(); }
};
// Throws std::invalid_argument when the scenario's mission does not suit the task (naming it).
ObservationLayout observationLayout(GymTask task, const sim::Scenario& scenario);

// One flight as an episode of a task: a normalised action per control period, an observation
// and a reward after it. Reward per step (dt the control period, e the task's error):
//   goto, hover, landing: dt * max(-1, 1 - |e| / d) (e: reference, goal, touchdown point;
//                         d: 1, 1, 5 m)
//   avoid: the step's progress towards the goal (m) - dt * max(0, 1 - clearance / 1 m)
// plus, at the end of the flight, +10 on success and -10 on a failure other than timeout.
// On cache lines of its own (alignas): the vector environment's threads each write theirs at
// every step.
class alignas(64) GymEpisode {
 public:
  struct Options {
    GymTask task = GymTask::kGoto;
    GymAction action = GymAction::kPosition;
    bool estimate = false;  // observe the estimator's state instead of the truth
    double position_step_m = 2.0;
    int action_repeat = 1;  // control periods a step holds its action for (rewards summed)
  };
  // `base` fixes the observation's layout (throws as observationLayout()).
  GymEpisode(const Options& options, const sim::Scenario& base);

  // A new episode on `scenario`: planned and built at t = 0 (throws NoPathError, LoadError,
  // std::invalid_argument when its mission does not suit the task or its range sensor has
  // another beam count than the layout's).
  void reset(sim::Scenario scenario, std::shared_ptr<const sim::WorldModel> world = nullptr);
  // action_repeat control periods of action a (4 values); throws std::invalid_argument for a
  // non-finite one and std::logic_error before reset() or after the end.
  void step(const float* a);
  // The observation after reset() or step(): layout().size() values.
  void observe(float* out) const;

  bool started() const { return flight_ != nullptr; }
  bool ended() const { return flight_ && flight_->ended(); }
  double reward() const { return reward_; }  // of the last step; 0 after reset()
  bool terminated() const;                   // ended by success or a failure other than timeout
  bool truncated() const;                    // ended at sim.max_time
  // The flight's failure name once ended with one, else null.
  const char* failure() const;
  bool success() const;

  const ObservationLayout& layout() const { return layout_; }
  const ActionScale& scale() const { return scale_; }
  const Options& options() const { return options_; }
  SteppedFlight& flight() { return *flight_; }
  const SteppedFlight& flight() const { return *flight_; }

 private:
  // The point the task's error is measured to (reference, goal, touchdown point).
  Eigen::Vector3d target_W() const;

  Options options_;
  ObservationLayout layout_;
  std::size_t beams_ = 0;  // range beams in the layout (avoid)
  ActionScale scale_;
  std::unique_ptr<SteppedFlight> flight_;
  Eigen::Vector3d goal_W_ = Eigen::Vector3d::Zero();  // goal, or touchdown point (landing)
  double ground_m_ = 0.0;
  Eigen::Vector4d last_action_ = Eigen::Vector4d::Zero();
  double reward_ = 0.0;
};

}  // namespace uavsim::python
