// Cost of one control step. The flight loop's budget for a real-time factor of 2000 is
// 0.5 ms of wall time per simulated second: 1000 physics steps and 500 control steps,
// so a control step must cost well under 1 us.

#include <benchmark/benchmark.h>

#include <cmath>

#include "control/cascade_controller.h"
#include "control/cascade_gains.h"
#include "control/indi_controller.h"
#include "control/mixer.h"
#include "control/pid.h"

namespace uavsim::control {
namespace {

// A state that moves every call, so nothing is hoisted out of the loop.
VehicleState wobble(int k) {
  const double t = 0.002 * k;
  VehicleState s;
  s.p_W = {std::sin(t), std::cos(0.7 * t), 10.0 + 0.1 * std::sin(1.3 * t)};
  s.v_W = {std::cos(t), -0.7 * std::sin(0.7 * t), 0.13 * std::cos(1.3 * t)};
  s.q_WB = Eigen::AngleAxisd(0.1 * std::sin(3 * t), Eigen::Vector3d::UnitX()) *
           Eigen::AngleAxisd(0.1 * std::cos(2 * t), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ());
  s.omega_B = {0.3 * std::cos(3 * t), -0.2 * std::sin(2 * t), 0.5};
  s.f_B = s.q_WB.conjugate() * Eigen::Vector3d(0.2 * std::sin(t), 0.1, 9.81);
  return s;
}

// One update a call over 1024 moving states, a reference 0.5 m/s ahead.
template <typename Controller>
void updateLoop(benchmark::State& state, Controller& controller) {
  constexpr int kStates = 1024;
  VehicleState states[kStates];
  for (int k = 0; k < kStates; ++k) states[k] = wobble(k);
  ReferencePoint ref;
  ref.p_W = {1.0, 0.5, 10.0};
  ref.v_W = {0.5, 0.0, 0.0};
  ref.a_W = {0.2, 0.1, 0.0};
  ref.yaw_rad = 0.3;
  int k = 0;
  for (auto _ : state) {
    const ControlOutput out = controller.update(states[k], ref, 0.002);
    benchmark::DoNotOptimize(out.rotor_thrust_N);
    k = (k + 1) & (kStates - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CascadeControllerUpdate(benchmark::State& state) {
  CascadeController controller(cascadePreset(), VehicleConfig{});
  updateLoop(state, controller);
}
BENCHMARK(BM_CascadeControllerUpdate);

void BM_IndiControllerUpdate(benchmark::State& state) {
  IndiController controller(cascadePreset(), IndiParams{}, VehicleConfig{});
  updateLoop(state, controller);
}
BENCHMARK(BM_IndiControllerUpdate);

void BM_MixerMix(benchmark::State& state) {
  const Mixer mixer(0.225, 0.016, 0.0, 15.0);
  // Demands that sweep in and out of every saturation case.
  constexpr int kDemands = 1024;
  Eigen::Vector4d demands[kDemands];
  for (int k = 0; k < kDemands; ++k) {
    const double p = 0.05 * k;
    demands[k] = {24.5 + 20.0 * std::sin(0.3 * p), 1.5 * std::sin(p), std::cos(p),
                  0.6 * std::sin(2 * p)};
  }
  int k = 0;
  for (auto _ : state) {
    const Eigen::Vector4d& d = demands[k];
    const MixerOutput out = mixer.mix(d[0], d.tail<3>());
    benchmark::DoNotOptimize(out.rotor_thrust_N);
    k = (k + 1) & (kDemands - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MixerMix);

void BM_PidUpdate(benchmark::State& state) {
  PidGains gains;
  gains.kp = 2.0;
  gains.ki = 0.5;
  gains.kd = 0.3;
  gains.output_limit = 5.0;
  Pid pid(gains);
  constexpr int kSamples = 1024;
  double measurements[kSamples];
  for (int k = 0; k < kSamples; ++k) measurements[k] = std::sin(0.01 * k);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pid.update(1.0, measurements[k], 0.002));
    k = (k + 1) & (kSamples - 1);
  }
}
BENCHMARK(BM_PidUpdate);

}  // namespace
}  // namespace uavsim::control
