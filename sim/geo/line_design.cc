#include "sim/geo/line_design.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace uavsim::sim::geo {

const std::vector<VoltageClass>& voltageClasses() {
  // Chosen, not measured (docs/osm.md keeps this table and says where each figure comes from).
  static const std::vector<VoltageClass> classes = {
      {"LV", 1000.0, 0.5, 7.0, 0.3, 400.0, 5.0, 0.006, 0.15, 0.12},
      {"MV", 45000.0, 1.2, 10.0, 0.8, 700.0, 6.0, 0.008, 0.6, 0.3},
      {"110 kV", 150000.0, 3.5, 18.0, 1.8, 1100.0, 6.0, 0.0135, 2.5, 0.8},
      {"220 kV", 300000.0, 6.0, 22.0, 2.5, 1200.0, 7.0, 0.016, 3.5, 1.0},
      {"380 kV", 1e12, 8.0, 26.0, 4.0, 1300.0, 8.0, 0.016, 4.5, 1.2},
  };
  return classes;
}

const VoltageClass& voltageClass(double voltage_V) {
  for (const VoltageClass& c : voltageClasses()) {
    if (voltage_V <= c.max_voltage_V) return c;
  }
  return voltageClasses().back();
}

namespace {

struct Layout {
  int levels = 1;
  std::vector<std::pair<int, int>> side_level;  // per cable: side (+1 left, -1 right), level
  std::vector<int> index_out;                   // per cable: 0 innermost on its level and side
};

Layout layout(int cables) {
  Layout l;
  const int left = (cables + 1) / 2, right = cables / 2;
  l.levels = std::clamp(left, 1, 3);
  for (const auto& [side, n] : {std::pair{1, left}, std::pair{-1, right}}) {
    for (int k = 0; k < n; ++k) {
      const int level = k % l.levels;  // 0 is the top level
      l.side_level.push_back({side, level});
      l.index_out.push_back(k / l.levels);
    }
  }
  return l;
}

}  // namespace

double minTowerHeight_m(const VoltageClass& c, int cables) {
  const Layout l = layout(cables);
  return c.lowest_attachment_m + (l.levels - 1) * c.phase_spacing_m + c.insulator_m +
         c.phase_spacing_m;
}

TowerDesign towerDesign(const VoltageClass& c, int cables, double height_m) {
  const Layout l = layout(cables);
  TowerDesign d;
  d.vclass = &c;
  const double natural_m = minTowerHeight_m(c, cables);
  d.height_m = height_m > 0.0 ? height_m : natural_m;
  // The lowest level's attachment: as the class says, raised with a taller tagged tower.
  const double lowest_m = c.lowest_attachment_m + (d.height_m - natural_m);
  for (int level = 0; level < l.levels; ++level) {
    const double attach_m = lowest_m + (l.levels - 1 - level) * c.phase_spacing_m;
    d.arm_heights_m.push_back(attach_m + c.insulator_m);
    d.arm_reach_m.push_back(0.0);
  }
  for (std::size_t k = 0; k < l.side_level.size(); ++k) {
    const auto [side, level] = l.side_level[k];
    // The innermost phase a phase spacing out from the body's axis, each further one a spacing on.
    const double lateral_m = side * c.phase_spacing_m * (1.0 + l.index_out[k]);
    d.phases.push_back({lateral_m, d.arm_heights_m[level] - c.insulator_m});
    d.arm_reach_m[level] = std::max(d.arm_reach_m[level], std::abs(lateral_m) + 0.5);
  }
  return d;
}

int bundleCount(const std::string& wires) {
  static const char* kNames[] = {"single", "double", "triple", "quad",
                                 "quin",   "sexta",  "hepta",  "octa"};
  for (int k = 0; k < 8; ++k) {
    if (wires == kNames[k]) return k + 1;
  }
  if (wires == "quadruple") return 4;
  return 0;
}

bool parseMetres(const std::string& text, double& out_m) {
  std::string t = text;
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
  if (t.size() > 1 && t.back() == 'm') {
    t.pop_back();
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
  }
  if (t.empty()) return false;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return false;
  out_m = v;
  return true;
}

}  // namespace uavsim::sim::geo
