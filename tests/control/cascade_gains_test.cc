#include "control/cascade_gains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace uavsim::control {
namespace {

TEST(CascadeGainsTest, PaperPresetHasTable2Values) {
  // Table 2 of "Obstacle Avoidance Path Control for UAV Drones in Transmission Line
  // Inspection": x, y 1.5 / 0.1 / 0.5; z 2.0 / 0.2 / 0.7; yaw 0.8 / 0.05 / 0.3.
  const CascadeGains g = paperPidPreset();
  EXPECT_EQ(g.position.kp, Eigen::Vector3d(1.5, 1.5, 2.0));
  EXPECT_EQ(g.position.ki, Eigen::Vector3d(0.1, 0.1, 0.2));
  EXPECT_EQ(g.position.kd, Eigen::Vector3d(0.5, 0.5, 0.7));
  EXPECT_EQ(g.attitude.kp[2], 0.8);
  EXPECT_EQ(g.attitude.ki[2], 0.05);
  EXPECT_EQ(g.attitude.kd[2], 0.3);
  EXPECT_GT(g.attitude.integral_limit[2], 0.0);  // else its ki would do nothing
  // Everything the table does not give comes from the cascade preset.
  const CascadeGains c = cascadePreset();
  EXPECT_EQ(g.attitude.kp.head<2>(), c.attitude.kp.head<2>());
  EXPECT_EQ(g.rate.kp, c.rate.kp);
  EXPECT_EQ(g.rate.kd, c.rate.kd);
  EXPECT_EQ(g.max_tilt_rad, c.max_tilt_rad);
}

TEST(CascadeGainsTest, PresetsByNameAndBothValid) {
  EXPECT_EQ(gainsPreset("cascade").position.kp, cascadePreset().position.kp);
  EXPECT_EQ(gainsPreset("paper_pid").position.kp, paperPidPreset().position.kp);
  EXPECT_THROW(gainsPreset("Cascade"), std::invalid_argument);
  EXPECT_NO_THROW(validate(cascadePreset()));
  EXPECT_NO_THROW(validate(paperPidPreset()));
}

TEST(CascadeGainsTest, ValidationNamesTheField) {
  CascadeGains g = cascadePreset();
  g.attitude.kp[2] = -1.0;
  try {
    validate(g);
    FAIL() << "negative gain accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("attitude.kp[2]"), std::string::npos) << e.what();
  }
  g = cascadePreset();
  g.rate.output_limit[0] = std::nan("");
  EXPECT_THROW(validate(g), std::invalid_argument);
  g = cascadePreset();
  g.max_tilt_rad = 1.6;
  EXPECT_THROW(validate(g), std::invalid_argument);
  g = cascadePreset();
  g.position.derivative_cutoff_hz = 0.0;
  EXPECT_THROW(validate(g), std::invalid_argument);
}

TEST(CascadeGainsTest, AxisGainsPicksOneAxis) {
  const CascadeGains g = cascadePreset();
  const PidGains yaw = axisGains(g.rate, 2);
  EXPECT_EQ(yaw.kp, g.rate.kp[2]);
  EXPECT_EQ(yaw.ki, g.rate.ki[2]);
  EXPECT_EQ(yaw.kd, g.rate.kd[2]);
  EXPECT_EQ(yaw.integral_limit, g.rate.integral_limit[2]);
  EXPECT_EQ(yaw.output_limit, g.rate.output_limit[2]);
  EXPECT_EQ(yaw.derivative_cutoff_hz, g.rate.derivative_cutoff_hz);
}

}  // namespace
}  // namespace uavsim::control
