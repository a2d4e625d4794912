#include "sim/scenario/input_limits.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace uavsim::sim {
double boundsMargin_m(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W) {
  return std::max(InputLimits::kBoundsMarginMin_m,
                  InputLimits::kBoundsMarginFraction * (max_W - min_W).maxCoeff());
}

double searchBytes(double cells, bool jump_point, bool dense_grid, std::int64_t max_expansions) {
  // At most, with a budget of N expansions: jump point search reaches 8 N cells and enters N / 4
  // into the open list (planning::JumpPointSearch::plan), A* reaches a cell and its 26 neighbours
  // an expansion.
  const double budget = static_cast<double>(max_expansions);
  const double reached =
      max_expansions > 0 ? std::min(cells, (jump_point ? 8.0 : 27.0) * budget) : cells;
  const double nodes = max_expansions > 0 ? std::min(reached, budget / 4.0) : reached;
  return (dense_grid ? cells * InputLimits::kDenseGridBytesPerCell : 0.0) +
         (jump_point ? cells * InputLimits::kLazyGridBytesPerCell +
                           reached * InputLimits::kJpsBytesPerReachedCell +
                           nodes * InputLimits::kJpsBytesPerNode
                     : reached * InputLimits::kAStarBytesPerReachedCell);
}

std::string formatCount(double count) {
  char text[32];
  if (count < 1e6) {
    std::snprintf(text, sizeof text, "%.0f", count);
  } else {
    std::snprintf(text, sizeof text, "%.1e", count);
  }
  // 4.5e+08 reads better as 4.5e8.
  std::string s = text;
  const std::size_t e = s.find("e+");
  if (e != std::string::npos) {
    std::size_t digits = e + 2;
    while (digits + 1 < s.size() && s[digits] == '0') ++digits;
    s = s.substr(0, e + 1) + s.substr(digits);
  }
  return s;
}

std::string formatBytes(double bytes) {
  char text[48];
  if (bytes >= 1e9) {
    std::snprintf(text, sizeof text, "about %.3g GB", bytes / 1e9);
  } else if (bytes >= 1e6) {
    std::snprintf(text, sizeof text, "about %.3g MB", bytes / 1e6);
  } else {
    std::snprintf(text, sizeof text, "about %.3g kB", bytes / 1e3);
  }
  return text;
}

}  // namespace uavsim::sim
