#include "render/output_format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <vector>

#include "image/exr_io.h"
#include "image/image_io.h"
#include "util/errors.h"
#include "util/output_target.h"

namespace smoothrt {
namespace {

struct FormatRow {
  const char* extension;  // lower case, with the dot
  ImageFormat format;
  bool color;             // the colour image
  bool float_aovs;        // depth, normal, primid (and any later float AOV)
  bool all;               // every AOV with the colour, as channels of one file
};

// One row per output format.
constexpr FormatRow kFormats[] = {
    {".png", ImageFormat::Png, true, false, false},
    {".pfm", ImageFormat::Pfm, true, true, false},
    {".exr", ImageFormat::Exr, true, true, true},
};

bool holds(const FormatRow& row, Aov aov) {
  return aov == Aov::Color ? row.color : aov == Aov::All ? row.all : row.float_aovs;
}

// "a, b or c": the extensions of the formats that can hold `aov` (all of
// them when there is none).
std::string extensions_holding(std::optional<Aov> aov) {
  std::string list;
  std::size_t left = 0;
  for (const FormatRow& row : kFormats) left += !aov || holds(row, *aov);
  for (const FormatRow& row : kFormats) {
    if (aov && !holds(row, *aov)) continue;
    list += row.extension;
    --left;
    list += left > 1 ? ", " : left == 1 ? " or " : "";
  }
  return list;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

ImageFormat output_format(const std::string& path, Aov aov) {
  // A device or FIFO has no name to go by: the first format that holds it.
  if (resolve_output_target(path).special)
    for (const FormatRow& r : kFormats)
      if (holds(r, aov)) return r.format;
  const std::string ext = lower_extension(path);
  const FormatRow* row = nullptr;
  for (const FormatRow& r : kFormats)
    if (ext == r.extension) row = &r;
  if (!row)
    throw InputError(path, 0,
                     (ext.empty() ? std::string("the output name has no extension")
                                  : "unsupported output format '" + ext + "'") +
                         ": name the image " + extensions_holding(std::nullopt));
  if (!holds(*row, aov))
    throw InputError(path, 0,
                     std::string("a ") + row->extension + " file cannot hold " +
                         (aov == Aov::All ? std::string("every AOV (--aov all) in one file")
                                          : std::string("the ") + to_string(aov) +
                                                " AOV (float values)") +
                         "; name the output " + extensions_holding(aov));
  return row->format;
}

const char* to_string(ImageFormat format) {
  for (const FormatRow& r : kFormats)
    if (r.format == format) return r.extension + 1;
  return "";
}

void check_image_holds_aov(const std::string& bytes, ImageFormat format, Aov aov,
                           const std::string& name) {
  std::vector<std::string> want = aov_exr_channels(aov), have;
  auto refuse = [&](const std::string& holds) {
    throw InputError(name, 0,
                     "holds " + holds + ", not what a render of the AOV '" + to_string(aov) +
                         "' its placement record names writes");
  };
  switch (format) {
    case ImageFormat::Png: return;  // colour only, which output_format has checked
    case ImageFormat::Pfm: {
      int channels = 0;
      try {
        channels = decode_pfm(bytes).channels;
      } catch (const InputError& e) {
        throw InputError(name, 0, e.what());
      }
      if (channels != int(want.size())) refuse(std::to_string(channels) + " channel(s)");
      return;
    }
    case ImageFormat::Exr: {
      for (const ExrChannel& c : decode_exr(bytes, name).channels) have.push_back(c.name);
      std::sort(want.begin(), want.end());
      std::sort(have.begin(), have.end());
      if (want == have) return;
      std::string list;
      for (const std::string& n : have) list += (list.empty() ? "" : " ") + n;
      refuse("the channels " + list);
    }
  }
}

}  // namespace smoothrt
