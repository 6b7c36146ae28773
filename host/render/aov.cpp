#include "render/aov.h"

#include <limits>

#include "image/image_io.h"

namespace smoothrt {

std::optional<Aov> parse_aov(const std::string& name) {
  if (name == "color") return Aov::Color;
  if (name == "depth") return Aov::Depth;
  if (name == "normal") return Aov::Normal;
  if (name == "primid") return Aov::Primid;
  if (name == "objid") return Aov::Objid;
  return std::nullopt;
}

const char* to_string(Aov aov) {
  switch (aov) {
    case Aov::Color: return "color";
    case Aov::Depth: return "depth";
    case Aov::Normal: return "normal";
    case Aov::Primid: return "primid";
    case Aov::Objid: return "objid";
  }
  return "color";
}

std::vector<glm::vec3> color_buffer(const TraceResult& result) {
  std::vector<glm::vec3> rgb(result.pixels.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = result.pixels[i].color;
  return rgb;
}

namespace {

bool ends_with_pfm(const std::string& path) {
  return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".pfm") == 0 ||
                              path.compare(path.size() - 4, 4, ".PFM") == 0);
}

}  // namespace

std::string encode_aov(const TraceResult& r, Aov aov, const std::string& path) {
  const std::size_t n = r.pixels.size();
  std::vector<float> values;
  switch (aov) {
    case Aov::Color:
      if (!ends_with_pfm(path)) return encode_png(r.width, r.height, color_buffer(r));
      values.reserve(n * 3);
      for (const auto& p : r.pixels) values.insert(values.end(), {p.color.x, p.color.y, p.color.z});
      return encode_pfm(r.width, r.height, 3, values);
    case Aov::Depth:
      values.reserve(n);
      for (const auto& p : r.pixels)
        values.push_back(p.primid == gpu::kNoPrim ? std::numeric_limits<float>::infinity()
                                                  : p.depth);
      return encode_pfm(r.width, r.height, 1, values);
    case Aov::Normal:
      values.reserve(n * 3);
      for (const auto& p : r.pixels)
        values.insert(values.end(), {p.normal.x, p.normal.y, p.normal.z});
      return encode_pfm(r.width, r.height, 3, values);
    case Aov::Primid:
      values.reserve(n);
      for (const auto& p : r.pixels)
        values.push_back(p.primid == gpu::kNoPrim ? -1.0f : float(p.primid));
      return encode_pfm(r.width, r.height, 1, values);
    case Aov::Objid:
      values.reserve(n);
      for (const auto& p : r.pixels)
        values.push_back(p.objid == gpu::kNoPrim ? -1.0f : float(p.objid));
      return encode_pfm(r.width, r.height, 1, values);
  }
  return {};
}

}  // namespace smoothrt
