// The public API's rendering: `smoothrt render` of one frame into arrays.
#include <chrono>
#include <iostream>

#include "api/api_options.h"
#include "api/backend_factory.h"
#include "api/image_buffers.h"
#include "api/scene_handle.h"
#include "render/output_format.h"
#include "render/render_stats.h"
#include "util/atomic_file.h"

namespace smoothrt {

Image render(const Scene& scene, const RenderSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  api::check_backend(settings);
  const Aov aov = api::render_aov(settings.aov);
  SceneOverrides overrides = api::scene_overrides(settings);
  std::unique_ptr<TraceBackend> backend = create_backend(
      settings.backend, settings.device, settings.quiet, settings.gpu_math == "exact");
  overrides.check_size = scene_size_check(backend, settings.backend == "auto", settings.quiet);
  SceneStats stats;
  const PackedScene packed = build_scene(scene.desc().scene, overrides, stats);
  if (!settings.quiet)
    for (const std::string& w : stats.warnings) std::cerr << "smoothrt: warning: " << w << "\n";
  TraceOptions options;
  options.threads = settings.threads;
  options.progress = settings.progress;
  const TraceResult trace = backend->trace(packed, options);
  Image image = api::image_from_trace(trace, aov);
  image.backend = backend->name();
  image.device = backend->device_name();
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  image.stats_json =
      make_stats_json(image.backend, image.device, packed, stats, trace, total_ms).dump(2) + "\n";
  return image;
}

void save_image(const Image& image, const std::string& path, const std::string& aov_name) {
  const Aov aov = api::render_aov(aov_name);
  output_format(path, aov);  // the extension must hold the AOV: InputError before any work
  const TraceResult trace = api::trace_from_image(image);
  auto require = [&](bool present, const char* what) {
    if (!present)
      throw InputError(path, 0, std::string("the image has no ") + what +
                                    " (render it with aov \"" + aov_name + "\" or \"all\")");
  };
  const bool all = aov == Aov::All;
  if (all || aov == Aov::Color) require(!image.color.empty(), "color");
  if (all || aov == Aov::Depth) require(!image.depth.empty(), "depth");
  if (all || aov == Aov::Normal) require(!image.normal.empty(), "normal");
  if (all || aov == Aov::Primid) require(!image.primid.empty(), "primid");
  if (all || aov == Aov::Objid) require(!image.objid.empty(), "objid");
  write_file_atomically(path, encode_aov(trace, aov, path));
}

}  // namespace smoothrt
