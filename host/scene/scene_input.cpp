#include "scene/scene_input.h"

#include <cctype>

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
  if (!input.empty()) files.push_back({"the input", input});
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    if (!object.mesh_text.empty() || object.mesh_path == input) continue;
    files.push_back({"the mesh of /objects/" + std::to_string(i), object.mesh_path});
  }
  return files;
}

}  // namespace smoothrt
