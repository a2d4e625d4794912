#pragma once

#include <embree3/rtcore.h>

#include <memory>

namespace uavsim::sim {

// The process's Embree device (ray casting: EmbreeMesh, RangeScene, RayCaster), created on first
// use. Everything made on it holds a reference, so that the device is released after the last of
// them, static ones at exit included. Private to sim/physics.
std::shared_ptr<RTCDeviceTy> embreeDevice();

// Throws std::runtime_error "`what`: Embree error ..." when the calling thread's last Embree call
// on `device` failed (Embree keeps its error code per thread).
void throwIfEmbreeFailed(RTCDevice device, const char* what);

}  // namespace uavsim::sim
