#include "sim/physics/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/physics/embree_cast.h"
#include "sim/physics/embree_device.h"

namespace uavsim::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr unsigned kNone = RTC_INVALID_GEOMETRY_ID;
constexpr unsigned kPacket = 16;

Eigen::Matrix<float, 3, 4> embreeTransform(const Eigen::Isometry3d& X) {
  return X.matrix().topRows<3>().cast<float>();
}

}  // namespace

struct RayCaster::Impl {
  struct Moving {
    std::shared_ptr<const RangeScene> shape;
    Eigen::Isometry3d X_WO;
  };

  ~Impl() {
    if (moving_scene != nullptr) rtcReleaseScene(moving_scene);
  }

  std::vector<std::shared_ptr<const RangeScene>> scenes;
  std::shared_ptr<RTCDeviceTy> device;
  std::vector<Moving> moving;
  std::vector<Eigen::Isometry3d> X_OW;  // per moving shape (its instance id)
  RTCScene moving_scene = nullptr;      // an instance per moving shape
  std::vector<RTCScene> handles;        // the scenes' and the moving scene, last
  mutable bool moved = false;           // instances changed since the last commit
  mutable std::vector<double> user_range_m;
};

RayCaster::RayCaster(std::vector<std::shared_ptr<const RangeScene>> scenes)
    : impl_(std::make_unique<Impl>()) {
  for (const auto& s : scenes) {
    if (!s) throw std::invalid_argument("RayCaster: a null scene");
  }
  impl_->scenes = std::move(scenes);
  for (const auto& s : impl_->scenes) impl_->handles.push_back(s->scene());
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

int RayCaster::addMoving(std::shared_ptr<const RangeScene> shape, const Eigen::Isometry3d& X_WO) {
  if (!shape) throw std::invalid_argument("RayCaster: a null moving shape");
  // Embree here instances one level deep: a mesh, itself an instance, cannot move.
  if (shape->hasMeshes()) throw std::invalid_argument("RayCaster: a moving shape with a mesh");
  Impl& m = *impl_;
  if (m.moving_scene == nullptr) {
    m.device = embreeDevice();
    m.moving_scene = rtcNewScene(m.device.get());
    rtcSetSceneFlags(m.moving_scene, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m.moving_scene, RTC_BUILD_QUALITY_LOW);
    m.handles.push_back(m.moving_scene);
  }
  const unsigned id = static_cast<unsigned>(m.moving.size());
  RTCGeometry g = rtcNewGeometry(m.device.get(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(g, shape->scene());
  rtcAttachGeometryByID(m.moving_scene, g, id);
  rtcReleaseGeometry(g);
  m.moving.push_back({std::move(shape), X_WO});
  m.X_OW.push_back(X_WO.inverse());
  setPose(static_cast<int>(id), X_WO);
  throwIfEmbreeFailed(m.device.get(), "RayCaster");
  return static_cast<int>(id);
}

void RayCaster::setPose(int id, const Eigen::Isometry3d& X_WO) {
  Impl& m = *impl_;
  Impl::Moving& shape = m.moving.at(static_cast<std::size_t>(id));
  shape.X_WO = X_WO;
  m.X_OW[static_cast<std::size_t>(id)] = X_WO.inverse();
  RTCGeometry g = rtcGetGeometry(m.moving_scene, static_cast<unsigned>(id));
  const Eigen::Matrix<float, 3, 4> X = embreeTransform(X_WO);
  rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, X.data());
  rtcCommitGeometry(g);
  m.moved = true;
}

RayHit RayCaster::cast(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& dir_W,
                       double length_m) const {
  std::vector<RayHit> hits;
  cast(origin_W, std::vector<Eigen::Vector3d>{dir_W}, length_m, hits);
  return hits[0];
}

void RayCaster::cast(const Eigen::Vector3d& origin_W, const std::vector<Eigen::Vector3d>& dirs_W,
                     double length_m, std::vector<RayHit>& hits) const {
  const Impl& m = *impl_;
  const std::size_t n = dirs_W.size();
  hits.resize(n);
  m.user_range_m.resize(n);
  if (m.moved) {
    rtcCommitScene(m.moving_scene);
    throwIfEmbreeFailed(m.device.get(), "RayCaster");
    m.moved = false;
  }
  // The scenes in turn, each from the nearest hit the ones before it found.
  const std::vector<RTCScene>& scenes = m.handles;
  const unsigned moving_index =
      m.moving_scene != nullptr ? static_cast<unsigned>(scenes.size() - 1) : kNone;

  CastContext context;
  rtcInitIntersectContext(&context.rtc);
  context.rtc.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  context.origin_W = origin_W;
  context.dirs_W = dirs_W.data();
  context.length_m = length_m;
  context.user_range_m = m.user_range_m.data();
  // Embree's ray is one float ulp longer, so that a surface at length_m itself is not lost to
  // rounding; resolve() drops what the exact range puts beyond length_m.
  const float tfar = std::nextafter(static_cast<float>(length_m), INFINITY);
  const Eigen::Vector3f o = origin_W.cast<float>();

  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[kPacket];
  unsigned best_scene[kPacket];
  unsigned best_geom[kPacket];
  unsigned best_prim[kPacket];
  unsigned best_inst[kPacket];
  for (std::size_t base = 0; base < n; base += kPacket) {
    const unsigned count = static_cast<unsigned>(std::min<std::size_t>(kPacket, n - base));
    RTCRay16& ray = packet.ray;
    for (unsigned i = 0; i < kPacket; ++i) {
      const bool in = i < count;
      const Eigen::Vector3d& d = dirs_W[base + (in ? i : 0)];
      valid[i] = in ? -1 : 0;
      ray.org_x[i] = o.x();
      ray.org_y[i] = o.y();
      ray.org_z[i] = o.z();
      ray.tnear[i] = 0.0f;
      ray.dir_x[i] = static_cast<float>(d.x());
      ray.dir_y[i] = static_cast<float>(d.y());
      ray.dir_z[i] = static_cast<float>(d.z());
      ray.time[i] = 0.0f;
      ray.tfar[i] = tfar;
      ray.mask[i] = 0xFFFFFFFFu;
      ray.id[i] = static_cast<unsigned>(base + (in ? i : 0));
      ray.flags[i] = 0;
      best_scene[i] = kNone;
    }
    for (unsigned s = 0; s < scenes.size(); ++s) {
      for (unsigned i = 0; i < kPacket; ++i) {
        packet.hit.geomID[i] = kNone;
        packet.hit.instID[0][i] = kNone;
      }
      context.X_OW_of_instance = s == moving_index ? m.X_OW.data() : nullptr;
      rtcIntersect16(valid, scenes[s], &context.rtc, &packet);
      for (unsigned i = 0; i < count; ++i) {
        if (packet.hit.geomID[i] == kNone) continue;
        best_scene[i] = s;
        best_geom[i] = packet.hit.geomID[i];
        best_prim[i] = packet.hit.primID[i];
        best_inst[i] = packet.hit.instID[0][i];
      }
    }
    for (unsigned i = 0; i < count; ++i) {
      const std::size_t r = base + i;
      const unsigned s = best_scene[i];
      if (s == kNone) {
        hits[r] = {kInf, -1};
      } else if (s != moving_index) {
        hits[r] = m.scenes[s]->resolve(origin_W, dirs_W[r], length_m, best_geom[i], best_prim[i],
                                       best_inst[i], ray.tfar[i], m.user_range_m[r]);
      } else {
        const Eigen::Isometry3d& X_OW = m.X_OW[best_inst[i]];
        hits[r] = m.moving[best_inst[i]].shape->resolve(X_OW * origin_W, X_OW.linear() * dirs_W[r],
                                                        length_m, best_geom[i], best_prim[i], kNone,
                                                        ray.tfar[i], m.user_range_m[r]);
      }
    }
  }
}

int RayCaster::shapeCount() const {
  int n = static_cast<int>(impl_->moving.size());
  for (const auto& s : impl_->scenes) n += s->shapeCount();
  return n;
}

}  // namespace uavsim::sim
