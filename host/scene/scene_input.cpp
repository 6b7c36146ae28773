#include "scene/scene_input.h"

#include <cctype>

#include "mesh/gltf_buffers.h"
#include "mesh/mesh_import.h"
#include "scene/scene_builder.h"
#include "scene/scene_parser.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

bool has_extension(const std::string& path, const std::string& ext) {
  if (path.size() < ext.size()) return false;
  std::string tail = path.substr(path.size() - ext.size());
  for (char& c : tail) c = char(std::tolower(static_cast<unsigned char>(c)));
  return tail == ext;
}

}  // namespace

SceneDesc load_scene_input(const std::string& input, const std::function<void(double)>& progress) {
  if (input.empty()) return embedded_demo_scene();
  if (has_extension(input, ".json")) return load_scene_file(input, progress);
  if (is_mesh_path(input)) return default_scene_for_mesh(input);
  throw InputError(input, 0,
                   std::string("unknown input type: expected a scene (.json) or a mesh (") +
                       mesh_formats_list() + ")");
}

std::vector<NamedPath> scene_input_files(const std::string& input, const SceneDesc& desc) {
  std::vector<NamedPath> files;
  // A mesh and the buffers a glTF reads beside it.
  auto add_mesh = [&files](const std::string& role, const std::string& path) {
    files.push_back({role, path});
    for (const std::string& buffer : gltf_buffer_files(path))
      files.push_back({"the glTF buffer of " + path, buffer});
  };
  if (!input.empty()) {
    if (is_mesh_path(input)) {
      add_mesh("the input", input);
    } else {
      files.push_back({"the input", input});
    }
  }
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    if (!object.mesh_text.empty() || object.mesh_path == input) continue;
    add_mesh("the mesh of /objects/" + std::to_string(i), object.mesh_path);
  }
  return files;
}

}  // namespace smoothrt
