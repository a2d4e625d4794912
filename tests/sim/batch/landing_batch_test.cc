#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/batch/batch_runner.h"
#include "tests/sim/landing_fixture.h"

namespace uavsim::sim {
namespace {

TEST_F(Landing, ABatchOfLandingsCarriesTheLandingColumnsAndTheTouchdownPlot) {
  load(", descent_speed: 0.3", "  monte_carlo: {runs: 2}\n");
  BatchOptions o;
  o.scenario_path = (dir_.path() / "s.yaml").string();
  o.jobs = 1;
  o.out_dir = dir_.path() / "batch";
  runBatch(o);
  std::ifstream csv(o.out_dir / "runs.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  std::vector<std::string> names, cells;
  for (std::stringstream h(header); std::getline(h, names.emplace_back(), ',');) {
  }
  for (std::stringstream r(row); std::getline(r, cells.emplace_back(), ',');) {
  }
  const auto cell = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return cells.at(i);
    }
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(cell("success"), "true");
  EXPECT_NEAR(std::stod(cell("landing.touchdown_speed_mps")), 0.3, 0.04);
  const double x = std::stod(cell("landing.offset_x_m")), y = std::stod(cell("landing.offset_y_m"));
  EXPECT_NEAR(std::hypot(x, y), std::stod(cell("landing.position_error_m")), 1e-12);
  EXPECT_FALSE(cell("tracking.final_vertical_rmse_m").empty());
  std::stringstream report;
  report << std::ifstream(o.out_dir / "report.html").rdbuf();
  EXPECT_NE(report.str().find("Touchdown error from the pad centre"), std::string::npos);
}

}  // namespace
}  // namespace uavsim::sim
