// Embree's device, scene and BVH handles, released on every way out of a
// scope (a thrown check included) rather than by a release beside each throw.
#pragma once

#include <embree3/rtcore.h>

#include <memory>

namespace smoothrt::benchmarks {

struct EmbreeRelease {
  void operator()(RTCDevice device) const { rtcReleaseDevice(device); }
  void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
  void operator()(RTCBVH bvh) const { rtcReleaseBVH(bvh); }
};
using EmbreeDevice = std::unique_ptr<RTCDeviceTy, EmbreeRelease>;
using EmbreeScene = std::unique_ptr<RTCSceneTy, EmbreeRelease>;
using EmbreeBvh = std::unique_ptr<RTCBVHTy, EmbreeRelease>;

}  // namespace smoothrt::benchmarks
