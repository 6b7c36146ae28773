// The public API's image files: an Image's AOVs written in the CLI's formats.
#include "api/api_options.h"
#include "api/image_buffers.h"
#include "render/output_format.h"
#include "util/atomic_file.h"

namespace smoothrt {

void check_image_path(const std::string& path, const std::string& aov) {
  output_format(path, api::render_aov(aov));
}

void save_image(const Image& image, const std::string& path, const std::string& aov_name) {
  const Aov aov = api::render_aov(aov_name);
  output_format(path, aov);  // the extension must hold the AOV: InputError before any work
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
  write_file_atomically(path, encode_aov(api::trace_from_image(image), aov, path));
}

}  // namespace smoothrt
