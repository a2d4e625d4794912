// A user's program: plans with A* on a grid with a wall (uavsim::planning) and flies a hover
// (uavsim::sim). Exits 1 when either result is wrong.
#include <uavsim/planning/astar.h>
#include <uavsim/planning/occupancy_grid.h>
#include <uavsim/planning/trajectory.h>
#include <uavsim/sim/flight/flight.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace uavsim;
  // One layer of 10 x 10 cells; a wall at x = 5 with a gap at y = 9. With no corner cutting
  // the gap is entered and left straight: (0,0) -> (4,9) -> (6,9) -> (9,0) costs
  // (5 + 4 sqrt 2) + 2 + (6 + 3 sqrt 2) = 13 + 7 sqrt 2 cells.
  planning::OccupancyGrid grid(planning::GridGeometry(Eigen::Vector3d::Zero(), 1.0, {10, 10, 1}));
  for (int y = 0; y < 9; ++y) grid.setOccupied({5, y, 0});
  planning::AStar astar(grid);
  const planning::AStarResult path = astar.plan({0, 0, 0}, {9, 0, 0});
  const double optimum = 13.0 + 7.0 * std::sqrt(2.0);
  std::printf("astar: %s, cost %.9f (optimum %.9f)\n", path.found() ? "found" : "none", path.cost_m,
              optimum);
  if (!path.found() || std::abs(path.cost_m - optimum) > 1e-6) return 1;

  // A hover at 5 m in an empty world: the vehicle holds its start.
  sim::Scenario s;
  s.name = "consumer_hover";
  s.world.name = "empty";
  s.world.bounds.min_W = Eigen::Vector3d(-50, -50, 0);
  s.world.bounds.max_W = Eigen::Vector3d(50, 50, 50);
  s.mission.start_W = s.mission.goal_W = Eigen::Vector3d(0, 0, 5);
  s.sim.max_time_s = 5.0;
  const planning::PolylineTrajectory hold({s.mission.start_W}, {}, 0.0);
  const sim::FlightResult r = sim::flyReference(s, hold, {});
  std::printf("hover: %s, max tracking error %.6f m\n", r.success ? "success" : "failure",
              r.tracking_max_m);
  return r.success && r.tracking_max_m < 0.01 ? 0 : 1;
}
