#include "control/controller.h"

#include <utility>

#include "control/mpc_controller.h"

namespace uavsim::control {
namespace {

class Cascade final : public Controller {
 public:
  Cascade(const CascadeGains& gains, const VehicleConfig& vehicle) : cascade_(gains, vehicle) {}

  ControlOutput update(const VehicleState& estimate, const std::vector<ReferencePoint>& preview,
                       double dt_s) override {
    return cascade_.update(estimate, preview.front(), dt_s);
  }
  ControlOutput updateRates(const VehicleState& estimate, double collective_N,
                            const Eigen::Vector3d& omega_B_radps, double dt_s) override {
    return cascade_.updateRates(estimate, collective_N, omega_B_radps, dt_s);
  }
  void setFinalDescent(bool final_descent) override { cascade_.setFinalDescent(final_descent); }

 private:
  CascadeController cascade_;
};

// The MPC and INDI fly the positions; a cascade of the same gains takes a caller's rates.
class Mpc final : public Controller {
 public:
  Mpc(const MpcParams& params, const CascadeGains& gains, const VehicleConfig& vehicle)
      : rates_(gains, vehicle), mpc_(params, gains, vehicle) {}

  std::size_t previewPoints() const override {
    return static_cast<std::size_t>(mpc_.qp().horizon()) + 1;
  }
  double previewStep_s() const override { return mpc_.qp().params().step_s; }
  ControlOutput update(const VehicleState& estimate, const std::vector<ReferencePoint>& preview,
                       double dt_s) override {
    return mpc_.update(estimate, preview, dt_s);
  }
  ControlOutput updateRates(const VehicleState& estimate, double collective_N,
                            const Eigen::Vector3d& omega_B_radps, double dt_s) override {
    return rates_.updateRates(estimate, collective_N, omega_B_radps, dt_s);
  }
  // The MPC has no final-descent schedule of its own.
  void setFinalDescent(bool final_descent) override { rates_.setFinalDescent(final_descent); }
  std::optional<SolverStatistics> solverStatistics() const override {
    return SolverStatistics{mpc_.solvedLastUpdate(), mpc_.lastSolve_us(), mpc_.fallbacks()};
  }

 private:
  CascadeController rates_;
  MpcController mpc_;
};

class Indi final : public Controller {
 public:
  Indi(const IndiParams& params, const CascadeGains& gains, const VehicleConfig& vehicle)
      : rates_(gains, vehicle), indi_(gains, params, vehicle) {}

  ControlOutput update(const VehicleState& estimate, const std::vector<ReferencePoint>& preview,
                       double dt_s) override {
    return indi_.update(estimate, preview.front(), dt_s);
  }
  ControlOutput updateRates(const VehicleState& estimate, double collective_N,
                            const Eigen::Vector3d& omega_B_radps, double dt_s) override {
    return rates_.updateRates(estimate, collective_N, omega_B_radps, dt_s);
  }
  void setFinalDescent(bool final_descent) override {
    rates_.setFinalDescent(final_descent);
    indi_.setFinalDescent(final_descent);
  }

 private:
  CascadeController rates_;
  IndiController indi_;
};

}  // namespace

std::unique_ptr<Controller> makeController(ControllerType type, const CascadeGains& gains,
                                           const MpcParams& mpc, const IndiParams& indi,
                                           const VehicleConfig& vehicle) {
  switch (type) {
    case ControllerType::kCascade:
      return std::make_unique<Cascade>(gains, vehicle);
    case ControllerType::kMpc:
      return std::make_unique<Mpc>(mpc, gains, vehicle);
    case ControllerType::kIndi:
      return std::make_unique<Indi>(indi, gains, vehicle);
  }
  throw std::invalid_argument("makeController: unknown controller type");
}

}  // namespace uavsim::control
