#include "sim/scenario/inspection_targets.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavsim::sim {
namespace {

WorldObject boxObject(const std::string& name, ObjectClass c, const Eigen::Vector3d& centre_W,
                      const Eigen::Vector3d& size_m) {
  WorldObject o;
  o.name = name;
  o.object_class = c;
  o.shape = BoxShape{size_m};
  o.X_WO.translation() = centre_W;
  return o;
}

PowerLine straightLine(const std::string& name, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) {
  PowerLine line;
  line.name = name;
  line.from_W = a;
  line.to_W = b;
  line.conductor_points_W = {{a, 0.5 * (a + b), b}};
  return line;
}

TEST(InspectionTargets, TowersLinesAndSpansByDefaultOrExactlyTheMarkedObjects) {
  World w;
  w.objects.push_back(boxObject("tower", ObjectClass::kTower, {0, 0, 5}, {1, 1, 10}));
  w.objects.push_back(boxObject("house", ObjectClass::kBuilding, {9, 0, 2}, {4, 4, 4}));
  w.objects.push_back(boxObject("pole", ObjectClass::kLine, {-9, 0, 2}, {0.2, 0.2, 4}));
  w.power_lines.push_back(straightLine("span", {0, 0, 10}, {40, 0, 10}));
  InspectionTargetSet set = inspectionTargets(w);
  EXPECT_EQ(set.objects, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(set.power_lines, (std::vector<std::size_t>{0}));
  w.objects[2].inspect = false;  // out of the default set
  EXPECT_EQ(inspectionTargets(w).objects, (std::vector<std::size_t>{0}));
  w.objects[1].inspect = true;  // once one is marked, exactly the marked ones
  set = inspectionTargets(w);
  EXPECT_EQ(set.objects, (std::vector<std::size_t>{1}));
  EXPECT_TRUE(set.power_lines.empty());
}

TEST(InspectionTargets, ABoxIsSampledUniformlyByAreaOnItsSurface) {
  World w;
  const Eigen::Vector3d size(2.0, 4.0, 8.0), centre(3.0, -1.0, 6.0);
  w.objects.push_back(boxObject("tower", ObjectClass::kTower, centre, size));
  const double area = 2.0 * (2 * 4 + 4 * 8 + 2 * 8);  // 112 m^2
  const InspectionSamples s = sampleInspectionTargets(w, 7);
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_EQ(s.samples.size(), static_cast<std::size_t>(std::ceil(area * kInspectionSamplesPerM2)));
  EXPECT_DOUBLE_EQ(inspectionSampleEstimate(w), static_cast<double>(s.samples.size()));
  EXPECT_EQ(s.targets[0].count, s.samples.size());
  EXPECT_EQ(s.targets[0].class_name, "tower");
  // Each sample on a face, its normal that face's outward axis; faces hit in proportion to area.
  double on_x = 0, on_y = 0, on_z = 0;
  for (const InspectionSample& sample : s.samples) {
    const Eigen::Vector3d q = (sample.point.p_W - centre).cwiseQuotient(0.5 * size);
    Eigen::Index axis = 0;
    q.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(std::abs(q(axis)), 1.0, 1e-12);
    EXPECT_LE(q.cwiseAbs().maxCoeff(), 1.0 + 1e-12);
    EXPECT_NEAR(sample.point.dir_W(axis), q(axis) > 0 ? 1.0 : -1.0, 1e-12);
    (axis == 0 ? on_x : axis == 1 ? on_y : on_z) += 1.0;
  }
  const double n = static_cast<double>(s.samples.size());
  // Binomial: each share within 4 standard deviations of its area's.
  const auto within = [&](double count, double face_area) {
    const double p = face_area / area;
    EXPECT_NEAR(count / n, p, 4.0 * std::sqrt(p * (1 - p) / n)) << face_area;
  };
  within(on_x, 2 * 4 * 8);
  within(on_y, 2 * 2 * 8);
  within(on_z, 2 * 2 * 4);
  // The same seed, the same samples.
  const InspectionSamples again = sampleInspectionTargets(w, 7);
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    ASSERT_EQ(again.samples[i].point.p_W, s.samples[i].point.p_W);
  }
}

TEST(InspectionTargets, ConductorsAreSampledAlongTheirLengthAtTheSpacing) {
  World w;
  w.power_lines.push_back(straightLine("span", {0, 0, 10}, {40, 0, 10}));
  w.power_lines[0].radius_m = 0.02;
  const InspectionSamples s = sampleInspectionTargets(w, 1);
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_EQ(s.targets[0].class_name, "line");
  ASSERT_EQ(s.samples.size(), static_cast<std::size_t>(40.0 / kConductorSampleSpacing_m));
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    const SurfacePoint& p = s.samples[i].point;
    EXPECT_NEAR(p.p_W.x(), (i + 0.5) * kConductorSampleSpacing_m, 1e-9);
    EXPECT_NEAR(p.p_W.z(), 10.0, 1e-12);
    EXPECT_NEAR(p.dir_W.x(), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(p.wire_radius_m, 0.02);
  }
  EXPECT_GE(inspectionSampleEstimate(w), static_cast<double>(s.samples.size()));
}

TEST(InspectionTargets, AFaceRestingOnTheGroundHasNoSamples) {
  World w;
  w.ground_height_m = 0.0;
  w.objects.push_back(boxObject("tower", ObjectClass::kTower, {0, 0, 1}, {2, 2, 2}));
  const InspectionSamples s = sampleInspectionTargets(w, 3);
  ASSERT_FALSE(s.samples.empty());
  for (const InspectionSample& sample : s.samples) EXPECT_GT(sample.point.p_W.z(), 1e-3);
  // Five of the six equal faces remain: about 5/6 of the draws.
  const double drawn = std::ceil(24.0 * kInspectionSamplesPerM2);
  EXPECT_NEAR(s.samples.size() / drawn, 5.0 / 6.0, 4.0 * std::sqrt(5.0 / 36.0 / drawn));
}

}  // namespace
}  // namespace uavsim::sim
