#include "control/pid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/require.h"

namespace uavsim::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

PidGains only(double kp, double ki, double kd) {
  PidGains g;
  g.kp = kp;
  g.ki = ki;
  g.kd = kd;
  g.derivative_cutoff_hz = kInf;
  return g;
}

TEST(PidTest, ProportionalAloneIsGainTimesError) {
  Pid pid(only(2.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(pid.update(3.0, 1.0, 0.01), 4.0);
  EXPECT_DOUBLE_EQ(pid.update(-1.0, 0.5, 0.01), -3.0);
  EXPECT_DOUBLE_EQ(pid.proportionalTerm(), -3.0);
}

TEST(PidTest, IntegralAloneAccumulatesGainTimesErrorTimesDt) {
  Pid pid(only(0.0, 0.5, 0.0));
  // Rectangle rule including the present error: I_k = sum ki e dt = 0.5 * 2 * 0.1 * k.
  EXPECT_NEAR(pid.update(2.0, 0.0, 0.1), 0.1, 1e-15);
  EXPECT_NEAR(pid.update(2.0, 0.0, 0.1), 0.2, 1e-15);
  EXPECT_NEAR(pid.update(2.0, 0.0, 0.1), 0.3, 1e-15);
  // A negative error of half the size takes off half as much per step.
  EXPECT_NEAR(pid.update(-1.0, 0.0, 0.1), 0.25, 1e-15);
}

TEST(PidTest, DerivativeAloneIsMinusGainTimesMeasurementSlope) {
  Pid pid(only(0.0, 0.0, 0.5));
  EXPECT_DOUBLE_EQ(pid.update(0.0, 0.0, 0.1), 0.0);  // no previous measurement yet
  // Unfiltered backward difference: slope (0.2 - 0) / 0.1 = 2, D = -0.5 * 2.
  EXPECT_NEAR(pid.update(0.0, 0.2, 0.1), -1.0, 1e-12);
  EXPECT_NEAR(pid.update(0.0, 0.2, 0.1), 0.0, 1e-12);
}

TEST(PidTest, SetpointStepDoesNotKickTheDerivative) {
  PidGains g = only(0.0, 0.0, 1.0);
  g.derivative_cutoff_hz = 20.0;
  Pid pid(g);
  pid.update(0.0, 1.0, 0.01);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(pid.update(10.0, 1.0, 0.01), 0.0);  // setpoint jumped, measurement did not
  }
}

TEST(PidTest, DerivativeFilterMatchesItsDiscreteClosedForm) {
  // Ramp y_k = c k dt. Backward-Euler filter: d_k = d_{k-1} + alpha (c - d_{k-1}) from
  // d_0 = 0, so D_k = -kd c (1 - (1 - alpha)^k), alpha = dt / (tau + dt).
  const double fc = 5.0, dt = 0.01, c = 3.0, kd = 0.7;
  PidGains g = only(0.0, 0.0, kd);
  g.derivative_cutoff_hz = fc;
  Pid pid(g);
  const double tau = 1.0 / (2.0 * std::numbers::pi * fc);
  const double alpha = dt / (tau + dt);
  EXPECT_NEAR(alpha, 0.2390572, 1e-7);  // hand value: 0.01 / (0.0318310 + 0.01)
  EXPECT_EQ(pid.update(0.0, 0.0, dt), 0.0);
  for (int k = 1; k <= 40; ++k) {
    const double expected = -kd * c * (1.0 - std::pow(1.0 - alpha, k));
    EXPECT_NEAR(pid.update(0.0, c * k * dt, dt), expected, 1e-12) << "step " << k;
  }
}

TEST(PidTest, DerivativeCutoffIsTheContinuousTimeConstant) {
  // With a small dt the filter is s / (tau s + 1): a ramp's derivative reaches
  // 1 - 1/e of its slope after tau = 1 / (2 pi fc).
  const double fc = 10.0, dt = 1e-5;
  PidGains g = only(0.0, 0.0, 1.0);
  g.derivative_cutoff_hz = fc;
  Pid pid(g);
  const double tau = 1.0 / (2.0 * std::numbers::pi * fc);
  const int steps = static_cast<int>(std::lround(tau / dt));
  double d = 0.0;
  for (int k = 0; k <= steps; ++k) d = pid.update(0.0, k * dt, dt);
  EXPECT_NEAR(-d, 1.0 - std::exp(-1.0), 1e-3);
}

TEST(PidTest, DerivativeFromMeasuredRateIsNotDifferentiated) {
  Pid pid(only(0.0, 0.0, 0.5));
  // D = kd (setpoint_rate - measured_rate), whatever the measurements did.
  EXPECT_DOUBLE_EQ(pid.updateWithRate(0.0, 0.0, 1.0, 3.0, 0.01), -1.0);
  EXPECT_DOUBLE_EQ(pid.updateWithRate(0.0, 100.0, 1.0, 3.0, 0.01), -1.0);
  EXPECT_DOUBLE_EQ(pid.derivativeTerm(), -1.0);
}

TEST(PidTest, OutputIsClampedToTheLimit) {
  PidGains g = only(10.0, 0.0, 0.0);
  g.output_limit = 2.0;
  Pid pid(g);
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, 0.01), 2.0);
  EXPECT_TRUE(pid.saturated());
  EXPECT_DOUBLE_EQ(pid.update(-1.0, 0.0, 0.01), -2.0);
  EXPECT_TRUE(pid.saturated());
  EXPECT_DOUBLE_EQ(pid.update(0.1, 0.0, 0.01), 1.0);
  EXPECT_FALSE(pid.saturated());
}

TEST(PidTest, IntegralTermIsClampedToItsLimit) {
  PidGains g = only(0.0, 1.0, 0.0);
  g.integral_limit = 0.5;
  Pid pid(g);
  for (int k = 0; k < 100; ++k) pid.update(1.0, 0.0, 0.1);  // unclamped: 10
  EXPECT_DOUBLE_EQ(pid.integralTerm(), 0.5);
  // And it comes back down at once, without first unwinding 9.5.
  pid.update(-1.0, 0.0, 0.1);
  EXPECT_NEAR(pid.integralTerm(), 0.4, 1e-15);
}

TEST(PidTest, NoIntegrationFurtherIntoSaturation) {
  PidGains g = only(1.0, 1.0, 0.0);
  g.output_limit = 1.0;
  Pid pid(g);
  // P = 2 alone saturates the output: the error must not wind the integral up.
  for (int k = 0; k < 50; ++k) EXPECT_DOUBLE_EQ(pid.update(2.0, 0.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(pid.integralTerm(), 0.0);
  // So when the error reverses the output follows at once: -0.5 + ki * -0.5 * 0.1.
  EXPECT_NEAR(pid.update(-0.5, 0.0, 0.1), -0.55, 1e-15);
}

TEST(PidTest, IntegrationOutOfSaturationContinues) {
  PidGains g = only(1.0, 1.0, 1.0);
  g.output_limit = 1.0;
  Pid pid(g);
  // D = 10 holds the output at +1 while the error (-0.5) integrates the other way.
  EXPECT_DOUBLE_EQ(pid.updateWithRate(0.0, 0.5, 10.0, 0.0, 0.1), 1.0);
  EXPECT_NEAR(pid.integralTerm(), -0.05, 1e-15);
}

TEST(PidTest, ResetForgetsIntegralAndDerivativeHistory) {
  PidGains g = only(1.0, 1.0, 1.0);
  Pid pid(g);
  pid.update(1.0, 0.0, 0.1);
  pid.update(1.0, 0.5, 0.1);
  ASSERT_NE(pid.integralTerm(), 0.0);
  pid.reset();
  EXPECT_EQ(pid.integralTerm(), 0.0);
  // The first update after reset has no previous measurement (no derivative kick from
  // the 0.5 -> 3 jump) and a fresh integral: P + ki e dt = 1 + 0.1.
  EXPECT_NEAR(pid.update(4.0, 3.0, 0.1), 1.1, 1e-15);
  EXPECT_EQ(pid.derivativeTerm(), 0.0);
}

TEST(PidTest, RejectsInvalidGainsAndTimeSteps) {
  PidGains g;
  g.kp = -1.0;
  EXPECT_THROW(Pid{g}, std::invalid_argument);
  g = PidGains{};
  g.output_limit = std::nan("");
  EXPECT_THROW(Pid{g}, std::invalid_argument);
  Pid pid(PidGains{});
  EXPECT_THROW(pid.update(0.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(pid.updateWithRate(0.0, 0.0, 0.0, 0.0, -0.1), std::invalid_argument);
  try {
    Pid{PidGains{.kp = 0, .ki = -2}};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ki"), std::string::npos) << e.what();
  }
}

TEST(PidTest, ACutOffOfZeroOrLessIsRefusedByName) {
  // Infinity is no filter (every test above flies it); zero, a negative cut-off and NaN are
  // refused as the cascade's loops refuse them, so the loader can relocate either.
  PidGains g;
  for (const double cutoff_hz : {0.0, -5.0, std::nan("")}) {
    g.derivative_cutoff_hz = cutoff_hz;
    try {
      Pid{g};
      FAIL() << "a cut-off of " << cutoff_hz << " Hz passed";
    } catch (const InvalidValue& e) {
      EXPECT_EQ(e.owner(), "PID");
      EXPECT_EQ(e.name(), "derivative_cutoff_hz");
      EXPECT_EQ(e.expected(), "a number > 0 Hz");
    }
  }
}

}  // namespace
}  // namespace uavsim::control
