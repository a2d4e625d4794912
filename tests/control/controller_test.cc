// control::Controller and the table of presets: each preset builds the controller of its type,
// which flies exactly what that controller's own class flies, and hovers on the vehicle's weight.
#include "control/controller.h"

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/disturbance_observer_options.h"
#include "control/gravity.h"
#include "control/indi_options.h"
#include "control/mpc_controller.h"
#include "control/mpc_options.h"
#include "tests/control/quadrotor_model.h"
#include "tests/refusal_cases.h"

namespace uavsim::control {
namespace controller_test {

using test::QuadParams;

constexpr double kDt = 0.002;

// A state near the reference at 10 m, a little off and moving, measuring its specific force.
VehicleState stateAt(int k) {
  VehicleState s;
  s.p_W = Eigen::Vector3d(0.01 * k, -0.02 * k, 10.0 + 0.005 * k);
  s.v_W = Eigen::Vector3d(0.1, 0.0, -0.05);
  s.omega_B = Eigen::Vector3d(0.01, -0.02, 0.005);
  s.f_B = Eigen::Vector3d(0.0, 0.0, kStandardGravity_mps2);
  return s;
}

ReferencePoint hoverAt10m() {
  ReferencePoint r;
  r.p_W = Eigen::Vector3d(0, 0, 10);
  return r;
}

TEST(ControllerPresets, OneRowPerPresetInTheOrderOfTheEnumWithDistinctNames) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < std::size(kControllerPresets); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kControllerPresets[i].preset), i);
    EXPECT_TRUE(names.insert(std::string(kControllerPresets[i].name)).second);
    EXPECT_EQ(&controllerPreset(kControllerPresets[i].preset), &kControllerPresets[i]);
    EXPECT_EQ(kControllerPresetNames[i].first, kControllerPresets[i].name);
  }
  EXPECT_EQ(static_cast<std::size_t>(ControllerPreset::kIndi) + 1, std::size(kControllerPresets));
  // paper_pid is the cascade with the study's gains.
  const ControllerPresetInfo& paper = controllerPreset(ControllerPreset::kPaperPid);
  EXPECT_EQ(paper.type, ControllerType::kCascade);
  EXPECT_EQ(paper.gains(VehicleConfig{}).position.kp, paperPidPreset().position.kp);
}

// Each type behind the interface gives, step by step, the rotor thrusts of its own class.
TEST(Controller, EachTypeFliesWhatItsOwnClassFlies) {
  const VehicleConfig vehicle = QuadParams().controlConfig();
  const CascadeGains gains = cascadePreset(vehicle);
  const MpcParams mpc_params;
  const IndiParams indi_params;
  CascadeController cascade(gains, vehicle);
  MpcController mpc(mpc_params, gains, vehicle);
  IndiController indi(gains, indi_params, vehicle);
  const auto as_cascade =
      makeController(ControllerType::kCascade, gains, mpc_params, indi_params, vehicle);
  const auto as_mpc = makeController(ControllerType::kMpc, gains, mpc_params, indi_params, vehicle);
  const auto as_indi =
      makeController(ControllerType::kIndi, gains, mpc_params, indi_params, vehicle);
  EXPECT_EQ(as_cascade->previewPoints(), 1u);
  EXPECT_EQ(as_indi->previewPoints(), 1u);
  ASSERT_EQ(as_mpc->previewPoints(), static_cast<std::size_t>(mpc_params.horizon_steps) + 1);
  EXPECT_EQ(as_mpc->previewStep_s(), mpc_params.step_s);
  EXPECT_FALSE(as_cascade->solverStatistics());
  EXPECT_FALSE(as_indi->solverStatistics());
  const std::vector<ReferencePoint> one{hoverAt10m()};
  const std::vector<ReferencePoint> preview(as_mpc->previewPoints(), hoverAt10m());
  for (int k = 0; k < 50; ++k) {
    const VehicleState s = stateAt(k);
    EXPECT_EQ(as_cascade->update(s, one, kDt).rotor_thrust_N,
              cascade.update(s, one.front(), kDt).rotor_thrust_N);
    EXPECT_EQ(as_mpc->update(s, preview, kDt).rotor_thrust_N,
              mpc.update(s, preview, kDt).rotor_thrust_N);
    EXPECT_EQ(as_indi->update(s, one, kDt).rotor_thrust_N,
              indi.update(s, one.front(), kDt).rotor_thrust_N);
  }
  ASSERT_TRUE(as_mpc->solverStatistics());
  EXPECT_EQ(as_mpc->solverStatistics()->fallbacks, mpc.fallbacks());
  // A caller's rates go through a cascade's rate loop and mixer, for every type.
  CascadeController rates(gains, vehicle);
  const Eigen::Vector3d omega_B(0.1, 0.0, -0.1);
  const double weight_N = vehicle.hoverThrust_N();
  const Eigen::Vector4d expected =
      rates.updateRates(stateAt(0), weight_N, omega_B, kDt).rotor_thrust_N;
  for (Controller* c : {as_mpc.get(), as_indi.get()}) {
    EXPECT_EQ(c->updateRates(stateAt(0), weight_N, omega_B, kDt).rotor_thrust_N, expected);
  }
}

// At rest on the reference, every preset's controller holds the vehicle's weight.
TEST(Controller, EveryPresetHoversOnTheWeight) {
  const VehicleConfig vehicle = QuadParams().controlConfig();
  for (const ControllerPresetInfo& p : kControllerPresets) {
    SCOPED_TRACE(std::string(p.name));
    const auto c = makeController(p.type, p.gains(vehicle), MpcParams{}, IndiParams{}, vehicle);
    VehicleState s;
    s.p_W = hoverAt10m().p_W;
    s.f_B = Eigen::Vector3d(0.0, 0.0, kStandardGravity_mps2);
    const std::vector<ReferencePoint> preview(c->previewPoints(), hoverAt10m());
    const ControlOutput u = c->update(s, preview, kDt);
    EXPECT_FALSE(u.input_fault);
    EXPECT_NEAR(u.rotor_thrust_N.sum(), vehicle.hoverThrust_N(), 1e-6 * vehicle.hoverThrust_N());
  }
}

// The controllers' options check their values once, in the range each value's meaning gives.
TEST(ControllerOptions, EachValueOutOfItsRangeIsRefusedByName) {
  using uavsim::testing::validating;
  const auto indi = [](double hz) {
    return validating(IndiParams{}, [=](auto& p) { p.filter_cutoff_hz = hz; });
  };
  const MpcParams mpc;
  const DisturbanceObserverParams observer;
  const uavsim::testing::RefusalCase cases[] = {
      // A cut-off above 0.45 of the sample rate is taken as that: no upper bound.
      {indi(0.0), "filter_cutoff_hz"},
      {indi(-1.0), "filter_cutoff_hz"},
      {indi(5000.0), ""},
      // Any step is the double integrator's exact discretisation; 10,000 solves a second bound
      // the QP's cost.
      {validating(mpc, [](auto& p) { p.step_s = 0.0; }), "step_s"},
      {validating(mpc, [](auto& p) { p.step_s = 2.0; }), ""},
      {validating(mpc, [](auto& p) { p.solve_period_s = 0.5 * MpcParams::kMinSolvePeriod_s; }),
       "solve_period_s"},
      {validating(mpc, [](auto& p) { p.solve_period_s = MpcParams::kMinSolvePeriod_s; }), ""},
      {validating(observer, [](auto& p) { p.force_time_constant_s = 0.0; }),
       "force_time_constant_s"},
      {validating(observer, [](auto& p) { p.moment_time_constant_s = -1.0; }),
       "moment_time_constant_s"},
      {validating(observer, [](auto& p) { p.wind_time_constant_s = 0.0; }), "wind_time_constant_s"},
      {validating(observer, [](auto& p) { p.wind_time_constant_s = 5000.0; }), ""},
  };
  uavsim::testing::expectRefusals(cases);
}

}  // namespace controller_test
}  // namespace uavsim::control
