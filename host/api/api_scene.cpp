// The public API's scenes: loaded from a file or JSON text, or made around a
// mesh given as arrays.
#include <cstdio>
#include <filesystem>

#include "api/mesh_arrays.h"
#include "api/scene_handle.h"
#include "scene/scene_builder.h"
#include "scene/scene_input.h"
#include "scene/scene_parser.h"

namespace smoothrt {
namespace {

// OBJ text of `mesh`, which ObjectDesc::mesh_text carries into the scene
// build; %.9g gives every float back exactly.
std::string obj_text(const MeshArrays& mesh) {
  std::string out;
  char line[96];
  for (std::size_t v = 0; v + 2 < mesh.positions.size(); v += 3) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", double(mesh.positions[v]),
                  double(mesh.positions[v + 1]), double(mesh.positions[v + 2]));
    out += line;
  }
  std::size_t next = 0;
  for (std::uint32_t n : mesh.face_sizes) {
    out += 'f';
    for (std::uint32_t c = 0; c < n && next < mesh.face_vertices.size(); ++c, ++next)
      out += ' ' + std::to_string(std::uint64_t(mesh.face_vertices[next]) + 1);
    out += '\n';
  }
  return out;
}

}  // namespace

Scene::Scene(std::unique_ptr<Desc> desc) : desc_(std::move(desc)) {}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

Scene Scene::load(const std::string& path, const std::function<void(double)>& progress) {
  return Scene(std::make_unique<Desc>(Desc{load_scene_input(path, progress), path}));
}

Scene Scene::parse(const std::string& json_text, const std::string& base_dir,
                   const std::string& name) {
  const std::string path = (std::filesystem::path(base_dir) / name).string();
  return Scene(std::make_unique<Desc>(Desc{parse_scene(json_text, path), {}}));
}

Scene Scene::from_mesh(const MeshArrays& mesh, const std::string& name) {
  // The arrays' own messages ("NAME: face 1 uses vertex 9 of 8"), before
  // they become OBJ text, and never an empty text (which would read `name`).
  (void)api::poly_mesh_from_arrays(mesh.positions, mesh.face_sizes, mesh.face_vertices, name);
  SceneDesc desc = default_scene_for_mesh(name);
  desc.objects.front().mesh_text = obj_text(mesh);
  return Scene(std::make_unique<Desc>(Desc{std::move(desc), {}}));
}

std::vector<Scene::File> Scene::files() const {
  std::vector<File> files;
  for (NamedPath& f : scene_input_files(desc_->path, desc_->scene))
    files.push_back({std::move(f.role), std::move(f.path)});
  return files;
}

}  // namespace smoothrt
