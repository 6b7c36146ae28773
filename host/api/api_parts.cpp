// The public API's split renders: a part written with its placement record,
// and `smoothrt stitch`'s joining of the parts (SPEC section 8).
#include <dlfcn.h>
#include <link.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "api/part_files.h"
#include "image/band_join.h"
#include "image/part_record.h"
#include "render/aov.h"
#include "render/output_format.h"
#include "render/tiling.h"
#include "smoothrt/smoothrt.h"
#include "util/atomic_file.h"
#include "util/digest.h"
#include "util/errors.h"
#include "util/file_overlap.h"
#include "util/input_file.h"

namespace smoothrt {

namespace {

struct Part {
  std::string path;
  PartRecord record;
};

std::string frame_text(const std::optional<std::uint32_t>& frame) {
  return frame ? "frame " + std::to_string(*frame) : "no frame of a turntable";
}

// The first part is the measure: every other must come from the same
// render (binary, scene, settings) and hold the same kind of image.
void check_same_render(const Part& first, const Part& p) {
  const PartRecord &a = first.record, &b = p.record;
  auto refuse = [&](const std::string& what, const std::string& mine, const std::string& theirs) {
    throw InputError(p.path, 0,
                     "not a part of the same render as " + first.path + ": " + what +
                         (what.empty() ? "" : " ") + theirs + " here, " + mine + " there");
  };
  if (b.version != a.version || b.binary != a.binary)
    refuse("rendered by smoothrt", a.version + " (binary " + a.binary + ")",
           b.version + " (binary " + b.binary + ")");
  if (b.render_hash != a.render_hash)
    refuse("the scene files or render options differ: render hash", a.render_hash, b.render_hash);
  if (b.width != a.width || b.height != a.height)
    refuse("image size", std::to_string(a.width) + "x" + std::to_string(a.height),
           std::to_string(b.width) + "x" + std::to_string(b.height));
  if (b.tile.count != a.tile.count)
    refuse("bands", std::to_string(a.tile.count), std::to_string(b.tile.count));
  if (b.frame != a.frame) refuse("", frame_text(a.frame), frame_text(b.frame));
  if (b.aov != a.aov) refuse("--aov", a.aov, b.aov);
  if (b.format != a.format) refuse("format", a.format, b.format);
}

// The parts in band order; refuses a band given twice or missing (naming
// the first few missing: N comes from a file and may be huge).
std::vector<const Part*> in_band_order(const std::vector<Part>& parts) {
  const std::uint32_t n = parts.front().record.tile.count;
  std::map<std::uint32_t, const Part*> bands;
  for (const Part& p : parts) {
    const auto [at, fresh] = bands.emplace(p.record.tile.index, &p);
    if (!fresh)
      throw InputError(p.path, 0,
                       "tile " + std::to_string(p.record.tile.index) + "/" + std::to_string(n) +
                           " is given twice: here and in " + at->second->path);
  }
  if (bands.size() < n) {
    std::string missing;
    std::uint32_t listed = 0;
    for (std::uint32_t k = 0; k < n && listed < 10; ++k)
      if (!bands.count(k)) missing += (listed++ ? ", " : "") + std::to_string(k);
    const std::size_t count = n - bands.size();
    throw InputError(std::to_string(count) + " of the " + std::to_string(n) +
                     " tiles are missing: " + missing + (count > listed ? ", ..." : "") +
                     " (render them with --tile K/" + std::to_string(n) + ")");
  }
  std::vector<const Part*> ordered;
  for (const auto& band : bands) ordered.push_back(band.second);
  return ordered;
}

// Parts traced by different engines join only where each engine promises
// the CPU reference's bits (the conformance verdict each part records).
void check_engines(const std::vector<Part>& parts) {
  std::map<std::string, const Part*> engines;  // "backend on device (gpu math)" -> a part
  for (const Part& p : parts) {
    const PartRecord& r = p.record;
    std::string engine = r.backend + " on " + r.device;
    if (!r.gpu_math.empty()) engine += " with --gpu-math " + r.gpu_math;
    engines.emplace(engine, &p);
  }
  if (engines.size() < 2) return;
  std::string all;
  for (const auto& engine : engines) all += (all.empty() ? "" : "; ") + engine.first;
  for (const auto& [engine, p] : engines) {
    if (p->record.caveats.empty()) continue;
    std::string why;
    for (const std::string& c : p->record.caveats) why += "; " + c;
    throw InputError(p->path, 0,
                     "the parts were traced by different engines (" + all + ") and " + engine +
                         " does not promise the CPU reference's bits" + why +
                         ". Render every part on one engine, or on engines that conform "
                         "exactly");
  }
}

std::string join(ImageFormat format, Aov aov, std::uint32_t width,
                 const std::vector<const Part*>& bands) {
  std::vector<ImageBand> images;
  for (const Part* p : bands)
    images.push_back({p->path, read_input_file(p->path), p->record.rows.rows()});
  // The first band as its record says; the join holds every other to it.
  check_image_holds_aov(images.front().bytes, format, aov, images.front().name);
  switch (format) {
    case ImageFormat::Png: return join_png_bands(width, images);
    case ImageFormat::Pfm: return join_pfm_bands(width, images);
    case ImageFormat::Exr: return join_exr_bands(width, images);
  }
  return {};
}

// The file this code was loaded from: libsmoothrt.so where the library is
// shared (the Python module, a program linking it), else the program that
// holds it (the link map of the main program has no name).
std::string library_file() {
  Dl_info info{};
  link_map* map = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&library_file), &info, reinterpret_cast<void**>(&map),
              RTLD_DL_LINKMAP) != 0 &&
      map != nullptr && map->l_name != nullptr && map->l_name[0] != '\0')
    return map->l_name;
  return "/proc/self/exe";
}

}  // namespace

const std::string& api::binary_digest() {
  // Once a process: a tiled turntable saves a part a frame.
  static const std::string digest = [] {
    const std::string path = library_file();
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!in) throw RuntimeError(path + ": cannot read it");
    return Digest().add(bytes.str()).hex();
  }();
  return digest;
}

StitchedImage stitch(const std::vector<std::string>& parts_given, const std::string& output) {
  if (parts_given.empty()) throw InputError("stitch: no parts given");
  check_output_path(output);
  std::vector<NamedPath> inputs;
  for (const std::string& path : parts_given) {
    inputs.push_back({"the part", path});
    inputs.push_back({"the placement record", part_record_path(path)});
  }
  check_outputs_distinct(inputs, {{"-o", output}});

  // Read every record first: nothing is decoded or written unless all agree.
  std::vector<Part> parts;
  for (const std::string& path : parts_given) {
    const std::string record_path = part_record_path(path);
    if (!std::filesystem::exists(record_path))
      throw InputError(path, 0, "no placement record " + record_path +
                                    " beside it: is it a part rendered with --tile K/N?");
    parts.push_back({path, decode_part_record(read_input_file(record_path), record_path)});
    check_same_render(parts.front(), parts.back());
  }
  const std::vector<const Part*> bands = in_band_order(parts);
  check_engines(parts);
  const PartRecord& r = parts.front().record;
  const std::optional<Aov> aov = parse_aov(r.aov);
  if (!aov)
    throw InputError(part_record_path(parts.front().path), 0, "unknown aov '" + r.aov + "'");
  const ImageFormat format = output_format(output, *aov);
  if (r.format != to_string(format))
    throw InputError(output, 0,
                     std::string("the parts are ") + r.format + " images; name the output ." +
                         r.format + " (stitch joins bands, it does not convert)");
  write_file_atomically(output, join(format, *aov, r.width, bands));
  return {r.width, r.height, std::uint32_t(bands.size()), r.aov, r.format};
}

}  // namespace smoothrt
