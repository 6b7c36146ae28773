// A scene as the user described it (scene JSON or the default scene of a bare
// mesh), before any mesh is loaded.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "smooth/smoothing_options.h"

namespace smoothrt {

inline constexpr std::uint32_t kDefaultLevel = 8;

struct CameraDesc {
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float vfov_degrees = 40.0f;
};

struct ImageDesc {
  std::uint32_t width = 640;
  std::uint32_t height = 480;
  std::uint32_t spp = 1;
};

struct MaterialDesc {
  std::string name = "default";
  glm::vec3 diffuse{0.6f};        // grey plastic
  glm::vec3 specular{0.25f};
  std::uint32_t exponent = 32;    // integer Blinn-Phong exponent
  float mirror = 0.0f;            // perfect-mirror reflectance
  glm::vec3 checker_color{0.1f};  // second checker colour
  float checker_scale = 0.0f;     // > 0: a 3D checkerboard of cells this size
};

struct ObjectDesc {
  std::string mesh_path;  // resolved against the scene file's folder
  std::string mesh_text;  // when not empty: the OBJ text itself, named by mesh_path (the demo)
  std::optional<SmoothingMode> smoothing;  // default auto
  std::optional<std::uint32_t> level;      // default kDefaultLevel
  std::uint32_t material = 0;              // index into SceneDesc::materials
  glm::mat4 transform{1.0f};               // object to world
  bool weld = true;
  bool keep_duplicates = false;  // keep faces with the same corners as an earlier one
  std::optional<double> crease_angle;  // degrees; edges whose faces meet above it are sharp
  bool smoothing_groups = true;        // honour the OBJ's `s` statements
  std::optional<NormalsMode> normals;  // default interpolated
  std::optional<GeometryKind> geometry;  // default triangles
};

struct LightDesc {
  enum class Type { Point, Directional } type = Type::Directional;
  glm::vec3 position{0.0f};                 // point lights
  glm::vec3 direction{0.0f, -1.0f, 0.0f};   // directional: the way the light travels
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
};

// A square ground plane under the objects with its own material; where it
// goes: scene/floor_placement.h.
struct FloorDesc {
  std::optional<float> height;  // y of the plane; default: the lowest point of the objects
  float size = 0.0f;            // side length; 0: wide enough to reach past every object
  std::uint32_t material = 0;
  std::optional<glm::vec2> center;  // x and z; default: the centre of the objects' footprint
};

struct SceneDesc {
  std::string source;                 // the scene file, or the mesh for a default scene
  std::optional<CameraDesc> camera;   // absent: auto-framed on the bounding box
  ImageDesc image;
  std::vector<MaterialDesc> materials{MaterialDesc{}};  // index 0 is the default material
  std::vector<ObjectDesc> objects;
  std::vector<LightDesc> lights;      // empty: the default key light
  glm::vec3 background{0.05f, 0.06f, 0.08f};
  glm::vec3 ambient{0.08f};
  std::uint32_t max_bounces = 2;
  std::optional<FloorDesc> floor;
  // The scene file's text (null without one): an error found after parsing,
  // in a mesh the scene names, looks its line up in it (scene_line).
  std::shared_ptr<const std::string> source_text;
};

}  // namespace smoothrt
