#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace uavsim::sim {

// The inspection block of summary.json (a vehicle with a camera; docs/inspection.md).
struct TargetCoverage {
  std::string name;
  std::string class_name;
  std::size_t samples = 0;
  double coverage = 0.0;  // the fraction of its samples seen
  // Of the best GSD of its seen samples; none when none was seen.
  std::optional<double> gsd_mm_p50, gsd_mm_p95;
  int frames = 0;  // frames that saw at least one of its samples
};

struct InspectionSummary {
  double coverage = 0.0;  // the fraction of all targets' samples seen
  std::size_t samples = 0;
  int frames = 0;
  // Frames in which a sample would have been seen but for its motion blur.
  int blurred_frames = 0;
  std::vector<TargetCoverage> per_target;
};

// One row of coverage.csv: a sample and its best frame.
struct CoverageRow {
  std::size_t target = 0;  // into InspectionSummary::per_target
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  bool seen = false;
  double best_gsd_mm = 0.0;  // of its best frame; 0 when not seen
  double time_s = 0.0;       // of its best frame
};

}  // namespace uavsim::sim
