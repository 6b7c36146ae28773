#include "render/aov.h"

#include <limits>

#include "image/image_io.h"
#include "render/output_format.h"

namespace smoothrt {

namespace {

struct AovName {
  Aov aov;
  const char* name;
};

// The one list of AOVs: names for --aov, parse_aov and to_string.
constexpr AovName kAovNames[] = {
    {Aov::Color, "color"},   {Aov::Depth, "depth"}, {Aov::Normal, "normal"},
    {Aov::Primid, "primid"}, {Aov::Objid, "objid"}};

}  // namespace

const std::vector<std::string>& aov_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const AovName& a : kAovNames) out.emplace_back(a.name);
    return out;
  }();
  return names;
}

std::optional<Aov> parse_aov(const std::string& name) {
  for (const AovName& a : kAovNames)
    if (name == a.name) return a.aov;
  return std::nullopt;
}

const char* to_string(Aov aov) {
  for (const AovName& a : kAovNames)
    if (aov == a.aov) return a.name;
  return "color";
}

std::vector<glm::vec3> color_buffer(const TraceResult& result) {
  std::vector<glm::vec3> rgb(result.pixels.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = result.pixels[i].color;
  return rgb;
}

std::string encode_aov(const TraceResult& r, Aov aov, const std::string& path) {
  const std::size_t n = r.pixels.size();
  const ImageFormat format = output_format(path, aov);  // refuses a name that cannot hold it
  std::vector<float> values;
  switch (aov) {
    case Aov::Color:
      if (format == ImageFormat::Png) return encode_png(r.width, r.height, color_buffer(r));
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
