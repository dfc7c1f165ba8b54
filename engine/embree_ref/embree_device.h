#pragma once
// RAII owners of Embree handles, and the bridge from Embree's error callback to C++ exceptions. Private to
// engine/embree_ref: only its .cpp files include this header (and through it embree3/rtcore.h).
//
// Embree reports errors through a C callback, often from inside a rtc* call on a worker thread (Embree's
// RTC_CATCH_BEGIN/END in kernels/common/rtcore.h). Throwing through that C boundary is not allowed, so the callback
// only records the first error and our methods rethrow it once the rtc* call has returned.

#include <embree3/rtcore.h>

#include <atomic>
#include <mutex>
#include <string>

namespace dacrt::embree_detail {

class EmbreeDevice {
 public:
  /// rtcNewDevice(config); throws std::runtime_error naming the config when Embree refuses it.
  explicit EmbreeDevice(const std::string& config);
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  /// Throws std::runtime_error("embree: <during>: <code>: <Embree's message>") if Embree reported an error since
  /// the last check, and clears it. Cheap when there is none (one relaxed atomic load).
  void throw_if_error(const char* during);
  /// Forgets any recorded error: for a call the caller cancelled, whose RTC_ERROR_CANCELLED is no failure.
  void clear_error();

 private:
  static void on_error(void* self, RTCError code, const char* message);

  RTCDevice device_ = nullptr;
  std::atomic<bool> raised_{false};
  std::mutex mutex_;  // guards the two fields below: errors may arrive from several worker threads at once
  RTCError code_ = RTC_ERROR_NONE;
  std::string message_;
};

/// Owns one reference to an RTCScene.
class SceneHandle {
 public:
  SceneHandle() = default;
  explicit SceneHandle(RTCScene scene) : scene_(scene) {}
  ~SceneHandle() { reset(); }
  SceneHandle(SceneHandle&& other) noexcept : scene_(other.scene_) { other.scene_ = nullptr; }
  SceneHandle& operator=(SceneHandle&& other) noexcept;
  SceneHandle(const SceneHandle&) = delete;
  SceneHandle& operator=(const SceneHandle&) = delete;

  RTCScene get() const { return scene_; }
  void reset();

 private:
  RTCScene scene_ = nullptr;
};

/// Owns one reference to an RTCGeometry (until it is attached and released).
class GeometryHandle {
 public:
  explicit GeometryHandle(RTCGeometry geometry) : geometry_(geometry) {}
  ~GeometryHandle() {
    if (geometry_) rtcReleaseGeometry(geometry_);
  }
  GeometryHandle(const GeometryHandle&) = delete;
  GeometryHandle& operator=(const GeometryHandle&) = delete;

  RTCGeometry get() const { return geometry_; }

 private:
  RTCGeometry geometry_ = nullptr;
};

const char* error_name(RTCError code);

}  // namespace dacrt::embree_detail
