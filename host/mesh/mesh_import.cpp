#include "mesh/mesh_import.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "mesh/assimp_loader.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

void check_known(const std::string& path, const std::string& ext) {
  if (ext == ".obj" || assimp_reads_extension(ext)) return;
  throw InputError(path, 0,
                   (ext.empty() ? std::string("the mesh file name has no extension")
                                : "unknown mesh format '" + ext + "'") +
                       ": smoothrt reads " + mesh_formats_list() +
                       " (and the other formats assimp reads)");
}

}  // namespace

std::string mesh_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

bool is_mesh_path(const std::string& path) {
  const std::string ext = mesh_extension(path);
  return ext == ".obj" || assimp_reads_extension(ext);
}

const char* mesh_formats_list() { return ".obj, .ply, .stl, .off, .gltf, .glb, .fbx, .dae"; }

LoadedMesh load_mesh(const std::string& path, const CleanupOptions& options) {
  const std::string ext = mesh_extension(path);
  check_known(path, ext);
  return ext == ".obj" ? load_obj(path, options) : load_with_assimp(path, options);
}

LoadedMesh parse_mesh(const std::string& bytes, const std::string& name,
                      const CleanupOptions& options) {
  const std::string ext = mesh_extension(name);
  check_known(name, ext);
  return ext == ".obj" ? parse_obj(bytes, name, options) : parse_with_assimp(bytes, name, options);
}

}  // namespace smoothrt
