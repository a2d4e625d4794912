#include "sim/clearance/clearance_monitor.h"

#include <gtest/gtest.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "sim/scenario/mesh_loader.h"

namespace uavsim::sim {
namespace {

constexpr double kRadius = 0.35;  // the f450's collision sphere
constexpr double kTol = 1e-6;

Eigen::Isometry3d pose(const Eigen::Vector3d& p_W, const Eigen::Vector3d& rpy = {0, 0, 0}) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = p_W;
  return X;
}

WorldObject object(const std::string& name, Shape shape, const Eigen::Isometry3d& X_WO,
                   ObjectClass c = ObjectClass::kGeneric) {
  WorldObject o;
  o.name = name;
  o.object_class = c;
  o.shape = std::move(shape);
  o.X_WO = X_WO;
  return o;
}

World worldOf(std::vector<WorldObject> objects) {
  World w;
  w.name = "test";
  w.bounds = {Eigen::Vector3d::Constant(-100), Eigen::Vector3d::Constant(100)};
  w.objects = std::move(objects);
  return w;
}

// The surface of a box centred on the origin, 12 outward-facing triangles.
std::shared_ptr<const TriangleMesh> boxMesh(const Eigen::Vector3d& size_m) {
  auto m = std::make_shared<TriangleMesh>();
  const Eigen::Vector3d h = 0.5 * size_m;
  for (int i = 0; i < 8; ++i) {
    m->vertices_m.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  }
  m->triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A unit-radius icosphere, subdivided `levels` times: many triangles, convex.
std::shared_ptr<const TriangleMesh> icosphere(int levels, double radius_m) {
  auto m = std::make_shared<TriangleMesh>();
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::vector<Eigen::Vector3i> next;
    for (const Eigen::Vector3i& tri : f) {
      int mid[3];
      for (int e = 0; e < 3; ++e) {
        v.push_back(0.5 * (v[tri(e)] + v[tri((e + 1) % 3)]));
        mid[e] = static_cast<int>(v.size()) - 1;
      }
      next.push_back({tri(0), mid[0], mid[2]});
      next.push_back({tri(1), mid[1], mid[0]});
      next.push_back({tri(2), mid[2], mid[1]});
      next.push_back({mid[0], mid[1], mid[2]});
    }
    f = std::move(next);
  }
  for (Eigen::Vector3d& p : v) p = radius_m * p.normalized();
  m->vertices_m = std::move(v);
  m->triangles = std::move(f);
  return m;
}

// Closed forms, in the shape's frame. The nearest point of a box to an outside point
// is the point clamped to the box.
Eigen::Vector3d clampToBox(const Eigen::Vector3d& p_O, const Eigen::Vector3d& size_m) {
  return p_O.cwiseMax(-0.5 * size_m).cwiseMin(0.5 * size_m);
}

// Positions around a box in its frame: every combination of below / inside / above
// per axis except fully inside, so the nearest feature is a face (one axis outside),
// an edge (two) or a corner (three).
std::vector<Eigen::Vector3d> aroundBox(const Eigen::Vector3d& size_m) {
  const Eigen::Vector3d h = 0.5 * size_m;
  std::vector<Eigen::Vector3d> out;
  const double factors[] = {-1.0 - 0.9, -0.45, 0.3, 1.0 + 0.15, 1.0 + 2.4};
  for (double fx : factors) {
    for (double fy : factors) {
      for (double fz : factors) {
        if (std::abs(fx) < 1 && std::abs(fy) < 1 && std::abs(fz) < 1) continue;
        // Offsets outside grow with the axis size, plus a fixed 0.4 m so that corners
        // and edges are not all at the same distance.
        auto coord = [](double f, double half) {
          return std::abs(f) < 1 ? f * half : f * half + std::copysign(0.4, f);
        };
        out.emplace_back(coord(fx, h.x()), coord(fy, h.y()), coord(fz, h.z()));
      }
    }
  }
  return out;
}

TEST(ClearanceMonitor, BoxFaceEdgeAndCornerDistancesAreExact) {
  const Eigen::Vector3d size(4.0, 2.0, 6.0);
  const Eigen::Isometry3d X_WO = pose({10, -3, 5}, {0.3, -0.5, 1.1});
  ClearanceMonitor monitor(worldOf({object("depot", BoxShape{size}, X_WO)}), kRadius);
  int n = 0;
  for (const Eigen::Vector3d& p_O : aroundBox(size)) {
    const Eigen::Vector3d p_W = X_WO * p_O;
    const Eigen::Vector3d nearest_O = clampToBox(p_O, size);
    const ClearanceMonitor::Sample s = monitor.query(p_W, 0.01 * n++);
    ASSERT_TRUE(s.clearance_m);
    EXPECT_NEAR(*s.clearance_m, (p_O - nearest_O).norm() - kRadius, kTol) << p_O.transpose();
    EXPECT_EQ(s.nearest, 0);
    EXPECT_LT((s.p_nearest_W - X_WO * nearest_O).norm(), kTol) << p_O.transpose();
    EXPECT_FALSE(s.in_contact);
  }
  EXPECT_EQ(n, 5 * 5 * 5 - 2 * 2 * 2);
}

TEST(ClearanceMonitor, SphereDistanceIsExact) {
  const Eigen::Vector3d c_W(-4, 7, 12);
  ClearanceMonitor monitor(worldOf({object("rock", SphereShape{2.0}, pose(c_W))}), kRadius);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d p_W = c_W + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double centre_m = (p_W - c_W).norm();
    if (centre_m < 2.0 + kRadius + 0.01) continue;
    const ClearanceMonitor::Sample s = monitor.query(p_W, i);
    ASSERT_TRUE(s.clearance_m);
    EXPECT_NEAR(*s.clearance_m, centre_m - 2.0 - kRadius, kTol);
    EXPECT_LT((s.p_nearest_W - (c_W + 2.0 * (p_W - c_W) / centre_m)).norm(), kTol);
  }
}

TEST(ClearanceMonitor, CylinderSideCapAndRimDistancesAreExact) {
  const double R = 0.8, H = 10.0;
  const Eigen::Isometry3d X_WO = pose({3, 4, 6}, {0.4, 0.2, -0.7});
  ClearanceMonitor monitor(worldOf({object("pole", CylinderShape{R, H}, X_WO)}), kRadius);
  int checked = 0;
  for (double rho : {0.3, 0.79, 1.5, 4.0}) {
    for (double z : {-9.0, -5.4, -2.0, 0.0, 4.99, 5.2, 7.5}) {
      for (double phi : {0.0, 1.3, 2.9, 4.4}) {
        const Eigen::Vector3d p_O(rho * std::cos(phi), rho * std::sin(phi), z);
        // Radial and axial excess over the solid cylinder.
        const double dr = std::max(rho - R, 0.0), dz = std::max(std::abs(z) - 0.5 * H, 0.0);
        if (dr == 0.0 && dz == 0.0) continue;  // inside
        const double gap_m = std::hypot(dr, dz) - kRadius;
        const Eigen::Vector3d nearest_O(std::min(rho, R) * std::cos(phi),
                                        std::min(rho, R) * std::sin(phi),
                                        std::clamp(z, -0.5 * H, 0.5 * H));
        const ClearanceMonitor::Sample s = monitor.query(X_WO * p_O, checked++);
        ASSERT_TRUE(s.clearance_m);
        if (gap_m <= 0.0) {
          EXPECT_TRUE(s.in_contact);
          continue;
        }
        EXPECT_NEAR(*s.clearance_m, gap_m, kTol) << p_O.transpose();
        EXPECT_LT((s.p_nearest_W - X_WO * nearest_O).norm(), kTol) << p_O.transpose();
      }
    }
  }
  EXPECT_GT(checked, 80);
}

// Both modes: the bounded monitor descends FCL's BVH itself, the exhaustive one runs
// FCL's own sphere-mesh distance.
TEST(ClearanceMonitor, RotatedTranslatedMeshDistancesAreExact) {
  // A box given as a triangle mesh: the closed form is the box's.
  const Eigen::Vector3d size(3.0, 5.0, 1.5);
  const Eigen::Isometry3d X_WO = pose({-20, 15, 8}, {-0.6, 0.9, 2.2});
  const World w = worldOf({object("shed", MeshShape{"shed.obj", {1, 1, 1}, boxMesh(size)}, X_WO,
                                  ObjectClass::kBuilding)});
  for (const auto mode : {ClearanceMonitor::Mode::kBounded, ClearanceMonitor::Mode::kExhaustive}) {
    ClearanceMonitor monitor(w, kRadius, mode);
    int n = 0;
    for (const Eigen::Vector3d& p_O : aroundBox(size)) {
      const Eigen::Vector3d nearest_O = clampToBox(p_O, size);
      const ClearanceMonitor::Sample s = monitor.query(X_WO * p_O, n++);
      ASSERT_TRUE(s.clearance_m);
      EXPECT_NEAR(*s.clearance_m, (p_O - nearest_O).norm() - kRadius, kTol) << p_O.transpose();
      // In the world frame, although FCL returns this point in the mesh frame.
      EXPECT_LT((s.p_nearest_W - X_WO * nearest_O).norm(), kTol) << p_O.transpose();
    }
    EXPECT_EQ(monitor.clearances()[0].object_class, "building");
  }
}

// FCL 0.7, mesh-sphere distance: the distance is right, the nearest points are not in
// the world frame. Point 0 is the mesh point in the mesh frame, point 1 the sphere
// point in the sphere frame. If this test fails after an FCL upgrade, the frame
// correction in clearance_monitor.cc (and this test) must change with it.
TEST(ClearanceMonitor, FclMeshSphereNearestPointsAreInLocalFrames) {
  const Eigen::Vector3d size(2.0, 2.0, 2.0);
  const std::shared_ptr<const TriangleMesh> mesh = boxMesh(size);
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh->vertices_m.begin(), mesh->vertices_m.end());
  std::vector<fcl::Triangle> triangles;
  for (const Eigen::Vector3i& t : mesh->triangles) triangles.emplace_back(t(0), t(1), t(2));
  bvh->beginModel();
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();

  const Eigen::Isometry3d X_WO = pose({5, 6, 7}, {0.0, 0.0, std::numbers::pi / 2});
  fcl::Transform3d tf_mesh = fcl::Transform3d::Identity();
  tf_mesh.linear() = X_WO.linear();
  tf_mesh.translation() = X_WO.translation();
  // Sphere centre 3 m beyond the mesh's +x_O face: world x_O is +y_W.
  const Eigen::Vector3d c_W = X_WO * Eigen::Vector3d(4.0, 0.0, 0.0);
  fcl::Transform3d tf_sphere = fcl::Transform3d::Identity();
  tf_sphere.translation() = c_W;
  const auto sphere = std::make_shared<fcl::Sphered>(0.5);

  fcl::DistanceRequestd request(true);
  fcl::DistanceResultd result;
  fcl::distance(bvh.get(), tf_mesh, sphere.get(), tf_sphere, request, result);
  EXPECT_NEAR(result.min_distance, 2.5, 1e-12);
  const Eigen::Vector3d mesh_point_O(1.0, 0.0, 0.0);     // on the +x_O face
  const Eigen::Vector3d sphere_point_S(0.0, -0.5, 0.0);  // towards -y_W, in the sphere frame
  EXPECT_LT((result.nearest_points[0] - mesh_point_O).norm(), 1e-9)
      << result.nearest_points[0].transpose();
  EXPECT_LT((result.nearest_points[1] - sphere_point_S).norm(), 1e-9)
      << result.nearest_points[1].transpose();

  // And for primitives the points are in the world frame: box point first.
  const auto box = std::make_shared<fcl::Boxd>(size);
  fcl::DistanceResultd box_result;
  fcl::distance(box.get(), tf_mesh, sphere.get(), tf_sphere, request, box_result);
  EXPECT_NEAR(box_result.min_distance, 2.5, 1e-12);
  EXPECT_LT((box_result.nearest_points[0] - X_WO * mesh_point_O).norm(), 1e-9);
  EXPECT_LT((box_result.nearest_points[1] - (c_W + sphere_point_S)).norm(), 1e-9);

  // Sphere-triangle contacts carry the depth negated: -(r - distance to the triangle).
  tf_sphere.translation() = X_WO * Eigen::Vector3d(1.3, 0.0, 0.0);
  fcl::CollisionRequestd creq(16, true);
  fcl::CollisionResultd cres;
  fcl::collide(bvh.get(), tf_mesh, sphere.get(), tf_sphere, creq, cres);
  ASSERT_EQ(cres.numContacts(), 2u);  // the two triangles of the face
  EXPECT_NEAR(cres.getContact(0).penetration_depth, -(0.5 - 0.3), 1e-12);
}

TEST(ClearanceMonitor, CapsuleChainOfARegularPolygonIsExact) {
  // A conductor laid along a circle of radius R in the plane z = 20, approximated by a
  // closed chain of n capsules (a regular n-gon): every chord is R cos(pi/n) from the
  // centre, every vertex R.
  const double R = 6.0, rc = 0.02;
  const int n = 40;
  const Eigen::Vector3d c_W(10, 20, 20);
  PowerLine line;
  line.name = "ring";
  line.radius_m = rc;
  for (int i = 0; i < n; ++i) {
    auto vertex = [&](int k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      return Eigen::Vector3d(c_W + R * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
    };
    line.capsules.push_back({vertex(i), vertex(i + 1), rc});
  }
  World w = worldOf({});
  w.power_lines.push_back(line);
  ClearanceMonitor monitor(w, kRadius);
  ASSERT_EQ(monitor.clearances().size(), 1u);
  EXPECT_EQ(monitor.clearances()[0].name, "ring");
  EXPECT_EQ(monitor.clearances()[0].object_class, "line");
  const double apothem = R * std::cos(std::numbers::pi / n);
  double t = 0.0;
  // On the axis: all chords equally near.
  for (double h : {0.0, 1.0, 5.0, -12.0}) {
    const auto s = monitor.query(c_W + Eigen::Vector3d(0, 0, h), t += 0.01);
    EXPECT_NEAR(*s.clearance_m, std::hypot(apothem, h) - rc - kRadius, kTol) << h;
  }
  // In the plane, outside: towards a vertex the vertex is nearest, towards a chord's
  // midpoint the chord.
  for (int k : {0, 7, 23}) {
    for (double rho : {R + 1.0, R + 4.0}) {
      const double a_vertex = 2.0 * std::numbers::pi * k / n;
      const double a_mid = a_vertex + std::numbers::pi / n;
      const Eigen::Vector3d to_vertex(std::cos(a_vertex), std::sin(a_vertex), 0.0);
      const Eigen::Vector3d to_mid(std::cos(a_mid), std::sin(a_mid), 0.0);
      auto s = monitor.query(c_W + rho * to_vertex, t += 0.01);
      EXPECT_NEAR(*s.clearance_m, rho - R - rc - kRadius, kTol);
      s = monitor.query(c_W + rho * to_mid, t += 0.01);
      EXPECT_NEAR(*s.clearance_m, rho - apothem - rc - kRadius, kTol);
      EXPECT_LT((s.p_nearest_W - (c_W + (apothem + rc) * to_mid)).norm(), kTol);
    }
  }
  // Inside, 1 m from a chord's midpoint, towards the centre.
  const Eigen::Vector3d to_mid(std::cos(std::numbers::pi / n), std::sin(std::numbers::pi / n), 0);
  const auto s = monitor.query(c_W + (apothem - 1.0) * to_mid, t += 0.01);
  EXPECT_NEAR(*s.clearance_m, 1.0 - rc - kRadius, kTol);
}

TEST(ClearanceMonitor, PadIsABoxUnderItsPositionAndGroundIsAPlane) {
  World w = worldOf({});
  w.ground_height_m = 0.5;
  w.landing_pads.push_back({"pad_a", {10, 12, 2.0}, {1.2, 0.8}});
  ClearanceMonitor monitor(w, kRadius);
  ASSERT_EQ(monitor.clearances().size(), 2u);
  EXPECT_EQ(monitor.clearances()[0].name, "pad_a");
  EXPECT_EQ(monitor.clearances()[0].object_class, "pad");
  EXPECT_EQ(monitor.clearances()[1].name, "ground");
  EXPECT_EQ(monitor.clearances()[1].object_class, "ground");
  // Above the pad's top face: 1 m clear of it, 2.5 m of the ground.
  auto s = monitor.query({10.3, 12.1, 2.0 + kRadius + 1.0}, 0.0);
  EXPECT_NEAR(*s.clearance_m, 1.0, kTol);
  EXPECT_EQ(s.nearest, 0);
  // Beside the pad at the height of its underside (z 1.9), 0.5 m beyond its +x edge.
  s = monitor.query({10.6 + 0.5, 12.0, 1.9}, 0.1);
  EXPECT_NEAR(*s.clearance_m, 0.5 - kRadius, kTol);
  // Far from the pad: the ground is nearest, height above it less the radius.
  s = monitor.query({40, 40, 1.25}, 0.2);
  EXPECT_NEAR(*s.clearance_m, 1.25 - 0.5 - kRadius, 1e-12);
  EXPECT_EQ(s.nearest, 1);
  EXPECT_NEAR(monitor.clearances()[1].min_m, 0.4, 1e-12);
}

TEST(ClearanceMonitor, KeepsEachEntrysMinimumWhenAndWhere) {
  // Fly along x at 3 m/s past a sphere at x = 10 and a box at x = 30.
  World w = worldOf({object("rock", SphereShape{1.0}, pose({10, 4, 5})),
                     object("hut", BoxShape{{2, 2, 2}}, pose({30, -5, 5}))});
  ClearanceMonitor monitor(w, kRadius);
  for (int i = 0; i <= 1500; ++i) {
    const double t = 0.01 * i;
    monitor.query({3.0 * t, 0.0, 5.0}, t);
  }
  // The nearest sample to the rock is x = 9.99 (t = 3.33).
  const ObjectClearance& rock = monitor.clearances()[0];
  EXPECT_NEAR(rock.min_m, std::hypot(4.0, 0.01) - 1.0 - kRadius, kTol);
  EXPECT_NEAR(rock.time_s, 3.33, 1e-9);
  EXPECT_NEAR(rock.p_W.x(), 9.99, 1e-9);
  // Every x in [29, 31] is equally near the box's face: the first such sample counts.
  const ObjectClearance& hut = monitor.clearances()[1];
  EXPECT_NEAR(hut.min_m, 5.0 - 1.0 - kRadius, kTol);
  EXPECT_NEAR(hut.time_s, 9.67, 1e-9);
  EXPECT_NEAR(hut.p_W.x(), 29.01, 1e-9);
  EXPECT_TRUE(monitor.collisions().empty());
}

TEST(ClearanceMonitor, CollisionIntoABoxFaceReportsTheAnalyticDepth) {
  // Box face at x = 9; the sphere centre 0.1 m in front of it overlaps by r - 0.1.
  World w = worldOf({object("wall", BoxShape{{2, 10, 10}}, pose({10, 0, 5})),
                     object("far", SphereShape{1.0}, pose({-20, 0, 5}))});
  ClearanceMonitor monitor(w, kRadius);
  auto s = monitor.query({5.0, 1.0, 4.0}, 0.0);
  EXPECT_FALSE(s.in_contact);
  s = monitor.query({8.9, 1.0, 4.0}, 1.0);
  EXPECT_TRUE(s.in_contact);
  EXPECT_EQ(s.new_collisions, 1);
  EXPECT_EQ(s.nearest, 0);
  EXPECT_NEAR(*s.clearance_m, -(kRadius - 0.1), 1e-9);
  ASSERT_EQ(monitor.collisions().size(), 1u);
  const CollisionEvent& e = monitor.collisions()[0];
  EXPECT_EQ(e.object, "wall");
  EXPECT_DOUBLE_EQ(e.time_s, 1.0);
  EXPECT_NEAR(e.depth_m, kRadius - 0.1, 1e-9);
  // The contact point lies in the overlap, across the face plane x = 9.
  EXPECT_NEAR(e.p_W.y(), 1.0, 1e-9);
  EXPECT_NEAR(e.p_W.z(), 4.0, 1e-9);
  EXPECT_NEAR(e.p_W.x(), 9.0, kRadius - 0.1);
  EXPECT_NEAR(monitor.clearances()[0].min_m, -(kRadius - 0.1), 1e-9);

  // Deeper in the same episode: no new event, the depth grows; centre inside the box
  // at 0.05 m behind the face: depth r + 0.05.
  s = monitor.query({9.05, 1.0, 4.0}, 1.1);
  EXPECT_EQ(s.new_collisions, 0);
  EXPECT_NEAR(*s.clearance_m, -(kRadius + 0.05), 1e-9);
  ASSERT_EQ(monitor.collisions().size(), 1u);
  EXPECT_NEAR(monitor.collisions()[0].depth_m, kRadius + 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(monitor.collisions()[0].time_s, 1.0);
  // Out, then in again: a second episode.
  s = monitor.query({7.0, 1.0, 4.0}, 1.2);
  EXPECT_FALSE(s.in_contact);
  s = monitor.query({8.8, 1.0, 4.0}, 1.3);
  EXPECT_EQ(s.new_collisions, 1);
  ASSERT_EQ(monitor.collisions().size(), 2u);
  EXPECT_NEAR(monitor.collisions()[1].depth_m, kRadius - 0.2, 1e-9);
}

TEST(ClearanceMonitor, CollisionWithAMeshAndALineReportTheirDepths) {
  const Eigen::Isometry3d X_WO = pose({0, 0, 5}, {0, 0, 0.6});
  World w = worldOf({object("cube", MeshShape{"cube.obj", {1, 1, 1}, boxMesh({4, 4, 4})}, X_WO)});
  PowerLine line;
  line.name = "line_a";
  line.radius_m = 0.015;
  for (int i = 0; i < 20; ++i)
    line.capsules.push_back({{20.0 + i, 0, 10}, {21.0 + i, 0, 10}, 0.015});
  w.power_lines.push_back(line);
  ClearanceMonitor monitor(w, kRadius);
  // 0.15 m beyond the cube's +x_O face, centred on it.
  auto s = monitor.query(X_WO * Eigen::Vector3d(2.15, 0.3, -0.4), 0.5);
  EXPECT_EQ(s.new_collisions, 1);
  ASSERT_EQ(monitor.collisions().size(), 1u);
  EXPECT_EQ(monitor.collisions()[0].object, "cube");
  EXPECT_NEAR(monitor.collisions()[0].depth_m, kRadius - 0.15, 1e-9);
  EXPECT_NEAR(*s.clearance_m, -(kRadius - 0.15), 1e-9);
  // FCL's sphere-triangle contact point: the centre's foot on the face, world frame.
  EXPECT_LT((monitor.collisions()[0].p_W - X_WO * Eigen::Vector3d(2.0, 0.3, -0.4)).norm(), 1e-9);
  EXPECT_LT((s.p_nearest_W - X_WO * Eigen::Vector3d(2.0, 0.3, -0.4)).norm(), 1e-9);
  // 0.2 m from the conductor's axis, above the joint of two capsules.
  s = monitor.query({30.0, 0.0, 10.2}, 0.6);
  EXPECT_EQ(s.new_collisions, 1);
  ASSERT_EQ(monitor.collisions().size(), 2u);
  EXPECT_EQ(monitor.collisions()[1].object, "line_a");
  EXPECT_NEAR(monitor.collisions()[1].depth_m, kRadius + 0.015 - 0.2, 1e-9);
  EXPECT_NEAR(monitor.clearances()[1].min_m, -(kRadius + 0.015 - 0.2), 1e-9);
}

TEST(ClearanceMonitor, IgnoredEntriesDropOut) {
  World w = worldOf({object("tree", CylinderShape{0.5, 8.0}, pose({20, 0, 4}))});
  w.ground_height_m = 0.0;
  w.landing_pads.push_back({"pad_a", {0, 0, 0}, {1.2, 1.2}});
  ClearanceMonitor monitor(w, kRadius);
  auto s = monitor.query({0, 0, 3}, 0.0);
  EXPECT_NEAR(*s.clearance_m, 3.0 - kRadius, kTol);  // the pad's top and the ground
  EXPECT_THROW(monitor.setIgnored("pad_b"), std::invalid_argument);
  monitor.setIgnored("pad_a");
  monitor.setIgnored("ground");
  EXPECT_TRUE(monitor.isIgnored("pad_a"));
  EXPECT_FALSE(monitor.isIgnored("tree"));
  const double pad_min = monitor.clearances()[1].min_m;
  // Final descent onto the pad: touching it is the goal, not a collision.
  for (int i = 1; i <= 300; ++i) {
    s = monitor.query({0, 0, 3.0 - 0.01 * i}, 0.01 * i);
    ASSERT_TRUE(s.clearance_m);
    EXPECT_EQ(monitor.clearances()[s.nearest].name, "tree");
    EXPECT_NEAR(*s.clearance_m, 19.5 - kRadius, kTol);
    EXPECT_FALSE(s.in_contact);
  }
  EXPECT_TRUE(monitor.collisions().empty());
  EXPECT_EQ(monitor.clearances()[1].min_m, pad_min);
  EXPECT_NEAR(pad_min, 3.0 - kRadius, kTol);
  // With everything ignored there is no clearance.
  monitor.setIgnored("tree");
  s = monitor.query({0, 0, 1}, 4.0);
  EXPECT_FALSE(s.clearance_m);
  EXPECT_EQ(s.nearest, -1);
}

TEST(ClearanceMonitor, ObjectsSharingAMeshShareOneBvh) {
  const auto tree = icosphere(2, 2.0);
  const auto rock = boxMesh({1, 1, 1});
  World w = worldOf({object("t1", MeshShape{"tree.obj", {1, 1, 1}, tree}, pose({0, 0, 0})),
                     object("t2", MeshShape{"tree.obj", {1, 1, 1}, tree}, pose({10, 0, 0})),
                     object("t3", MeshShape{"tree.obj", {1, 1, 1}, tree}, pose({20, 0, 0})),
                     object("r1", MeshShape{"rock.obj", {1, 1, 1}, rock}, pose({0, 10, 0}))});
  const ClearanceMonitor::Geometry geometry(w);
  EXPECT_EQ(geometry.bvhCount(), 2);
  EXPECT_EQ(geometry.entryCount(), 4);
  // Two monitors on one geometry keep their own state.
  ClearanceMonitor a(geometry, kRadius), b(geometry, 1.0);
  EXPECT_NEAR(*a.query({10, 0, 5}, 0).clearance_m,
              b.query({10, 0, 5}, 0).clearance_m.value() + 0.65, 1e-12);
  // The icosphere's vertices lie on the radius; its faces a little inside it.
  EXPECT_LE(*a.query({10, 0, 5}, 0).clearance_m, 5.0 - 2.0 - kRadius + kTol);
  EXPECT_GT(*a.query({10, 0, 5}, 0).clearance_m, 5.0 - 2.0 - kRadius - 0.05);
}

TEST(ClearanceMonitor, RejectsInputNoQueryCanUse) {
  EXPECT_THROW(ClearanceMonitor(worldOf({}), 0.0), std::invalid_argument);
  EXPECT_THROW(ClearanceMonitor(worldOf({}), std::nan("")), std::invalid_argument);
  EXPECT_THROW(
      ClearanceMonitor(worldOf({object("b", BoxShape{{1, 0, 1}}, pose({0, 0, 0}))}), kRadius),
      std::invalid_argument);
  EXPECT_THROW(
      ClearanceMonitor(
          worldOf({object("m", MeshShape{"m.obj", {1, 1, 1}, nullptr}, pose({0, 0, 0}))}), kRadius),
      std::invalid_argument);
  World w = worldOf({});
  PowerLine line;
  line.name = "bare";
  w.power_lines.push_back(line);  // no capsules: not built by the loader
  EXPECT_THROW(ClearanceMonitor(w, kRadius), std::invalid_argument);
  ClearanceMonitor m(worldOf({}), kRadius);
  EXPECT_FALSE(m.query({0, 0, 0}, 0).clearance_m);
  EXPECT_THROW(m.query({0, std::nan(""), 0}, 0), std::invalid_argument);
}

// A world of every kind of entry, packed into 30 m so that a random walk keeps
// meeting them, with no two entries ever equally near.
World mixedWorld() {
  std::vector<WorldObject> objects;
  objects.push_back(object("box", BoxShape{{3, 2, 5}}, pose({5, 5, 2.5}, {0, 0, 0.3})));
  objects.push_back(object("ball", SphereShape{1.5}, pose({20, 8, 6})));
  objects.push_back(object("pole", CylinderShape{0.4, 9}, pose({12, 20, 4.5})));
  objects.push_back(object("tilted", CylinderShape{1.0, 4}, pose({24, 24, 8}, {0.7, 0.2, 0})));
  objects.push_back(
      object("crown", MeshShape{"ico.obj", {1, 1, 1}, icosphere(2, 2.5)}, pose({8, 14, 9})));
  objects.push_back(object("crate", MeshShape{"c.obj", {1, 1, 1}, boxMesh({2, 3, 1.5})},
                           pose({18, 16, 2}, {0.3, 0.5, 0.9})));
  objects.push_back(object("crate2", MeshShape{"c.obj", {1, 1, 1}, boxMesh({2, 3, 1.5})},
                           pose({26, 4, 12}, {-0.3, 0.1, 0.4})));
  World w = worldOf(std::move(objects));
  PowerLine line;
  line.name = "line";
  line.radius_m = 0.02;
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < 30; ++i) {
      auto at = [&](int k) {  // a sagging parabola, 30 m span, conductors 1 m apart
        const double x = k, sag = 1.5 * (1.0 - std::pow((x - 15.0) / 15.0, 2));
        return Eigen::Vector3d(x, 2.0 + c * 1.0 + 0.03 * x, 14.0 - sag);
      };
      line.capsules.push_back({at(i), at(i + 1), 0.02});
    }
  }
  w.power_lines.push_back(line);
  w.landing_pads.push_back({"pad", {15, 5, 1.0}, {1.2, 1.2}});
  w.ground_height_m = -0.2;
  return w;
}

// A wandering flight through mixedWorld: each step turns at random, takes a random speed and
// moves on; the walls of the world's 30 m cube reflect it.
struct RandomWalk {
  RandomWalk(unsigned seed, double turn_sigma, double min_speed_mps, double max_speed_mps,
             const Eigen::Vector3d& p0, const Eigen::Vector3d& v0)
      : rng(seed), turn(0.0, turn_sigma), speed(min_speed_mps, max_speed_mps), p(p0), v(v0) {}

  std::mt19937 rng;
  std::normal_distribution<double> turn;
  std::uniform_real_distribution<double> speed;
  Eigen::Vector3d p, v;

  void step(double dt) {
    v += Eigen::Vector3d(turn(rng), turn(rng), turn(rng));
    v = v.normalized() * speed(rng);
    p += v * dt;
  }
  void bounce() {
    for (int a = 0; a < 3; ++a) {
      if (p(a) < 0.0 || p(a) > 30.0) {
        p(a) = std::clamp(p(a), 0.0, 30.0);
        v(a) = -v(a);
      }
    }
  }
};

TEST(ClearanceMonitor, BoundsNeverChangeTheAnswer) {
  const World w = mixedWorld();
  const ClearanceMonitor::Geometry geometry(w);
  ClearanceMonitor bounded(geometry, kRadius);
  ClearanceMonitor exhaustive(geometry, kRadius, ClearanceMonitor::Mode::kExhaustive);
  RandomWalk walk(42, 0.3, 0.5, 12.0, {1, 1, 3}, {1, 0.7, 0.2});
  const Eigen::Vector3d& p = walk.p;
  // Into the box, onto the crown mesh's surface, across the line, onto the pad, to
  // the ground and into open air.
  const std::vector<Eigen::Vector3d> jumps = {
      {5, 5, 2.5},  {8, 14, 11.4}, {15, 3, 12.55}, {15, 5, 1.2},  {3, 25, 0.0}, {15, 15, 5},
      {20, 8, 7.7}, {12, 20, 4.0}, {26, 4, 13.0},  {18, 16, 2.9}, {24, 24, 8},  {29, 29, 29}};
  const double dt = 0.01;
  int contacts = 0;
  for (int i = 0; i < 6000; ++i) {
    // A wandering flight at up to 12 m/s with sudden jumps now and then (a reset, a
    // teleport) that the bounds must also survive.
    walk.step(dt);
    if (i % 500 == 499) walk.p = jumps[(i / 500) % jumps.size()];
    walk.bounce();
    const double t = i * dt;
    const ClearanceMonitor::Sample sb = bounded.query(p, t);
    const ClearanceMonitor::Sample se = exhaustive.query(p, t);
    ASSERT_TRUE(sb.clearance_m && se.clearance_m);
    ASSERT_NEAR(*sb.clearance_m, *se.clearance_m, 1e-12) << "query " << i;
    ASSERT_EQ(sb.nearest, se.nearest) << "query " << i;
    ASSERT_LT((sb.p_nearest_W - se.p_nearest_W).norm(), 1e-9) << "query " << i;
    ASSERT_EQ(sb.in_contact, se.in_contact);
    ASSERT_EQ(sb.new_collisions, se.new_collisions);
    contacts += sb.in_contact;
  }
  for (std::size_t e = 0; e < bounded.clearances().size(); ++e) {
    const ObjectClearance& b = bounded.clearances()[e];
    const ObjectClearance& x = exhaustive.clearances()[e];
    EXPECT_NEAR(b.min_m, x.min_m, 1e-12) << b.name;
    EXPECT_EQ(b.time_s, x.time_s) << b.name;
    EXPECT_EQ(b.p_W, x.p_W) << b.name;
  }
  ASSERT_EQ(bounded.collisions().size(), exhaustive.collisions().size());
  for (std::size_t i = 0; i < bounded.collisions().size(); ++i) {
    EXPECT_EQ(bounded.collisions()[i].object, exhaustive.collisions()[i].object);
    EXPECT_NEAR(bounded.collisions()[i].depth_m, exhaustive.collisions()[i].depth_m, 1e-12);
  }
  // The walk met things (not a vacuous comparison), and the bounds saved most of the work.
  EXPECT_GT(contacts, 10);
  EXPECT_GT(bounded.collisions().size(), 2u);
  const int parts = 7 + 90 + 1;  // objects, capsules, pad (the ground is not counted)
  EXPECT_EQ(exhaustive.stats().exact, 6000 * parts);
  EXPECT_LT(bounded.stats().exact, exhaustive.stats().exact / 10);
}

// The minima are settled in stretches of 2048 queries, or when read, from bounds between
// the positions queried; reading them after every query settles each query on its own. Both
// must give the same minimum, time and position bit for bit, also where a hover repeats the
// same position (the first query of a tie wins), across an entry ignored half-way and over
// stretches cut short by reading; and settling in stretches must compute far less.
TEST(ClearanceMonitor, MinimaSettledInStretchesEqualEveryQuerysMinimum) {
  const ClearanceMonitor::Geometry geometry(mixedWorld());
  ClearanceMonitor stretches(geometry, kRadius), each(geometry, kRadius);
  ClearanceMonitor exhaustive(geometry, kRadius, ClearanceMonitor::Mode::kExhaustive);
  RandomWalk walk(7, 0.2, 0.2, 6.0, {2, 2, 6}, {1, 0.6, 0.1});
  const Eigen::Vector3d& p = walk.p;
  const double dt = 0.01;
  for (int i = 0; i < 9000; ++i) {
    const bool hover = (i / 700) % 3 == 1;  // now and then a hover, exactly in place
    if (!hover) walk.step(dt);
    walk.bounce();
    const double t = i * dt;
    stretches.query(p, t);
    each.query(p, t);
    exhaustive.query(p, t);
    each.clearances();
    if (i == 4321) {
      for (ClearanceMonitor* m : {&stretches, &each, &exhaustive}) m->setIgnored("pad");
    }
    if (i % 2500 == 1234) stretches.clearances();  // a stretch cut short
  }
  ASSERT_EQ(stretches.clearances().size(), exhaustive.clearances().size());
  for (std::size_t e = 0; e < stretches.clearances().size(); ++e) {
    const ObjectClearance& a = stretches.clearances()[e];
    const ObjectClearance& b = each.clearances()[e];
    const ObjectClearance& x = exhaustive.clearances()[e];
    EXPECT_EQ(a.min_m, b.min_m) << a.name;
    EXPECT_EQ(a.time_s, b.time_s) << a.name;
    EXPECT_EQ(a.p_W, b.p_W) << a.name;
    // FCL's own mesh distance differs in the last digits only.
    EXPECT_NEAR(a.min_m, x.min_m, 1e-12) << a.name;
    EXPECT_EQ(a.time_s, x.time_s) << a.name;
  }
  EXPECT_LT(stretches.stats().exact, each.stats().exact / 2);
}

// Down onto a ball, a hover longer than a settling stretch, away and back to the same point:
// the minimum is the analytic gap, first reached when the hover began.
TEST(ClearanceMonitor, AMinimumHeldInAHoverIsDatedAtItsFirstQuery) {
  ClearanceMonitor monitor(worldOf({object("ball", SphereShape{1.5}, pose({20, 8, 6}))}), kRadius);
  const double dt = 0.01;
  int i = 0;
  auto fly = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to, int queries) {
    for (int k = 0; k < queries; ++k, ++i) {
      monitor.query(from + (to - from) * (static_cast<double>(k) / queries), i * dt);
    }
  };
  const Eigen::Vector3d above(20, 8, 12), hover(20, 8, 8.5);
  fly(above, hover, 400);
  const int first_hover = i;
  fly(hover, hover, 3000);
  fly(hover, above, 400);
  fly(above, hover, 400);
  fly(hover, hover, 100);
  const ObjectClearance& ball = monitor.clearances()[0];
  EXPECT_NEAR(ball.min_m, 2.5 - 1.5 - kRadius, 1e-12);
  EXPECT_EQ(ball.time_s, first_hover * dt);
  EXPECT_EQ(ball.p_W, hover);
}

// The monitor's own BVH descent against FCL's sphere-mesh distance on real, untidy
// meshes (Gazebo models: thin plates, leaves, open shells), posed off the axes: a walk
// around and through each, in and out of contact.
TEST(ClearanceMonitor, RealMeshesMatchFclDistance) {
  for (const char* file : {"radio_tower/radio_tower.dae", "oak_tree/oak_tree.dae"}) {
    const std::shared_ptr<const TriangleMesh> mesh =
        loadMesh(std::string(UAVSIM_SHARED_DIR) + "/external/meshes/" + file);
    World w = worldOf(
        {object("m", MeshShape{file, {1, 1, 1}, mesh}, pose({3, -2, 1}, {0.7, -0.3, 1.9}))});
    const ClearanceMonitor::Geometry geometry(w);
    ClearanceMonitor own(geometry, kRadius);
    ClearanceMonitor fcl(geometry, kRadius, ClearanceMonitor::Mode::kExhaustive);
    const Eigen::AlignedBox3d box = mesh->bounds();
    const Eigen::Vector3d c_W = w.objects[0].X_WO * box.center();
    const double reach_m = 0.6 * box.sizes().norm();
    std::mt19937 rng(5);
    std::normal_distribution<double> turn(0.0, 0.3);
    Eigen::Vector3d p = c_W, v(1, 0, 0);
    int contacts = 0;
    for (int i = 0; i < 2000; ++i) {
      v = (v + Eigen::Vector3d(turn(rng), turn(rng), turn(rng))).normalized() * 0.2;
      p += v;
      if ((p - c_W).norm() > reach_m) {
        p = c_W + reach_m * (p - c_W).normalized();
        v = -v;
      }
      const ClearanceMonitor::Sample a = own.query(p, 0.01 * i);
      const ClearanceMonitor::Sample b = fcl.query(p, 0.01 * i);
      ASSERT_NEAR(*a.clearance_m, *b.clearance_m, 1e-10) << file << " step " << i;
      ASSERT_EQ(a.in_contact, b.in_contact) << file << " step " << i;
      contacts += a.in_contact;
    }
    EXPECT_GT(contacts, 10) << file;
    EXPECT_NEAR(own.clearances()[0].min_m, fcl.clearances()[0].min_m, 1e-10);
    EXPECT_EQ(own.collisions().size(), fcl.collisions().size());
  }
}

}  // namespace
}  // namespace uavsim::sim
