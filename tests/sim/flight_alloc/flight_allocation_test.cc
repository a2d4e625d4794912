// The flight loop allocates nothing per step: a global operator new that counts (this suite is
// its own executable so that the count sees only this process's tests), a flight stepped past
// its warm-up, then many steps more with the count watched.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "control/cascade_gains.h"
#include "planning/trajectory.h"
#include "sim/flight/flight.h"

namespace {
std::atomic<long long> g_allocations{0};

void* counted(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace uavsim::sim {
namespace {

Scenario gotoScenario() {
  Scenario s;
  s.name = "allocation";
  s.world.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 100, 50)};
  s.world.ground_height_m = 0.0;
  WorldObject box;  // within clearance range of the path
  box.name = "block";
  box.object_class = ObjectClass::kBuilding;
  box.shape = BoxShape{{4, 4, 20}};
  box.X_WO = Eigen::Isometry3d(Eigen::Translation3d(30, 16, 10));
  s.world.objects.push_back(box);
  s.mission.start_W = {10, 10, 10};
  s.mission.goal_W = {50, 10, 12};
  s.controller.gains = control::cascadePreset();
  s.sim.max_time_s = 60.0;
  return s;
}

long long allocationsOver(Flight& flight, int steps) {
  const long long before = g_allocations.load();
  for (int i = 0; i < steps && flight.step(); ++i) {
  }
  return g_allocations.load() - before;
}

void expectNoAllocationPerStep(const Scenario& s) {
  const planning::PolylineTrajectory reference({s.mission.start_W, s.mission.goal_W},
                                               {3.0, 2.0, 10.0}, 0.0);
  Flight flight(s, reference, PlanningSummary{});
  allocationsOver(flight, 2000);  // take-off: first clearance queries, first log rows
  // 10 s of flight: cruising past the block, 1000 clearance queries, 1000 log rows.
  const long long during = allocationsOver(flight, 10000);
  EXPECT_FALSE(flight.ended());
  EXPECT_EQ(during, 0);
}

TEST(FlightAllocation, NoAllocationPerStepWithTheTruth) {
  expectNoAllocationPerStep(gotoScenario());
}

// (The EKF still allocates: its delayed-GPS history is a std::deque, a block every few dozen
// steps.)
TEST(FlightAllocation, NoAllocationPerStepInTurbulenceWithNoisySensors) {
  Scenario s = gotoScenario();
  s.disturbances.sensors.gps = {0.02, 10.0, 0.05, 0.0};
  s.disturbances.sensors.imu = {500.0, 0.003, 0.05, 0.0, 0.0};
  s.disturbances.wind.mean_mps = {2, 0, 0};
  s.disturbances.wind.turbulence = Turbulence::kLight;
  expectNoAllocationPerStep(s);
}

}  // namespace
}  // namespace uavsim::sim
