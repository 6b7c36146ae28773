#include "render/aov.h"

#include <limits>

#include "image/exr_io.h"
#include "image/image_io.h"
#include "render/output_format.h"

namespace smoothrt {

namespace {

struct AovName {
  Aov aov;
  const char* name;
  // The EXR channel names of its channels, in interleaved order (SPEC
  // section 8); colour is the one stored as half.
  std::vector<const char*> exr_channels;
};

// The one list of AOVs: names for --aov, parse_aov and to_string, and the
// channels each has.
const AovName kAovNames[] = {
    {Aov::Color, "color", {"R", "G", "B"}},
    {Aov::Depth, "depth", {"Z"}},
    {Aov::Normal, "normal", {"N.X", "N.Y", "N.Z"}},
    {Aov::Primid, "primid", {"primid"}},
    {Aov::Objid, "objid", {"objid"}},
    {Aov::All, "all", {}},
};

const AovName& entry(Aov aov) {
  for (const AovName& a : kAovNames)
    if (aov == a.aov) return a;
  return kAovNames[0];
}

float index_or_minus_one(std::uint32_t index) {
  return index == gpu::kNoPrim ? -1.0f : float(index);
}

// The EXR channels of one single AOV, de-interleaved.
void add_exr_channels(std::vector<ExrChannel>& out, const TraceResult& r, Aov aov) {
  const std::vector<float> values = aov_values(r, aov);
  const std::vector<const char*>& names = entry(aov).exr_channels;
  const std::size_t stride = names.size();
  for (std::size_t c = 0; c < stride; ++c) {
    ExrChannel channel{names[c], aov == Aov::Color, {}};
    channel.values.reserve(r.pixels.size());
    for (std::size_t i = c; i < values.size(); i += stride) channel.values.push_back(values[i]);
    out.push_back(std::move(channel));
  }
}

}  // namespace

const std::vector<std::string>& aov_names(bool with_all) {
  static const auto list = [](bool all) {
    std::vector<std::string> out;
    for (const AovName& a : kAovNames)
      if (all || a.aov != Aov::All) out.emplace_back(a.name);
    return out;
  };
  static const std::vector<std::string> single = list(false), every = list(true);
  return with_all ? every : single;
}

std::optional<Aov> parse_aov(const std::string& name) {
  for (const AovName& a : kAovNames)
    if (name == a.name) return a.aov;
  return std::nullopt;
}

const char* to_string(Aov aov) { return entry(aov).name; }

bool primary_rays_only(Aov aov) { return aov != Aov::Color && aov != Aov::All; }

int aov_channel_count(Aov aov) { return int(entry(aov).exr_channels.size()); }

std::vector<std::string> aov_exr_channels(Aov aov) {
  std::vector<std::string> names;
  for (const AovName& a : kAovNames)
    if (a.aov != Aov::All && (aov == Aov::All || aov == a.aov))
      names.insert(names.end(), a.exr_channels.begin(), a.exr_channels.end());
  return names;
}

std::vector<glm::vec3> color_buffer(const TraceResult& result) {
  std::vector<glm::vec3> rgb(result.pixels.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = result.pixels[i].color;
  return rgb;
}

std::vector<float> aov_values(const TraceResult& r, Aov aov) {
  std::vector<float> values;
  values.reserve(r.pixels.size() * std::size_t(aov_channel_count(aov)));
  for (const gpu::PixelOut& p : r.pixels) switch (aov) {
      case Aov::Color: values.insert(values.end(), {p.color.x, p.color.y, p.color.z}); break;
      case Aov::Depth:
        values.push_back(p.primid == gpu::kNoPrim ? std::numeric_limits<float>::infinity()
                                                  : p.depth);
        break;
      case Aov::Normal: values.insert(values.end(), {p.normal.x, p.normal.y, p.normal.z}); break;
      case Aov::Primid: values.push_back(index_or_minus_one(p.primid)); break;
      case Aov::Objid: values.push_back(index_or_minus_one(p.objid)); break;
      case Aov::All: break;  // not one AOV: encode_aov writes each
    }
  return values;
}

std::string encode_aov(const TraceResult& r, Aov aov, const std::string& path) {
  const ImageFormat format = output_format(path, aov);  // refuses a name that cannot hold it
  switch (format) {
    case ImageFormat::Png: return encode_png(r.width, r.height, color_buffer(r));
    case ImageFormat::Pfm:
      return encode_pfm(r.width, r.height, aov_channel_count(aov), aov_values(r, aov));
    case ImageFormat::Exr: {
      std::vector<ExrChannel> channels;
      for (const AovName& a : kAovNames)
        if (a.aov != Aov::All && (aov == Aov::All || aov == a.aov))
          add_exr_channels(channels, r, a.aov);
      return encode_exr(r.width, r.height, channels);
    }
  }
  return {};
}

}  // namespace smoothrt
