// The public API's `smoothrt info`: a mesh described, as text or JSON.
#include "api/api_options.h"
#include "scene/mesh_info.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt {

std::string describe_mesh(const std::string& path, const SmoothSettings& settings, bool json) {
  const MeshInfo info = mesh_info(path, api::surface_options(settings));
  return json ? mesh_info_json(info).dump(2) + "\n" : format_mesh_info(info);
}

}  // namespace smoothrt
