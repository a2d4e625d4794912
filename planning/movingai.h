#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "planning/occupancy_grid.h"

namespace uavsim::planning {

// Readers for the Moving AI 3D voxel benchmark (Brewer and Sturtevant, "Benchmarks for
// Pathfinding in 3D Voxel Space", SoCS 2018).
//   .3dmap:           `voxel X Y Z`, then one blocked voxel `x y z` per line (0-based).
//   .3dmap.3dscen:    `version 1`, the map's file name, then one problem per line:
//                     `sx sy sz gx gy gz optimal_cost heuristic_ratio`.
// Blank lines are skipped and a trailing '\r' is ignored. Malformed input throws
// MovingAiParseError; a file that cannot be read throws std::runtime_error.

// what() is "FILE:LINE: error: MESSAGE"; line 0 means the file as a whole.
class MovingAiParseError : public std::runtime_error {
 public:
  MovingAiParseError(const std::string& file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

struct MovingAiProblem {
  Eigen::Vector3i start;
  Eigen::Vector3i goal;
  double optimal_cost;     // 26-connected, steps 1 / sqrt2 / sqrt3, no corner cutting
  double heuristic_ratio;  // optimal_cost / octile distance
  int line;                // line of the problem in its file, for messages
};

struct MovingAiScenario {
  std::string map_name;  // as written in the file (e.g. "Complex.3dmap")
  std::vector<MovingAiProblem> problems;
};

// A map as an occupancy grid with origin 0 and resolution 1: cell (x, y, z) is voxel x y z.
// A voxel outside the declared size is an error.
OccupancyGrid loadMovingAiMap(const std::string& path);
OccupancyGrid parseMovingAiMap(std::string_view text, const std::string& file_name);

MovingAiScenario loadMovingAiScenario(const std::string& path);
MovingAiScenario parseMovingAiScenario(std::string_view text, const std::string& file_name);

}  // namespace uavsim::planning
