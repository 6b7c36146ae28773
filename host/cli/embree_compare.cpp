#include "cli/embree_compare.h"

#include <embree3/rtcore.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "cpu_ref/kernel_prelude.h"
#include "util/errors.h"

namespace smoothrt::cli {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

unsigned thread_count(unsigned requested) {
  const unsigned hw = std::thread::hardware_concurrency();
  return requested > 0 ? requested : (hw > 0 ? hw : 1);
}

// Calls trace(i) for every ray i in [0, count), in batches of 256 taken by
// `threads` threads in turn; the fastest of `repeat` runs, in ms.
template <class Trace>
double best_parallel_ms(std::size_t count, unsigned threads, unsigned repeat, Trace&& trace) {
  double best = 1e300;
  for (unsigned rep = 0; rep < std::max(repeat, 1u); ++rep) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t begin = next.fetch_add(256); begin < count; begin = next.fetch_add(256)) {
        const std::size_t end = std::min(begin + 256, count);
        for (std::size_t i = begin; i < end; ++i) trace(i);
      }
    };
    const auto start = Clock::now();
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    best = std::min(best, ms_since(start));
  }
  return best;
}

}  // namespace

EmbreeFigures run_embree_comparison(const PackedScene& scene, unsigned threads, unsigned repeat) {
  const unsigned n_threads = thread_count(threads);
  const std::string config = "threads=" + std::to_string(n_threads);
  RTCDevice device = rtcNewDevice(config.c_str());
  if (!device) throw RuntimeError("Embree: rtcNewDevice failed");
  EmbreeFigures figures;

  // The same triangles: three vertices each, straight from v0 + edges.
  const std::size_t tris = scene.tri_geom.size();
  RTCScene rtc_scene = rtcNewScene(device);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * tris + 1));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), tris));
  for (std::size_t t = 0; t < tris; ++t) {
    const gpu::TriGeom& g = scene.tri_geom[t];
    const glm::vec3 p[3] = {g.v0, g.v0 + g.e1, g.v0 + g.e2};
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) vertices[9 * t + 3 * c + k] = p[c][k];
      indices[3 * t + c] = unsigned(3 * t + c);
    }
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(rtc_scene, geometry);
  rtcReleaseGeometry(geometry);
  const auto build_start = Clock::now();
  rtcCommitScene(rtc_scene);
  figures.build_ms = ms_since(build_start);

  // Our primary rays, from the kernel itself.
  const gpu::FrameParams& frame = scene.frame;
  const kernel::KernelContext ctx{scene.nodes.data(),     scene.tri_geom.data(),
                                  scene.tri_shade.data(), scene.materials.data(),
                                  scene.lights.data(),    scene.samples.data(),
                                  frame};
  const std::size_t pixels = std::size_t(frame.width) * frame.height;
  std::vector<kernel::Ray> rays(pixels);
  std::vector<std::uint32_t> ours(pixels), theirs(pixels);
  for (std::uint32_t y = 0; y < frame.height; ++y)
    for (std::uint32_t x = 0; x < frame.width; ++x) {
      const glm::vec2 o = scene.samples[0];
      rays[std::size_t(y) * frame.width + x] =
          kernel::camera_ray(frame, float(x) + o.x, float(y) + o.y);
    }

  // Both on the same rays, threads and batches: our kernel's closest hit
  // (the ray generation and shading of a render left out, as for Embree)...
  figures.our_kernel_trace_ms = best_parallel_ms(pixels, n_threads, repeat, [&](std::size_t i) {
    ours[i] = kernel::trace_closest(ctx, rays[i], kernel::kFar).tri;
  });
  // ... and rtcIntersect1 (a context per call: Embree may write into it).
  figures.trace_ms = best_parallel_ms(pixels, n_threads, repeat, [&](std::size_t i) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = rays[i].origin.x;
    rh.ray.org_y = rays[i].origin.y;
    rh.ray.org_z = rays[i].origin.z;
    rh.ray.dir_x = rays[i].dir.x;
    rh.ray.dir_y = rays[i].dir.y;
    rh.ray.dir_z = rays[i].dir.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = kernel::kFar;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtc_scene, &context, &rh);
    theirs[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? gpu::kNoPrim : rh.hit.primID;
  });
  std::size_t agree = 0;
  for (std::size_t i = 0; i < pixels; ++i) agree += ours[i] == theirs[i];
  figures.hit_agreement = pixels ? double(agree) / double(pixels) : 1.0;
  figures.mrays_per_s = figures.trace_ms > 0 ? double(pixels) / figures.trace_ms / 1000.0 : 0.0;
  figures.our_kernel_mrays_per_s =
      figures.our_kernel_trace_ms > 0 ? double(pixels) / figures.our_kernel_trace_ms / 1000.0 : 0.0;
  rtcReleaseScene(rtc_scene);
  rtcReleaseDevice(device);
  add_embree_builder_figures(scene, threads, repeat, figures);
  return figures;
}

}  // namespace smoothrt::cli
