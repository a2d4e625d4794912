#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "sim/model/world.h"

namespace uavsim::testing {

// A U of walls taller than the world (nothing passes over or under them) open to the west,
// with the start inside it and the goal behind its closed east wall: the concave trap of the
// sampling planner tests. Walls: y in [0, 1] and [9, 10] for x in [2, 11]; x in [10, 11] for y in
// [0, 10]. Bounds [-2, 16] x [-2, 14] x [0, 2].
struct UTrap {
  static constexpr double kInflation_m = 1.0;
  Eigen::Vector3d start_W{7, 5, 1};
  Eigen::Vector3d goal_W{14, 5, 1};
  sim::World world;

  UTrap() {
    world.name = "u_trap";
    world.bounds = {Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(16, 14, 2)};
    world.objects = {wall("south", {6.5, 0.5, 1}, {9, 1, 4}),
                     wall("north", {6.5, 9.5, 1}, {9, 1, 4}),
                     wall("east", {10.5, 5, 1}, {1, 10, 4})};
  }

  // The shortest path for a sphere of radius kInflation_m, from geometry: the taut string from the
  // start out of the U's mouth, round the north arm's corners (2, 9) and (2, 10), along it, round
  // the corner (11, 10) and down to the goal (the south route is its mirror image). The sphere's
  // centre keeps kInflation_m from every wall, so the string wraps circles of that radius about
  // the convex corners, with the obstacle on its right.
  static double optimalLength_m() {
    const double r = kInflation_m;
    const Eigen::Vector2d p(7, 5), g(14, 5);
    const std::vector<Eigen::Vector2d> corners = {{2, 9}, {2, 10}, {11, 10}};
    const auto heading = [](const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); };
    // The clockwise turn from heading a to heading b, in [0, 2 pi).
    const auto turn = [](double a, double b) {
      const double t = std::fmod(a - b, 2 * std::numbers::pi);
      return t < 0 ? t + 2 * std::numbers::pi : t;
    };
    const double d0 = (corners.front() - p).norm();
    double length = std::sqrt(d0 * d0 - r * r);
    double h_in = heading(corners.front() - p) + std::asin(r / d0);  // circle on the right
    for (std::size_t i = 1; i < corners.size(); ++i) {
      const double h_out = heading(corners[i] - corners[i - 1]);  // outer tangent, equal radii
      length += (corners[i] - corners[i - 1]).norm() + r * turn(h_in, h_out);
      h_in = h_out;
    }
    const double dk = (corners.back() - g).norm();
    const double h_out = heading(corners.back() - g) - std::asin(r / dk) + std::numbers::pi;
    return length + std::sqrt(dk * dk - r * r) + r * turn(h_in, h_out);
  }

 private:
  static sim::WorldObject wall(const std::string& name, const Eigen::Vector3d& centre,
                               const Eigen::Vector3d& size) {
    return {name, sim::ObjectClass::kBuilding, sim::BoxShape{size},
            Eigen::Isometry3d(Eigen::Translation3d(centre))};
  }
};

}  // namespace uavsim::testing
