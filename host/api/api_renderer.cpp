// The public API's Renderer: one scene built once on one backend, and the
// frames (or bands of frames) of it, with their summed statistics. This is
// `smoothrt render`'s whole path: the CLI only names files and prints.
#include <chrono>
#include <mutex>
#include <iostream>

#include "api/api_options.h"
#include "api/backend_factory.h"
#include "api/frame_views.h"
#include "api/image_buffers.h"
#include "api/part_files.h"
#include "api/scene_handle.h"
#include "image/part_record.h"
#include "render/output_format.h"
#include "render/overlay.h"
#include "render/render_stats.h"
#include "render/tiling.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#ifdef SMOOTHRT_HAVE_VULKAN
#include "vulkan/vulkan_backend.h"
#endif

namespace smoothrt {

namespace {

// The overlay over a band: drawn on the band placed in an empty frame, so
// that every pixel of the band gets what it gets in the whole frame (a line
// sample writes only its own pixel, tested against that pixel's depth).
std::vector<glm::vec3> overlay_colors(const TraceResult& band, const gpu::FrameParams& frame,
                                      std::span<const Segment> lines, OverlayKind kind) {
  const OverlayStyle style = default_overlay_style(kind);
  if (band.y0 == 0 && band.height == frame.height)
    return draw_overlay(band, frame, lines, style);
  TraceResult whole = band;
  whole.y0 = 0;
  whole.height = frame.height;
  whole.pixels.assign(std::size_t(frame.width) * frame.height, gpu::PixelOut{});
  std::copy(band.pixels.begin(), band.pixels.end(),
            whole.pixels.begin() + std::ptrdiff_t(band.y0) * frame.width);
  const std::vector<glm::vec3> shown = draw_overlay(whole, frame, lines, style);
  const auto first = shown.begin() + std::ptrdiff_t(band.y0) * frame.width;
  return {first, first + std::ptrdiff_t(band.pixels.size())};
}

// The overlay asked for: only over the colour image.
OverlayKind overlay_kind(const std::string& name, Aov aov, const std::string& aov_name) {
  const std::optional<OverlayKind> kind = parse_overlay(name);
  if (!kind) throw InputError("overlay: '" + name + "' is not one of none | edges | control");
  if (*kind != OverlayKind::None && aov != Aov::Color)
    throw InputError("--overlay draws over the colour image; it cannot go with --aov " +
                     aov_name);
  return *kind;
}

std::vector<std::string> caveats_of([[maybe_unused]] const TraceBackend& backend) {
#ifdef SMOOTHRT_HAVE_VULKAN
  if (const std::optional<VulkanMathReport> report = vulkan_math_report(backend))
    return report->bit_identity_caveats;
#endif
  return {};
}

}  // namespace

void check_render_settings(const RenderSettings& settings) {
  api::check_backend(settings);
  (void)overlay_kind(settings.overlay, api::render_aov(settings.aov), settings.aov);
  if (settings.tile) (void)parse_tile(*settings.tile);
  (void)api::orbit_view(settings.camera);
  (void)api::scene_overrides(settings);
}

struct Renderer::State {
  std::chrono::steady_clock::time_point start;
  RenderSettings settings;
  Aov aov = Aov::All;
  OverlayKind overlay = OverlayKind::None;
  std::optional<TileIndex> tile;
  SceneOverrides overrides;  // the settings' values for every object
  std::optional<RowBand> band;
  std::unique_ptr<TraceBackend> backend;
  std::string backend_name, device_name;
  std::vector<std::string> caveats;
  api::FrameViews views;
  SceneStats stats;
  PackedScene scene;
  TraceResult totals;  // rays and times of every frame so far
  // One frame at a time: a frame sets the shared scene's camera, and the
  // backend's buffers are one set. Callers on several threads (Python's
  // threads share a Renderer freely) wait their turn.
  mutable std::mutex busy;

  State(const Scene& s, const RenderSettings& r)
      : start(std::chrono::steady_clock::now()),
        settings(r),
        aov((api::check_backend(r), api::render_aov(r.aov))),
        overlay(overlay_kind(r.overlay, aov, r.aov)),
        tile(r.tile ? std::optional(parse_tile(*r.tile)) : std::nullopt),
        overrides(api::scene_overrides(r)),
        views(r.camera, s.desc().scene) {}
};

Renderer::Renderer(const Scene& scene, const RenderSettings& settings)
    : state_(std::make_unique<State>(scene, settings)) {
  State& s = *state_;
  s.overrides.overlay = s.overlay;
  s.overrides.stage = settings.stage;
  s.backend = create_backend(settings.backend, settings.device, settings.quiet,
                             settings.gpu_math == "exact");
  s.overrides.check_size = scene_size_check(s.backend, settings.backend == "auto", settings.quiet);
  const SceneDesc& desc = scene.desc().scene;
  s.views.check_vfov(desc, s.overrides.height.value_or(desc.image.height));
  s.scene = build_scene(desc, s.overrides, s.stats);
  if (s.tile) s.band = tile_rows(*s.tile, s.scene.frame.height);
  s.backend_name = s.backend->name();
  s.device_name = s.backend->device_name();
  s.caveats = caveats_of(*s.backend);
}

Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

std::uint32_t Renderer::frame_count() const { return state_->views.count(); }
const std::string& Renderer::backend() const { return state_->backend_name; }
const std::string& Renderer::device() const { return state_->device_name; }
const std::vector<std::string>& Renderer::bit_identity_caveats() const { return state_->caveats; }
const std::vector<std::string>& Renderer::warnings() const { return state_->stats.warnings; }

Image Renderer::render(std::uint32_t frame) {
  State& s = *state_;
  const std::lock_guard<std::mutex> one_at_a_time(s.busy);
  if (frame >= s.views.count())
    throw InputError("frame " + std::to_string(frame) + ": the render has frames 0 to " +
                     std::to_string(s.views.count() - 1));
  s.views.apply(frame, s.scene, s.stats);
  TraceOptions options;
  options.threads = s.settings.threads;
  options.rows = s.band;
  options.progress = s.settings.progress;
  TraceResult trace = s.backend->trace(s.scene, options);
  if (s.overlay != OverlayKind::None) {
    const std::vector<glm::vec3> shown =
        overlay_colors(trace, s.scene.frame, s.stats.overlay_lines, s.overlay);
    for (std::size_t p = 0; p < shown.size(); ++p) trace.pixels[p].color = shown[p];
  }
  s.totals.rays += trace.rays;
  s.totals.primary_rays += trace.primary_rays;
  s.totals.upload_ms += trace.upload_ms;
  s.totals.trace_ms += trace.trace_ms;

  Image image = api::image_from_trace(trace, s.aov, s.scene.frame.height);
  image.frame = frame;
  image.backend = s.backend_name;
  image.device = s.device_name;
  return image;
}

void Renderer::save_part(const Image& image, const std::string& path,
                         const std::string& render_hash) const {
  const State& s = *state_;
  const std::lock_guard<std::mutex> one_at_a_time(s.busy);
  const RowBand rows = s.band.value_or(RowBand{0, s.scene.frame.height});
  if (image.width != s.scene.frame.width || image.first_row != rows.y0 ||
      image.height != rows.rows() || image.frame >= s.views.count())
    throw InputError(path, 0,
                     "save_part: the image is not a frame or band of this render (rows " +
                         std::to_string(image.first_row) + " to " +
                         std::to_string(image.first_row + image.height) + ", " +
                         std::to_string(image.width) + " wide)");
  PartRecord r;
  r.version = SMOOTHRT_VERSION;
  r.binary = api::binary_digest();
  r.render_hash = render_hash;
  r.tile = s.tile.value_or(TileIndex{});
  r.rows = rows;
  r.width = s.scene.frame.width;
  r.height = s.scene.frame.height;
  if (s.views.turntable()) r.frame = image.frame;
  r.aov = to_string(s.aov);
  r.format = to_string(output_format(path, s.aov));
  r.backend = s.backend_name;
  r.device = s.device_name;
  r.gpu_math = s.backend_name == "vulkan" ? s.settings.gpu_math : "";  // the CPU has one
  r.caveats = s.caveats;
  save_image(image, path, s.settings.aov);
  write_file_atomically(part_record_path(path), encode_part_record(r));
}

std::string Renderer::stats_json() const {
  const State& s = *state_;
  const std::lock_guard<std::mutex> one_at_a_time(s.busy);
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s.start)
          .count();
  nlohmann::json j =
      make_stats_json(s.backend_name, s.device_name, s.scene, s.stats, s.totals, total_ms);
  if (s.views.turntable()) j["frames"] = s.views.count();
  if (s.band) {
    j["tile"] = {s.tile->index, s.tile->count};
    j["rows"] = {s.band->y0, s.band->y1};
  }
  return j.dump(2) + "\n";
}

Image render(const Scene& scene, const RenderSettings& settings) {
  Renderer renderer(scene, settings);
  if (!settings.quiet)
    for (const std::string& w : renderer.warnings()) std::cerr << "smoothrt: warning: " << w << "\n";
  Image image = renderer.render(0);
  image.stats_json = renderer.stats_json();
  return image;
}

}  // namespace smoothrt
