#pragma once

#include <Eigen/Core>

#include "sim/scenario.h"

namespace uavsim::sim {

// Air velocity in the world frame: the mean wind plus discrete 1-cosine gusts
// (MIL-F-8785C shape: v = A (1 - cos(2 pi (t - start) / duration)) / 2 while a gust
// lasts). Turbulence and shear come with the wind issue.
class WindField {
 public:
  explicit WindField(const WindParams& params) : params_(params) {}

  Eigen::Vector3d velocity_W(double t_s, const Eigen::Vector3d& p_W) const;

 private:
  WindParams params_;
};

}  // namespace uavsim::sim
