#include "sim/report/svg_footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavsim::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRoundSegments = 32;  // a cylinder or sphere outline: 32-gon, < 0.5 % off

void addTriangle(std::vector<Eigen::Matrix3d>& out, const Eigen::Isometry3d& X_WO,
                 const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Eigen::Matrix3d t;
  t.col(0) = X_WO * a;
  t.col(1) = X_WO * b;
  t.col(2) = X_WO * c;
  out.push_back(t);
}

void addMesh(std::vector<Eigen::Matrix3d>& out, const Eigen::Isometry3d& X_WO,
             const TriangleMesh& mesh) {
  for (const Eigen::Vector3i& t : mesh.triangles) {
    addTriangle(out, X_WO, mesh.vertices_m[t[0]], mesh.vertices_m[t[1]], mesh.vertices_m[t[2]]);
  }
}

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::vector<Eigen::Matrix3d> objectTriangles_W(const WorldObject& object) {
  std::vector<Eigen::Matrix3d> out;
  const Eigen::Isometry3d& X = object.X_WO;
  if (const auto* box = std::get_if<BoxShape>(&object.shape)) {
    const Eigen::Vector3d h = 0.5 * box->size_m;
    const auto corner = [&](int i) {
      return Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                             (i & 4) ? h.z() : -h.z());
    };
    // Two triangles per face; the faces of the unit cube by corner index.
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& f : faces) {
      addTriangle(out, X, corner(f[0]), corner(f[1]), corner(f[2]));
      addTriangle(out, X, corner(f[0]), corner(f[2]), corner(f[3]));
    }
  } else if (const auto* cyl = std::get_if<CylinderShape>(&object.shape)) {
    const double r = cyl->radius_m, hz = 0.5 * cyl->height_m;
    for (int k = 0; k < kRoundSegments; ++k) {
      const double a0 = 2 * kPi * k / kRoundSegments, a1 = 2 * kPi * (k + 1) / kRoundSegments;
      const Eigen::Vector3d p0(r * std::cos(a0), r * std::sin(a0), 0),
          p1(r * std::cos(a1), r * std::sin(a1), 0), up(0, 0, hz);
      addTriangle(out, X, p0 - up, p1 - up, p1 + up);
      addTriangle(out, X, p0 - up, p1 + up, p0 + up);
      addTriangle(out, X, -up, p1 - up, p0 - up);
      addTriangle(out, X, up, p0 + up, p1 + up);
    }
  } else if (const auto* sphere = std::get_if<SphereShape>(&object.shape)) {
    const double r = sphere->radius_m;
    const int rings = kRoundSegments / 2;
    const auto point = [&](int i, int k) {
      const double polar = kPi * i / rings, azimuth = 2 * kPi * k / kRoundSegments;
      return Eigen::Vector3d(r * std::sin(polar) * std::cos(azimuth),
                             r * std::sin(polar) * std::sin(azimuth), r * std::cos(polar));
    };
    for (int i = 0; i < rings; ++i) {
      for (int k = 0; k < kRoundSegments; ++k) {
        addTriangle(out, X, point(i, k), point(i + 1, k), point(i + 1, k + 1));
        addTriangle(out, X, point(i, k), point(i + 1, k + 1), point(i, k + 1));
      }
    }
  } else if (const auto* mesh = std::get_if<MeshShape>(&object.shape)) {
    if (mesh->mesh) addMesh(out, X, *mesh->mesh);
  } else if (const auto* voxels = std::get_if<VoxelShape>(&object.shape)) {
    if (voxels->surface) addMesh(out, X, *voxels->surface);
  }
  return out;
}

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  // Andrew's monotone chain.
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

ObjectFootprint::ObjectFootprint(const WorldObject& object, int max_cells) {
  const std::vector<Eigen::Matrix3d> triangles = objectTriangles_W(object);
  if (triangles.empty()) return;
  Eigen::AlignedBox3d box;
  for (const Eigen::Matrix3d& t : triangles) {
    for (int c = 0; c < 3; ++c) box.extend(Eigen::Vector3d(t.col(c)));
  }
  top_z_m_ = box.max().z();
  const bool convex = !std::holds_alternative<MeshShape>(object.shape) &&
                      !std::holds_alternative<VoxelShape>(object.shape);
  if (convex) {
    std::vector<Eigen::Vector2d> points;
    for (const Eigen::Matrix3d& t : triangles) {
      for (int c = 0; c < 3; ++c) points.push_back(t.col(c).head<2>());
    }
    outline_W_ = convexHull(std::move(points));
  }

  const Eigen::Vector2d extent = (box.max() - box.min()).head<2>();
  cell_m_ = std::max(extent.maxCoeff() / std::max(1, max_cells), 0.02);
  origin_W_ = box.min().head<2>();
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_m_)));
  top_z_.assign(static_cast<std::size_t>(nx_) * ny_, std::numeric_limits<double>::quiet_NaN());
  const auto mark = [&](const Eigen::Vector3d& p) {
    const int i = std::clamp(static_cast<int>((p.x() - origin_W_.x()) / cell_m_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((p.y() - origin_W_.y()) / cell_m_), 0, ny_ - 1);
    double& z = top_z_[static_cast<std::size_t>(j) * nx_ + i];
    if (!(z >= p.z())) z = p.z();
  };
  for (const Eigen::Matrix3d& t : triangles) {
    // Edges sampled at half a cell, so thin members (a lattice tower's beams) and walls
    // seen edge-on are not lost between cell centres.
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d a = t.col(e), b = t.col((e + 1) % 3);
      const int steps = 1 + static_cast<int>((b - a).head<2>().norm() / (0.5 * cell_m_));
      for (int s = 0; s <= steps; ++s) mark(a + (b - a) * (static_cast<double>(s) / steps));
    }
    // Cell centres inside the triangle's projection, at the triangle's height there.
    const Eigen::Vector2d a = t.col(0).head<2>(), b = t.col(1).head<2>(), c = t.col(2).head<2>();
    const double area = cross2(a, b, c);
    if (std::fabs(area) < 1e-12) continue;
    const Eigen::Vector2d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    const int i0 = std::max(0, static_cast<int>((lo.x() - origin_W_.x()) / cell_m_));
    const int i1 = std::min(nx_ - 1, static_cast<int>((hi.x() - origin_W_.x()) / cell_m_));
    const int j0 = std::max(0, static_cast<int>((lo.y() - origin_W_.y()) / cell_m_));
    const int j1 = std::min(ny_ - 1, static_cast<int>((hi.y() - origin_W_.y()) / cell_m_));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Eigen::Vector2d p = origin_W_ + cell_m_ * Eigen::Vector2d(i + 0.5, j + 0.5);
        const double w0 = cross2(b, c, p) / area, w1 = cross2(c, a, p) / area,
                     w2 = cross2(a, b, p) / area;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        mark(Eigen::Vector3d(p.x(), p.y(), w0 * t(2, 0) + w1 * t(2, 1) + w2 * t(2, 2)));
      }
    }
  }
}

std::vector<Eigen::Vector4d> ObjectFootprint::cells(double min_top_z_m) const {
  const auto filled = [&](int i, int j) {
    const double z = top_z_[static_cast<std::size_t>(j) * nx_ + i];
    return !std::isnan(z) && z >= min_top_z_m;
  };
  std::vector<Eigen::Vector4d> rects;
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_;) {
      if (!filled(i, j)) {
        ++i;
        continue;
      }
      int end = i;
      while (end + 1 < nx_ && filled(end + 1, j)) ++end;
      rects.emplace_back(origin_W_.x() + i * cell_m_, origin_W_.y() + j * cell_m_,
                         origin_W_.x() + (end + 1) * cell_m_, origin_W_.y() + (j + 1) * cell_m_);
      i = end + 1;
    }
  }
  return rects;
}

std::optional<double> ObjectFootprint::topNear(const Eigen::Vector2d& p_W, double radius_m) const {
  if (nx_ == 0 || !p_W.allFinite() || !std::isfinite(radius_m)) return std::nullopt;
  // Cell index range of the disc, clamped as doubles first (a far point must not overflow).
  const auto index = [&](double v, double origin, int n) {
    return static_cast<int>(std::clamp(std::floor((v - origin) / cell_m_), -1.0, double(n)));
  };
  const int i0 = std::max(0, index(p_W.x() - radius_m, origin_W_.x(), nx_));
  const int i1 = std::min(nx_ - 1, index(p_W.x() + radius_m, origin_W_.x(), nx_));
  const int j0 = std::max(0, index(p_W.y() - radius_m, origin_W_.y(), ny_));
  const int j1 = std::min(ny_ - 1, index(p_W.y() + radius_m, origin_W_.y(), ny_));
  std::optional<double> top;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const double z = top_z_[static_cast<std::size_t>(j) * nx_ + i];
      if (std::isnan(z)) continue;
      // Nearest point of the cell to p.
      const Eigen::Vector2d lo = origin_W_ + cell_m_ * Eigen::Vector2d(i, j);
      const Eigen::Vector2d q = p_W.cwiseMax(lo).cwiseMin(lo + Eigen::Vector2d::Constant(cell_m_));
      if ((q - p_W).norm() > radius_m) continue;
      if (!top || z > *top) top = z;
    }
  }
  return top;
}

}  // namespace uavsim::sim
