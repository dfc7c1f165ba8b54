#include "embree_ref/embree_device.h"

#include <stdexcept>

namespace dacrt::embree_detail {

const char* error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised error code";
}

EmbreeDevice::EmbreeDevice(const std::string& config) {
  device_ = rtcNewDevice(config.c_str());
  if (!device_) {
    // No device, so no callback and no message: Embree keeps only a per-thread code (rtcore.cpp, process_error).
    throw std::runtime_error("embree: rtcNewDevice(\"" + config + "\") failed: " +
                             error_name(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::on_error, this);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::on_error(void* self, RTCError code, const char* message) {
  auto* device = static_cast<EmbreeDevice*>(self);
  std::lock_guard lock(device->mutex_);
  if (device->raised_.load(std::memory_order_relaxed)) return;  // keep the first: later ones are usually echoes
  device->code_ = code;
  device->message_ = message ? message : "";
  device->raised_.store(true, std::memory_order_release);
}

void EmbreeDevice::throw_if_error(const char* during) {
  if (!raised_.load(std::memory_order_acquire)) return;
  std::string text;
  {
    std::lock_guard lock(mutex_);
    text = std::string("embree: ") + during + ": " + error_name(code_) + ": " + message_;
  }
  clear_error();
  throw std::runtime_error(text);
}

void EmbreeDevice::clear_error() {
  {
    std::lock_guard lock(mutex_);
    raised_.store(false, std::memory_order_relaxed);
    code_ = RTC_ERROR_NONE;
    message_.clear();
  }
  // rtcGetDeviceError also keeps a per-thread code; clear it so a later check on this thread starts clean.
  rtcGetDeviceError(device_);
}

SceneHandle& SceneHandle::operator=(SceneHandle&& other) noexcept {
  if (this != &other) {
    reset();
    scene_ = other.scene_;
    other.scene_ = nullptr;
  }
  return *this;
}

void SceneHandle::reset() {
  if (scene_) rtcReleaseScene(scene_);
  scene_ = nullptr;
}

}  // namespace dacrt::embree_detail
