#include "planning/braking_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/switched_trajectory.h"

namespace uavsim::planning {
namespace {

// A straight line flown at a constant 3 m/s along x, with a constant lateral acceleration
// (a parabola): the braking must keep both continuous at its start.
class Parabola final : public Trajectory {
 public:
  TrajectorySample sample(double t) const override {
    TrajectorySample s;
    s.p_W = {3.0 * t, 0.25 * t * t, 5.0};
    s.v_W = {3.0, 0.5 * t, 0.0};
    s.a_W = {0.0, 0.5, 0.0};
    return s;
  }
  double duration_s() const override { return 100.0; }
  double length_m() const override { return 300.0; }
};

TEST(BrakingTrajectory, StartsInThePathsStateAndEndsAtRestOnThePath) {
  const Parabola path;
  const double t0 = 2.0;
  const SpeedLimits limits{3.5, 2.0, 5.0};
  const double brake_s = BrakingTrajectory::brakeDuration_s(path, t0, limits);
  const BrakingTrajectory b(path, t0, brake_s);
  const TrajectorySample start = b.sample(0.0);
  const TrajectorySample p = path.sample(t0);
  EXPECT_LT((start.p_W - p.p_W).norm(), 1e-12);
  EXPECT_LT((start.v_W - p.v_W).norm(), 1e-12);
  EXPECT_LT((start.a_W - p.a_W).norm(), 1e-12);
  const TrajectorySample end = b.sample(brake_s);
  EXPECT_LT(end.v_W.norm(), 1e-12);
  EXPECT_LT(end.a_W.norm(), 1e-12);
  // It stops on the path, where the path is at t0 + brake / 2, and holds there.
  EXPECT_LT((end.p_W - path.sample(t0 + 0.5 * brake_s).p_W).norm(), 1e-12);
  EXPECT_LT((b.sample(brake_s + 5.0).p_W - end.p_W).norm(), 1e-12);
  EXPECT_LT((b.stop_W() - end.p_W).norm(), 1e-12);
  // Its deceleration along the way stays within the limit (plus the path's own 0.5 m/s^2).
  for (double t = 0.0; t <= brake_s; t += 0.01) {
    EXPECT_LE(b.sample(t).a_W.norm(), limits.max_accel_mps2 + 0.5 + 1e-9) << "t = " << t;
  }
}

// Along x at a constant speed.
class Line final : public Trajectory {
 public:
  explicit Line(double speed_mps) : speed_mps_(speed_mps) {}
  TrajectorySample sample(double t) const override {
    TrajectorySample s;
    s.p_W = {speed_mps_ * t, 0.0, 5.0};
    s.v_W = {speed_mps_, 0.0, 0.0};
    return s;
  }
  double duration_s() const override { return 100.0; }
  double length_m() const override { return 100.0 * speed_mps_; }

 private:
  double speed_mps_;
};

TEST(BrakingTrajectory, TheBrakeTimeIsTheShortestWithinTheAccelerationAndJerkLimits) {
  // 1.5 v / a_max when the acceleration limit binds, sqrt(6 v / j_max) when the jerk's does.
  EXPECT_NEAR(BrakingTrajectory::brakeDuration_s(Line(3.0), 0.0, {3.5, 1.0, 50.0}), 4.5, 1e-12);
  EXPECT_NEAR(BrakingTrajectory::brakeDuration_s(Line(3.0), 0.0, {3.5, 10.0, 2.0}), 3.0, 1e-12);
  EXPECT_NEAR(BrakingTrajectory::brakeDuration_s(Line(0.0), 0.0, {3.5, 1.0, 2.0}),
              BrakingTrajectory::kMinBrake_s, 1e-12);
  // The peak deceleration is then the limit: 1.5 v / brake at the middle.
  const Line line(3.0);
  const BrakingTrajectory b(line, 0.0, 4.5);
  EXPECT_NEAR(b.sample(2.25).a_W.norm(), 1.0, 1e-12);
  EXPECT_NEAR(b.stop_W().x(), 3.0 * 2.25, 1e-12);  // half the brake time of the path's travel
}

TEST(SwitchedTrajectory, SamplesEachPieceFromItsSwitchAndDropsLaterOnes) {
  const Parabola path;
  SwitchedTrajectory t(path);
  EXPECT_LT((t.sample(1.0).p_W - path.sample(1.0).p_W).norm(), 1e-12);
  const Trajectory& brake = t.switchAt(2.0, std::make_unique<BrakingTrajectory>(path, 2.0, 1.0));
  t.switchAt(5.0, std::make_unique<BrakingTrajectory>(brake, 3.0, 1.0));
  EXPECT_EQ(t.switches(), 2);
  EXPECT_NEAR(t.duration_s(), 6.0, 1e-12);
  // A switch before the last drops it.
  t.switchAt(4.0, std::make_unique<BrakingTrajectory>(brake, 2.0, 2.0));
  EXPECT_EQ(t.switches(), 2);
  EXPECT_NEAR(t.duration_s(), 6.0, 1e-12);
  const auto [piece, local] = t.pieceAt(4.5);
  EXPECT_NEAR(local, 0.5, 1e-12);
  EXPECT_NE(piece, &brake);
}

}  // namespace
}  // namespace uavsim::planning
