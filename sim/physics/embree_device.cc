#include "sim/physics/embree_device.h"

#include <mutex>
#include <stdexcept>
#include <string>

namespace uavsim::sim {
namespace {

const char* errorName(RTCError e) {
  switch (e) {
    case RTC_ERROR_NONE:
      return "none";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown";
  }
}

}  // namespace

std::shared_ptr<RTCDeviceTy> embreeDevice() {
  static std::mutex mutex;
  static std::shared_ptr<RTCDeviceTy> device;
  std::lock_guard lock(mutex);
  if (!device) {
    RTCDevice raw = rtcNewDevice(nullptr);
    if (raw == nullptr) {
      throw std::runtime_error(std::string("Embree: cannot create a device: ") +
                               errorName(rtcGetDeviceError(nullptr)));
    }
    device = std::shared_ptr<RTCDeviceTy>(raw, [](RTCDevice d) { rtcReleaseDevice(d); });
  }
  return device;
}

void throwIfEmbreeFailed(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string(what) + ": Embree error: " + errorName(e));
  }
}

}  // namespace uavsim::sim
