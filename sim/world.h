#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace uavsim::sim {

// An axis-aligned box in the world frame (ENU, metres).
struct Bounds {
  Eigen::Vector3d min_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_W = Eigen::Vector3d::Zero();

  bool contains(const Eigen::Vector3d& p_W) const {
    return (p_W.array() >= min_W.array()).all() && (p_W.array() <= max_W.array()).all();
  }
};

// A world as declared in a world file: the flyable volume and the ground.
// Static obstacles, power lines and landing pads are added by the world-geometry issue.
struct World {
  std::string name;
  std::string file;  // the file it was loaded from, for messages and reports
  Bounds bounds;
  std::optional<double> ground_height_m;  // a collidable plane; none when absent
};

}  // namespace uavsim::sim
