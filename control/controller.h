#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "control/cascade_controller.h"
#include "control/cascade_gains.h"
#include "control/controller_presets.h"
#include "control/indi_controller.h"
#include "control/linear_mpc.h"
#include "control/reference_point.h"
#include "control/vehicle_config.h"
#include "control/vehicle_state.h"

namespace uavsim::control {

// An optimising controller's record of its last update (the MPC's QP).
struct SolverStatistics {
  bool solved_last = false;    // whether the last update ran the solver
  double last_solve_us = 0.0;  // its wall time
  std::size_t fallbacks = 0;   // solves that fell back so far
};

// The one calling shape of the flight's controllers (the cascade, the MPC over its inner loops,
// INDI): what the simulator's control stage steps at control_hz. A controller holds its own
// state (integrals, filters, the held solution); one per flight.
class Controller {
 public:
  virtual ~Controller() = default;

  // How many reference points update() reads: preview[k] is the reference at
  // t + k previewStep_s(), k = 0..previewPoints() - 1 (1: the reference at t alone).
  virtual std::size_t previewPoints() const { return 1; }
  virtual double previewStep_s() const { return 0.0; }

  // One control step towards preview[0]; a non-finite input gives ControlOutput::input_fault.
  virtual ControlOutput update(const VehicleState& estimate,
                               const std::vector<ReferencePoint>& preview, double dt_s) = 0;
  // The same through the rate loop and mixer alone, for a caller's collective thrust (N) and
  // body rates (rad/s): the cascade's rate loop, whichever controller flies the positions.
  virtual ControlOutput updateRates(const VehicleState& estimate, double collective_N,
                                    const Eigen::Vector3d& omega_B_radps, double dt_s) = 0;
  // A landing's final descent has begun (true) or not: the position loop's schedule.
  virtual void setFinalDescent(bool final_descent) = 0;

  // An optimising controller's solver record; none for the others.
  virtual std::optional<SolverStatistics> solverStatistics() const { return std::nullopt; }
};

// The controller of `type`: the cascade reads `gains`; the MPC `mpc` and the gains of the
// cascade's inner loops; INDI `indi` and `gains`. Throws std::invalid_argument for invalid
// parameters, gains or vehicle.
std::unique_ptr<Controller> makeController(ControllerType type, const CascadeGains& gains,
                                           const MpcParams& mpc, const IndiParams& indi,
                                           const VehicleConfig& vehicle);

}  // namespace uavsim::control
