// Cost of one physics step of the quadcopter (Bullet, double precision) and of the motor model.
// Budget: a real-time factor of 2000 at 1 kHz leaves 500 ns per step for physics and control.
#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>

#include "sim/physics/motor_model.h"
#include "sim/physics/physics_world.h"
#include "sim/physics/rigid_state.h"
#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {
namespace {

constexpr double kDt = 1e-3;

RigidState at(const Eigen::Vector3d& p_W) {
  RigidState s;
  s.p_W = p_W;
  return s;
}

double hoverSpeed(const VehicleParams& params) {
  return std::sqrt(params.mass_kg * kStandardGravity_mps2 / 4.0 / params.kf_N_per_radps2);
}

// Hovering in a light wind, slightly off balance so that the state keeps changing.
void runHover(benchmark::State& state, PhysicsWorld& world, const VehicleParams& params) {
  const double w = hoverSpeed(params);
  const Eigen::Vector4d rotors(w * 1.0001, w, w * 1.0001, w);
  const Eigen::Vector3d wind_W(2.0, 0.5, 0.0);
  for (auto _ : state) {
    world.step(rotors, wind_W);
    benchmark::DoNotOptimize(world.state());
  }
}

void BM_PhysicsStepEmptyWorld(benchmark::State& state) {
  const VehicleParams params = vehiclePreset("f450");
  PhysicsWorld world(params, std::nullopt, at({0, 0, 10}), kDt);
  runHover(state, world, params);
}
BENCHMARK(BM_PhysicsStepEmptyWorld);

void BM_PhysicsStepAboveGround(benchmark::State& state) {
  const VehicleParams params = vehiclePreset("f450");
  PhysicsWorld world(params, 0.0, at({0, 0, 10}), kDt);
  runHover(state, world, params);
}
BENCHMARK(BM_PhysicsStepAboveGround);

void BM_PhysicsStepRestingOnGround(benchmark::State& state) {
  const VehicleParams params = vehiclePreset("f450");
  PhysicsWorld world(params, 0.0, at({0, 0, params.collision_radius_m}), kDt);
  for (int n = 0; n < 100; ++n) world.step(Eigen::Vector4d::Zero(), Eigen::Vector3d::Zero());
  for (auto _ : state) {
    world.step(Eigen::Vector4d::Zero(), Eigen::Vector3d::Zero());
    benchmark::DoNotOptimize(world.contacts().data());
  }
}
BENCHMARK(BM_PhysicsStepRestingOnGround);

void BM_PhysicsStepAmong50Boxes(benchmark::State& state) {
  const VehicleParams params = vehiclePreset("f450");
  PhysicsWorld world(params, 0.0, at({0, 0, 10}), kDt);
  // A 10 x 5 block of 2 m buildings on a 5 m pitch; the vehicle hovers in a street, 1.5 m from
  // the nearest walls (broad-phase overlaps, no contact).
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 5; ++j) {
      Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
      X_WO.translation() = Eigen::Vector3d(-22.5 + 5 * i, -12.5 + 5 * j, 10);
      world.addStaticBox("box_" + std::to_string(i) + "_" + std::to_string(j), "building",
                         {2, 2, 20}, X_WO);
    }
  }
  runHover(state, world, params);
}
BENCHMARK(BM_PhysicsStepAmong50Boxes);

void BM_MotorModelStep(benchmark::State& state) {
  const VehicleParams params = vehiclePreset("f450");
  MotorModel motors(params, kDt);
  motors.reset(motors.hoverSpeed_radps());
  Eigen::Vector4d cmd_N(6.0, 6.2, 6.0, 6.2);
  for (auto _ : state) {
    cmd_N = cmd_N.reverse();  // alternate spin-up and spin-down
    motors.step(cmd_N);
    benchmark::DoNotOptimize(motors.speed_radps());
    benchmark::DoNotOptimize(motors.mechanicalPower_W());
  }
}
BENCHMARK(BM_MotorModelStep);

// What the flight loop spends per physics step outside control: motors, then Bullet.
void BM_MotorsAndPhysicsStep(benchmark::State& state) {
  const VehicleParams params = vehiclePreset("f450");
  MotorModel motors(params, kDt);
  motors.reset(motors.hoverSpeed_radps());
  PhysicsWorld world(params, 0.0, at({0, 0, 10}), kDt);
  const double hover_N = params.mass_kg * kStandardGravity_mps2 / 4.0;
  const Eigen::Vector4d cmd_N(hover_N * 1.001, hover_N, hover_N * 1.001, hover_N);
  for (auto _ : state) {
    motors.step(cmd_N);
    world.step(motors.speed_radps(), Eigen::Vector3d(2.0, 0.5, 0.0));
    benchmark::DoNotOptimize(world.state());
  }
}
BENCHMARK(BM_MotorsAndPhysicsStep);

}  // namespace
}  // namespace uavsim::sim
