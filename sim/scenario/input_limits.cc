#include "sim/scenario/input_limits.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <string>

namespace uavsim::sim {
namespace {

std::atomic<bool> g_allow_large{false};

}  // namespace

bool largeInputsAllowed() { return g_allow_large.load(std::memory_order_relaxed); }

void allowLargeInputs(bool allowed) { g_allow_large.store(allowed, std::memory_order_relaxed); }

double boundsMargin_m(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W) {
  return std::max(InputLimits::kBoundsMarginMin_m,
                  InputLimits::kBoundsMarginFraction * (max_W - min_W).maxCoeff());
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
