#include "api/image_buffers.h"

#include <cmath>

#include "util/errors.h"

namespace smoothrt::api {
namespace {

std::int32_t id_or_minus_one(std::uint32_t id) {
  return id == gpu::kNoPrim ? -1 : std::int32_t(id);
}

std::uint32_t id_from(std::int32_t id) { return id < 0 ? gpu::kNoPrim : std::uint32_t(id); }

}  // namespace

Image image_from_trace(const TraceResult& trace, Aov aov, std::uint32_t frame_height) {
  Image out;
  out.width = trace.width;
  out.height = trace.height;
  out.first_row = trace.y0;
  out.frame_height = frame_height;
  const bool all = aov == Aov::All;
  if (all || aov == Aov::Color) out.color = aov_values(trace, Aov::Color);
  if (all || aov == Aov::Depth) out.depth = aov_values(trace, Aov::Depth);
  if (all || aov == Aov::Normal) out.normal = aov_values(trace, Aov::Normal);
  if (all || aov == Aov::Primid) {
    out.primid.reserve(trace.pixels.size());
    for (const gpu::PixelOut& p : trace.pixels) out.primid.push_back(id_or_minus_one(p.primid));
  }
  if (all || aov == Aov::Objid) {
    out.objid.reserve(trace.pixels.size());
    for (const gpu::PixelOut& p : trace.pixels) out.objid.push_back(id_or_minus_one(p.objid));
  }
  return out;
}

TraceResult trace_from_image(const Image& image) {
  const std::size_t n = std::size_t(image.width) * image.height;
  auto check = [n](const auto& values, std::size_t per_pixel, const char* name) {
    if (!values.empty() && values.size() != n * per_pixel)
      throw InputError(std::string("image: ") + name + " holds " + std::to_string(values.size()) +
                       " values, not " + std::to_string(n * per_pixel));
  };
  check(image.color, 3, "color");
  check(image.depth, 1, "depth");
  check(image.normal, 3, "normal");
  check(image.primid, 1, "primid");
  check(image.objid, 1, "objid");
  TraceResult out;
  out.width = image.width;
  out.height = image.height;
  out.y0 = image.first_row;
  out.pixels.assign(n, gpu::PixelOut{});
  for (std::size_t i = 0; i < n; ++i) {
    gpu::PixelOut& p = out.pixels[i];
    if (!image.color.empty())
      p.color = {image.color[3 * i], image.color[3 * i + 1], image.color[3 * i + 2]};
    if (!image.normal.empty())
      p.normal = {image.normal[3 * i], image.normal[3 * i + 1], image.normal[3 * i + 2]};
    p.depth = image.depth.empty() ? 0.0f : image.depth[i];
    // The encoders tell a miss by its primid: without the ids (a depth or
    // normal render) a pixel hit where its depth is finite.
    const bool hit = image.depth.empty() || !std::isinf(p.depth);
    p.primid = !image.primid.empty() ? id_from(image.primid[i]) : hit ? 0u : gpu::kNoPrim;
    p.objid = image.objid.empty() ? gpu::kNoPrim : id_from(image.objid[i]);
  }
  return out;
}

}  // namespace smoothrt::api
