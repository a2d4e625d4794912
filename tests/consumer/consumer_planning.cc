// A user's program that needs only the planners (uavsim::planning, Eigen only): A* corner to
// corner of an empty 3 x 3 x 3 grid costs 2 sqrt 3 (two diagonal steps).
#include <uavsim/planning/astar.h>
#include <uavsim/planning/occupancy_grid.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace uavsim::planning;
  OccupancyGrid grid(GridGeometry(Eigen::Vector3d::Zero(), 1.0, {3, 3, 3}));
  const AStarResult r = AStar(grid).plan({0, 0, 0}, {2, 2, 2});
  std::printf("planning only: cost %.9f (2 sqrt 3 = %.9f)\n", r.cost_m, 2.0 * std::sqrt(3.0));
  return r.found() && std::abs(r.cost_m - 2.0 * std::sqrt(3.0)) < 1e-6 ? 0 : 1;
}
