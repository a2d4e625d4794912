#include "control/vehicle_config.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace uavsim::control {
namespace {

TEST(VehicleConfigTest, DefaultsAreTheF450) {
  const VehicleConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.mass_kg, 2.5);
  EXPECT_EQ(c.inertia_diag_kgm2, Eigen::Vector3d(0.0152, 0.0152, 0.0270));
  EXPECT_NEAR(c.km_over_kf_m, 0.016, 1e-15);
  EXPECT_EQ(c.max_rotor_thrust_N, 15.0);
  EXPECT_NEAR(c.hoverThrust_N(), 24.516625, 1e-12);
}

TEST(VehicleConfigTest, RejectsWhatCannotFly) {
  auto message = [](const VehicleConfig& c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  VehicleConfig c;
  c.mass_kg = 0.0;
  EXPECT_NE(message(c).find("mass_kg"), std::string::npos);
  c = VehicleConfig{};
  c.inertia_diag_kgm2.z() = -1.0;
  EXPECT_NE(message(c).find("inertia_diag_kgm2[2]"), std::string::npos);
  c = VehicleConfig{};
  c.max_rotor_thrust_N = 6.0;  // 24 N < m g = 24.5 N
  EXPECT_NE(message(c).find("cannot hover"), std::string::npos);
  c = VehicleConfig{};
  c.min_rotor_thrust_N = 20.0;
  EXPECT_FALSE(message(c).empty());
}

}  // namespace
}  // namespace uavsim::control
