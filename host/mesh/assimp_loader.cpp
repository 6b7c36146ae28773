// assimp does the parsing; this file adds what smoothrt promises of every
// input: the file named in every error, non-finite coordinates refused
// before assimp's own processing can hide them, faces kept as authored, and
// the repairs of mesh_cleanup.
#include "mesh/assimp_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/DefaultIOSystem.h>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/Logger.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <vector>

#include "mesh/ascii_faces_check.h"
#include "mesh/mesh_cleanup.h"
#include "mesh/mesh_header_check.h"
#include "mesh/mesh_import.h"
#include "util/errors.h"
#include "util/input_file.h"

namespace smoothrt {
namespace {

// Read: the importer's output, checked (indices in range, counts that agree)
// by assimp's validator. No aiProcess_Triangulate: quads and n-gons stay.
constexpr unsigned kReadFlags = aiProcess_ValidateDataStructure;
// Then, once the coordinates are known to be finite (joining sorts vertices
// by position, and a NaN there can merge a vertex away unseen).
constexpr unsigned kJoinFlags = aiProcess_JoinIdenticalVertices;

// Some readers report a bad index only to assimp's log and go on: the OFF
// reader replaces an index out of range by the last vertex, which changes
// the surface. So while a file is read the log is ours, and an error or
// warning about something "out of range" refuses the file. Other messages are about
// what smoothrt ignores anyway (an FBX's normal layer, a material) and pass.
class ErrorLog : public Assimp::Logger {
 public:
  explicit ErrorLog(std::string& first_error) : first_error_(first_error) {}
  bool attachStream(Assimp::LogStream*, unsigned) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned) override { return false; }

 private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  // The glTF reader drops a face with an index out of range, and only warns.
  void OnWarn(const char* message) override { OnError(message); }
  void OnError(const char* message) override {
    if (first_error_.empty() &&
        (std::strstr(message, "out of range") || std::strstr(message, "out-of-range")))
      first_error_ = message;
  }
  std::string& first_error_;
};

// assimp's logger is one global; loading is never concurrent here.
class LogScope {
 public:
  LogScope() { Assimp::DefaultLogger::set(new ErrorLog(first_error)); }  // assimp owns it
  ~LogScope() { Assimp::DefaultLogger::kill(); }
  LogScope(const LogScope&) = delete;
  LogScope& operator=(const LogScope&) = delete;
  std::string first_error;
};

// assimp opens the files a mesh refers to (a .gltf's buffers) itself, past
// read_input_file's checks: this lets it open regular files only, since a
// FIFO named there would block the read forever (even assimp's test of
// whether a file exists opens it).
class RegularFilesOnly : public Assimp::DefaultIOSystem {
 public:
  bool Exists(const char* file) const override {
    return admits(file) && DefaultIOSystem::Exists(file);
  }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    return admits(file) ? DefaultIOSystem::Open(file, mode) : nullptr;
  }
  mutable std::string refused;  // the first file it would not open

 private:
  bool admits(const char* file) const {
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status))
      return true;  // missing files are assimp's to report
    if (refused.empty()) refused = file;
    return false;
  }
};

bool finite(const aiVector3D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

std::string mesh_label(const aiMesh& mesh, unsigned index) {
  const std::string name = mesh.mName.length ? " '" + std::string(mesh.mName.C_Str()) + "'" : "";
  return "mesh " + std::to_string(index) + name;
}

void check_coordinates(const aiScene& scene, const std::string& name) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
      if (!finite(mesh.mVertices[v]))
        throw InputError(name, 0,
                         mesh_label(mesh, m) + ": vertex " + std::to_string(v) +
                             " has a coordinate that is not a finite number");
  }
}

// Appends every mesh the node tree places, in the order a depth-first walk
// meets them (an explicit stack: a hostile file can nest nodes deeply).
class MeshJoiner {
 public:
  MeshJoiner(const aiScene& scene, const std::string& name) : scene_(scene), name_(name) {}

  PolyMesh join() {
    struct Item {
      const aiNode* node;
      aiMatrix4x4 to_world;
    };
    std::vector<Item> stack{{scene_.mRootNode, scene_.mRootNode->mTransformation}};
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      for (unsigned k = 0; k < item.node->mNumMeshes; ++k)
        add_mesh(item.node->mMeshes[k], item.to_world, *item.node);
      // Children pushed last-first, so they come off in file order.
      for (unsigned c = item.node->mNumChildren; c-- > 0;) {
        const aiNode* child = item.node->mChildren[c];
        stack.push_back({child, item.to_world * child->mTransformation});
      }
    }
    return std::move(out_);
  }

 private:
  void add_mesh(unsigned index, const aiMatrix4x4& to_world, const aiNode& node) {
    const aiMesh& mesh = *scene_.mMeshes[index];
    const std::size_t base = out_.positions.size();
    if (base + mesh.mNumVertices > std::numeric_limits<std::uint32_t>::max())
      throw InputError(name_, 0, "more than 2^32 vertices");
    const bool identity = to_world.IsIdentity();
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = identity ? mesh.mVertices[v] : to_world * mesh.mVertices[v];
      if (!finite(p))
        throw InputError(name_, 0,
                         "the transform of node '" + std::string(node.mName.C_Str()) +
                             "' takes a vertex of " + mesh_label(mesh, index) +
                             " out of the finite single-precision range");
      out_.positions.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices < 3) continue;  // a point or a line: not a surface
      corners_.clear();
      for (unsigned c = 0; c < face.mNumIndices; ++c) {
        // assimp's validator has checked this; a mesh must not rely on it.
        if (face.mIndices[c] >= mesh.mNumVertices)
          throw InputError(name_, 0,
                           mesh_label(mesh, index) + ": face " + std::to_string(f) +
                               " refers to vertex " + std::to_string(face.mIndices[c]) + " of " +
                               std::to_string(mesh.mNumVertices));
        corners_.push_back(static_cast<std::uint32_t>(base + face.mIndices[c]));
      }
      out_.add_face(corners_);
    }
  }

  const aiScene& scene_;
  const std::string& name_;
  PolyMesh out_;
  std::vector<std::uint32_t> corners_;
};

// assimp's messages end in a newline or a full stop more often than not.
std::string assimp_error(const Assimp::Importer& importer) {
  std::string what = importer.GetErrorString();
  while (!what.empty() && (what.back() == '\n' || what.back() == '.' || what.back() == ' '))
    what.pop_back();
  return what.empty() ? "unknown error" : what;
}

template <typename Read>
LoadedMesh load_scene(const std::string& bytes, const std::string& name,
                      const CleanupOptions& options, Read&& read) {
  if (bytes.empty()) throw InputError(name, 0, "the file is empty");
  check_declared_counts(bytes, name, mesh_extension(name));
  check_ascii_faces(bytes, name, mesh_extension(name));
  LogScope log;
  Assimp::Importer importer;
  const aiScene* scene = read(importer);
  if (!scene)
    throw InputError(name, 0,
                     "cannot read it as " + mesh_extension(name) + ": " + assimp_error(importer));
  if (!log.first_error.empty()) throw InputError(name, 0, "assimp reports: " + log.first_error);
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode || scene->mNumMeshes == 0)
    throw InputError(name, 0, "no meshes in the file");
  check_coordinates(*scene, name);
  scene = importer.ApplyPostProcessing(kJoinFlags);
  if (!scene) throw InputError(name, 0, assimp_error(importer));

  LoadedMesh loaded;
  loaded.mesh = MeshJoiner(*scene, name).join();
  if (loaded.mesh.face_count() == 0)
    throw InputError(name, 0, "no faces (polygons of three or more vertices) in the file");
  clean_mesh(loaded.mesh, options, loaded.diagnostics);
  if (loaded.mesh.face_count() == 0)
    throw InputError(
        name, 0,
        "every face is degenerate; the first " + loaded.diagnostics.first_degenerate_reason);
  return loaded;
}

}  // namespace

bool assimp_reads_extension(const std::string& extension) {
  if (extension.size() < 2 || extension[0] != '.') return false;
  static const Assimp::Importer importer;
  return importer.IsExtensionSupported(extension);
}

LoadedMesh load_with_assimp(const std::string& path, const CleanupOptions& options) {
  // Read here for the checks every input gets (no such file, a directory or
  // FIFO, unreadable); assimp then opens the path itself so that a .gltf
  // finds its .bin beside it.
  const std::string bytes = read_input_file(path);
  return load_scene(bytes, path, options, [&](Assimp::Importer& importer) {
    auto* io = new RegularFilesOnly;
    importer.SetIOHandler(io);  // the importer owns it
    const aiScene* scene = importer.ReadFile(path, kReadFlags);
    if (!io->refused.empty())
      throw InputError(path, 0,
                       "it refers to '" + io->refused +
                           "', which is not a regular file (a directory, device or FIFO)");
    return scene;
  });
}

LoadedMesh parse_with_assimp(const std::string& bytes, const std::string& name,
                             const CleanupOptions& options) {
  const std::string ext = mesh_extension(name);
  const std::string hint = ext.empty() ? ext : ext.substr(1);  // "ply"
  return load_scene(bytes, name, options, [&](Assimp::Importer& importer) {
    return importer.ReadFileFromMemory(bytes.data(), bytes.size(), kReadFlags, hint.c_str());
  });
}

}  // namespace smoothrt
