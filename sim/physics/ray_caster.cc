#include "sim/physics/ray_caster.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

namespace uavsim::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

btTransform toBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  const btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                          R(2, 2));
  return btTransform(basis, toBt(X.translation()));
}

void requirePositive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("RayCaster: ") + what + " must be positive");
  }
}

// The parameters (t on the ray segment [0, L], s on [0, 1] along a -> b) of the closest points
// of the segment o + t d and the segment a + s (b - a) (Ericson, Real-Time Collision Detection,
// 5.1.9).
void closestParameters(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double L,
                       const Eigen::Vector3d& a, const Eigen::Vector3d& b, double& t, double& s) {
  const Eigen::Vector3d e = b - a;
  const Eigen::Vector3d r = o - a;
  const double ee = e.squaredNorm();
  const double de = d.dot(e);
  const double dr = d.dot(r);
  const double er = e.dot(r);
  if (ee < 1e-18) {
    s = 0.0;
    t = std::clamp(-dr, 0.0, L);
    return;
  }
  const double denom = ee - de * de;  // d is unit: |d|^2 |e|^2 - (d.e)^2
  t = denom > 1e-15 ? std::clamp((de * er - dr * ee) / denom, 0.0, L) : 0.0;
  s = (t * de + er) / ee;
  if (s < 0.0) {
    s = 0.0;
    t = std::clamp(-dr, 0.0, L);
  } else if (s > 1.0) {
    s = 1.0;
    t = std::clamp(de - dr, 0.0, L);
  }
}

struct Wire {
  Eigen::Vector3d a_W;
  Eigen::Vector3d b_W;
  double radius_m;
  int tag;
};

}  // namespace

double rayCapsuleEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double r) {
  const Eigen::Vector3d e = b - a;
  const double h = e.norm();
  const double rr = r * r;
  {
    const double s = h > 0.0 ? std::clamp((o - a).dot(e) / (h * h), 0.0, 1.0) : 0.0;
    if ((o - (a + s * e)).squaredNorm() <= rr) return 0.0;
  }
  double best = kInf;
  if (h > 0.0) {
    const Eigen::Vector3d u = e / h;
    const Eigen::Vector3d w = o - a;
    const Eigen::Vector3d dp = d - d.dot(u) * u;
    const Eigen::Vector3d wp = w - w.dot(u) * u;
    const double A = dp.squaredNorm();
    const double B = 2.0 * wp.dot(dp);
    const double C = wp.squaredNorm() - rr;
    const double disc = B * B - 4.0 * A * C;
    if (A > 1e-18 && disc >= 0.0) {
      const double t = (-B - std::sqrt(disc)) / (2.0 * A);
      const double axial = (w + t * d).dot(u);
      if (t >= 0.0 && axial >= 0.0 && axial <= h) best = t;
    }
  }
  for (const Eigen::Vector3d* c : {&a, &b}) {
    const Eigen::Vector3d m = o - *c;
    const double md = m.dot(d);
    const double disc = md * md - (m.squaredNorm() - rr);
    if (disc < 0.0) continue;
    const double t = -md - std::sqrt(disc);
    if (t >= 0.0) best = std::min(best, t);
  }
  return best;
}

struct RayCaster::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::vector<std::shared_ptr<const BulletMesh>> meshes;  // shared with other users
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::deque<btCollisionObject> objects;
  std::vector<Wire> wires;
  double divergence_rad = 0.0;
  double min_return_fraction = 1.0;

  ~Impl() {
    for (btCollisionObject& o : objects) world.removeCollisionObject(&o);
  }

  int add(std::unique_ptr<btCollisionShape> shape, const btTransform& X, int tag, int wire = -1) {
    btCollisionShape* raw = shape.get();
    shapes.push_back(std::move(shape));
    return add(raw, X, tag, wire);
  }

  int add(btCollisionShape* shape, const btTransform& X, int tag, int wire = -1) {
    btCollisionObject& o = objects.emplace_back();
    o.setCollisionShape(shape);
    o.setWorldTransform(X);
    o.setUserIndex(tag);
    o.setUserIndex2(wire);
    world.addCollisionObject(&o);
    return static_cast<int>(objects.size()) - 1;
  }

  // The nearest return of wire w along the ray, or +inf.
  double wireRange(const Wire& w, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                   double L) const {
    // However the beam meets the wire, it must cover enough of the footprint to return.
    const auto covers = [&](double t) {
      return w.radius_m >= min_return_fraction * 0.5 * divergence_rad * t;
    };
    const double axis = rayCapsuleEntry(o, d, w.a_W, w.b_W, w.radius_m);
    if (axis <= L) return covers(axis) ? axis : kInf;
    if (divergence_rad <= 0.0) return kInf;
    double t = 0.0;
    double s = 0.0;
    closestParameters(o, d, L, w.a_W, w.b_W, t, s);
    const double footprint_m = 0.5 * divergence_rad * t;
    const double miss_m = (o + t * d - (w.a_W + s * (w.b_W - w.a_W))).norm();
    // Crosses the footprint and covers enough of it to return the pulse.
    if (miss_m <= w.radius_m + footprint_m && covers(t)) {
      return t;
    }
    return kInf;
  }

  // The closest hit of a ray; the broad phase's candidates that are wires are tested here with the
  // beam model (and never by Bullet's narrow phase), all others by Bullet.
  struct ScanCallback : btCollisionWorld::RayResultCallback {
    ScanCallback(const Impl& impl, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double L)
        : impl(impl), o(o), d(d), L(L) {}
    const Impl& impl;
    const Eigen::Vector3d& o;
    const Eigen::Vector3d& d;
    double L;
    mutable double wire_range = kInf;
    mutable int wire_tag = -1;
    int hit_tag = -1;

    bool needsCollision(btBroadphaseProxy* proxy) const override {
      const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      const int wire = object->getUserIndex2();
      if (wire < 0) return btCollisionWorld::RayResultCallback::needsCollision(proxy);
      const Wire& w = impl.wires[static_cast<std::size_t>(wire)];
      const double t = impl.wireRange(w, o, d, L);
      if (t < wire_range) {
        wire_range = t;
        wire_tag = w.tag;
      }
      return false;
    }

    btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool) override {
      m_closestHitFraction = r.m_hitFraction;
      m_collisionObject = r.m_collisionObject;
      hit_tag = r.m_collisionObject->getUserIndex();
      return r.m_hitFraction;
    }
  };
};

RayCaster::RayCaster() : impl_(std::make_unique<Impl>()) {}
RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

int RayCaster::addBox(const Eigen::Vector3d& size_m, const Eigen::Isometry3d& X_WO, int tag) {
  for (int k = 0; k < 3; ++k) requirePositive(size_m[k], "a box's size");
  return impl_->add(std::make_unique<btBoxShape>(toBt(0.5 * size_m)), toBt(X_WO), tag);
}

int RayCaster::addSphere(double radius_m, const Eigen::Isometry3d& X_WO, int tag) {
  requirePositive(radius_m, "a sphere's radius");
  return impl_->add(std::make_unique<btSphereShape>(radius_m), toBt(X_WO), tag);
}

int RayCaster::addCylinder(double radius_m, double height_m, const Eigen::Isometry3d& X_WO,
                           int tag) {
  requirePositive(radius_m, "a cylinder's radius");
  requirePositive(height_m, "a cylinder's height");
  return impl_->add(
      std::make_unique<btCylinderShapeZ>(btVector3(radius_m, radius_m, 0.5 * height_m)), toBt(X_WO),
      tag);
}

int RayCaster::addTriangleMesh(const std::vector<Eigen::Vector3d>& vertices_O,
                               const std::vector<Eigen::Vector3i>& triangles,
                               const Eigen::Isometry3d& X_WO, int tag) {
  return addTriangleMesh(
      std::make_shared<const BulletMesh>(vertices_O, triangles, "RayCaster: a mesh"), X_WO, tag);
}

int RayCaster::addTriangleMesh(std::shared_ptr<const BulletMesh> mesh,
                               const Eigen::Isometry3d& X_WO, int tag) {
  if (!mesh) throw std::invalid_argument("RayCaster: a null mesh");
  btCollisionShape* shape = mesh->shape();
  impl_->meshes.push_back(std::move(mesh));
  return impl_->add(shape, toBt(X_WO), tag);
}

void RayCaster::setWireModel(double divergence_rad, double min_return_fraction) {
  if (!(divergence_rad >= 0.0) || !(min_return_fraction > 0.0)) {
    throw std::invalid_argument("RayCaster: divergence >= 0 and return fraction > 0 expected");
  }
  impl_->divergence_rad = divergence_rad;
  impl_->min_return_fraction = min_return_fraction;
}

void RayCaster::addWire(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double radius_m,
                        int tag) {
  requirePositive(radius_m, "a wire's radius");
  const int index = static_cast<int>(impl_->wires.size());
  impl_->wires.push_back({a_W, b_W, radius_m, tag});
  // The broad phase's box must hold every beam that can return from the wire: the footprint
  // radius is at most radius / min_return_fraction where it still returns.
  const double reach_m =
      radius_m + (impl_->divergence_rad > 0.0 ? radius_m / impl_->min_return_fraction : 0.0);
  const Eigen::Vector3d axis = b_W - a_W;
  const double length_m = axis.norm();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = 0.5 * (a_W + b_W);
  if (length_m > 1e-12) {
    X.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length_m).matrix();
  }
  impl_->add(std::make_unique<btCapsuleShapeZ>(reach_m, length_m), toBt(X), tag, index);
}

void RayCaster::setPose(int id, const Eigen::Isometry3d& X_WO) {
  btCollisionObject& o = impl_->objects.at(static_cast<std::size_t>(id));
  o.setWorldTransform(toBt(X_WO));
  impl_->world.updateSingleAabb(&o);
}

RayHit RayCaster::cast(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& dir_W,
                       double length_m) const {
  const btVector3 from = toBt(origin_W);
  const btVector3 to = toBt(origin_W + length_m * dir_W);
  Impl::ScanCallback cb(*impl_, origin_W, dir_W, length_m);
  impl_->world.rayTest(from, to, cb);
  RayHit hit{kInf, -1};
  if (cb.hasHit()) hit = {cb.m_closestHitFraction * length_m, cb.hit_tag};
  if (cb.wire_range < hit.range_m) hit = {cb.wire_range, cb.wire_tag};
  return hit;
}

void RayCaster::cast(const Eigen::Vector3d& origin_W, const std::vector<Eigen::Vector3d>& dirs_W,
                     double length_m, std::vector<RayHit>& hits) const {
  hits.resize(dirs_W.size());
  for (std::size_t i = 0; i < dirs_W.size(); ++i) hits[i] = cast(origin_W, dirs_W[i], length_m);
}

int RayCaster::shapeCount() const { return static_cast<int>(impl_->objects.size()); }

}  // namespace uavsim::sim
