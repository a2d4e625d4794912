#include "sim/physics/embree_mesh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/physics/embree_device.h"

namespace uavsim::sim {

EmbreeMesh::EmbreeMesh(const std::vector<Eigen::Vector3d>& vertices_O,
                       const std::vector<Eigen::Vector3i>& triangles, const std::string& owner)
    : vertices_O_(vertices_O), triangles_(triangles) {
  if (triangles.empty()) throw std::invalid_argument(owner + ": a mesh without triangles");
  for (const Eigen::Vector3d& v : vertices_O) {
    if (!v.allFinite()) throw std::invalid_argument(owner + ": a mesh vertex is not finite");
  }
  const int n = static_cast<int>(vertices_O.size());
  for (const Eigen::Vector3i& t : triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) {
      throw std::invalid_argument(owner + ": a triangle refers to a vertex the mesh lacks");
    }
  }
  const std::shared_ptr<RTCDeviceTy> device = embreeDevice();
  device_ = device;
  RTCGeometry geometry = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        vertices_O.size()));
  auto* index = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), triangles.size()));
  if (v == nullptr || index == nullptr) {
    rtcReleaseGeometry(geometry);
    throwIfEmbreeFailed(device.get(), owner.c_str());
    throw std::runtime_error(owner + ": Embree could not allocate the mesh");
  }
  for (std::size_t i = 0; i < vertices_O.size(); ++i) {
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(vertices_O[i][k]);
  }
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) index[3 * i + k] = static_cast<unsigned>(triangles[i][k]);
  }
  rtcCommitGeometry(geometry);
  scene_ = rtcNewScene(device.get());
  // Robust: no traversal shortcuts that trade accuracy for speed (a ray through a shared edge
  // must not slip between two triangles).
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  rtcAttachGeometryByID(scene_, geometry, 0);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
  try {
    throwIfEmbreeFailed(device.get(), owner.c_str());
  } catch (...) {
    rtcReleaseScene(scene_);
    throw;
  }
}

EmbreeMesh::~EmbreeMesh() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
}

double EmbreeMesh::planeRange(int index, const Eigen::Vector3d& o_O,
                              const Eigen::Vector3d& d_O) const {
  const Eigen::Vector3i& t = triangles_[static_cast<std::size_t>(index)];
  const Eigen::Vector3d& a = vertices_O_[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d n = (vertices_O_[static_cast<std::size_t>(t[1])] - a)
                                .cross(vertices_O_[static_cast<std::size_t>(t[2])] - a);
  const double along = n.dot(d_O);
  if (along == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return n.dot(a - o_O) / along;
}

}  // namespace uavsim::sim
