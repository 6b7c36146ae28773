// The schema of scenes/README-scene-format.md, read from the tree that
// json_document.h parses; json_locations.h finds the line of a failing value.
#include "scene/scene_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <memory>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/json_document.h"
#include "scene/json_locations.h"
#include "util/errors.h"
#include "util/input_file.h"

namespace smoothrt {
namespace {

using Json = SceneJson;

std::string describe(const Json& value) {
  switch (value.type()) {
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::null: return "null";
    default: return "a number";
  }
}

std::string format(const glm::vec3& v) {
  std::ostringstream out;
  out << '[' << v.x << ", " << v.y << ", " << v.z << ']';
  return out.str();
}

// A unit vector, or false if `v` is too short (or too long) to normalise in
// single precision, the way the renderer will.
bool normalise(const glm::vec3& v, glm::vec3& unit) {
  float length_squared = glm::dot(v, v);
  if (!std::isnormal(length_squared)) return false;
  unit = v / std::sqrt(length_squared);
  return true;
}

MaterialDesc builtin_floor_material() {
  MaterialDesc m;
  m.name = kFloorMaterialName;
  m.diffuse = glm::vec3(0.8f);
  m.specular = glm::vec3(0.0f);
  m.checker_color = glm::vec3(0.3f);
  m.checker_scale = 1.0f;
  return m;
}

class SceneReader {
 public:
  SceneReader(const std::string& path, std::string_view text, const Json& root)
      : path_(path), text_(text), root_(root) {}

  SceneDesc read() {
    const Json& root = root_;
    const JsonPointer top;
    expect_object(root, top);
    check_keys(root, top,
               {"camera", "image", "background", "ambient", "max_bounces", "materials", "objects",
                "lights", "floor"});
    scene_.source = path_;
    material_index_.emplace(scene_.materials[0].name, 0);
    if (const Json* v = find(root, "camera")) scene_.camera = read_camera(*v, top / "camera");
    if (const Json* v = find(root, "image")) scene_.image = read_image(*v, top / "image");
    if (const Json* v = find(root, "background")) scene_.background = color(*v, top / "background");
    if (const Json* v = find(root, "ambient")) scene_.ambient = color(*v, top / "ambient");
    if (const Json* v = find(root, "max_bounces"))
      scene_.max_bounces = integer(*v, top / "max_bounces", 0, kMaxBounces);
    if (const Json* v = find(root, "materials")) read_materials(*v, top / "materials");
    read_objects(require(root, top, "objects"), top / "objects");
    if (const Json* v = find(root, "lights")) read_lights(*v, top / "lights");
    if (const Json* v = find(root, "floor")) scene_.floor = read_floor(*v, top / "floor");
    return std::move(scene_);
  }

 private:
  // --- messages and generic checks ---

  [[noreturn]] void fail(const JsonPointer& where, const std::string& what) const {
    const std::string pointer = where.str();
    throw InputError(path_, line_of_pointer(root_, text_, pointer),
                     (pointer.empty() ? "top level" : pointer) + ": " + what);
  }

  static const Json* find(const Json& object, const char* key) {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  const Json& require(const Json& object, const JsonPointer& pointer, const char* key) const {
    const Json* v = find(object, key);
    if (!v) fail(pointer, std::string("missing required key '") + key + "'");
    return *v;
  }

  void expect_object(const Json& value, const JsonPointer& pointer) const {
    if (!value.is_object()) fail(pointer, "expected an object, got " + describe(value));
  }

  void check_keys(const Json& object, const JsonPointer& pointer,
                  std::initializer_list<std::string_view> allowed) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
      std::string expected;
      for (std::string_view key : allowed)
        expected += (expected.empty() ? "" : ", ") + std::string(key);
      fail(pointer / it.key(),
           "unknown key '" + it.key() + "' (expected one of: " + expected + ")");
    }
  }

  // --- scalars and vectors ---

  std::string string(const Json& value, const JsonPointer& pointer) const {
    if (!value.is_string()) fail(pointer, "expected a string, got " + describe(value));
    return value.get<std::string>();
  }

  bool boolean(const Json& value, const JsonPointer& pointer) const {
    if (!value.is_boolean()) fail(pointer, "expected true or false, got " + describe(value));
    return value.get<bool>();
  }

  // A finite number that fits a float (JSON numbers are finite once parsed,
  // but 1e300 is not a float).
  float real(const Json& value, const JsonPointer& pointer) const {
    if (!value.is_number()) fail(pointer, "expected a number, got " + describe(value));
    double d = value.get<double>();
    if (!(std::fabs(d) <= static_cast<double>(std::numeric_limits<float>::max())))
      fail(pointer, "the number " + value.dump() + " is too large for single precision");
    return static_cast<float>(d);
  }

  // An integer in [lo, hi]; a number with a zero fraction (8.0) counts.
  std::uint32_t integer(const Json& value, const JsonPointer& pointer, std::uint32_t lo,
                        std::uint32_t hi) const {
    auto range = [&] { return " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"; };
    if (!value.is_number()) fail(pointer, "expected an integer, got " + describe(value));
    bool in_range;
    if (value.is_number_unsigned()) {
      auto u = value.get<std::uint64_t>();
      in_range = u >= lo && u <= hi;
    } else if (value.is_number_integer()) {
      auto s = value.get<std::int64_t>();
      in_range = s >= static_cast<std::int64_t>(lo) && s <= static_cast<std::int64_t>(hi);
    } else {
      double d = value.get<double>();
      if (d != std::floor(d))
        fail(pointer, "expected an integer" + range() + ", got " + value.dump());
      in_range = d >= lo && d <= hi;
    }
    if (!in_range) fail(pointer, "must be an integer" + range() + ", got " + value.dump());
    return static_cast<std::uint32_t>(value.get<double>());
  }

  template <int N>
  glm::vec<N, float> numbers(const Json& value, const JsonPointer& pointer) const {
    const std::string n = std::to_string(N);
    if (!value.is_array())
      fail(pointer, "expected an array of " + n + " numbers, got " + describe(value));
    if (value.size() != N)
      fail(pointer, "expected " + n + " numbers, got " + std::to_string(value.size()));
    glm::vec<N, float> v;
    for (int i = 0; i < N; ++i) v[i] = real(value[i], pointer / std::size_t(i));
    return v;
  }

  glm::vec3 vec3(const Json& value, const JsonPointer& pointer) const {
    return numbers<3>(value, pointer);
  }

  glm::vec3 color(const Json& value, const JsonPointer& pointer) const {
    glm::vec3 c = vec3(value, pointer);
    for (int i = 0; i < 3; ++i)
      if (c[i] < 0.0f)
        fail(pointer / i,
             "colour components must not be negative, got " + value[i].dump());
    return c;
  }

  glm::vec3 direction(const Json& value, const JsonPointer& pointer, const char* what) const {
    glm::vec3 unit;
    if (!normalise(vec3(value, pointer), unit))
      fail(pointer, std::string(what) + " must be a non-zero vector of reasonable length");
    return unit;
  }

  // --- sections ---

  CameraDesc read_camera(const Json& value, const JsonPointer& p) const {
    expect_object(value, p);
    check_keys(value, p, {"eye", "target", "up", "vfov"});
    CameraDesc camera;
    camera.eye = vec3(require(value, p, "eye"), p / "eye");
    camera.target = vec3(require(value, p, "target"), p / "target");
    if (const Json* v = find(value, "up")) camera.up = vec3(*v, p / "up");
    if (const Json* v = find(value, "vfov")) {
      camera.vfov_degrees = real(*v, p / "vfov");
      if (!(camera.vfov_degrees > 0.0f && camera.vfov_degrees < 180.0f))
        fail(p / "vfov", "must be between 0 and 180 degrees (both excluded), got " + v->dump());
    }
    glm::vec3 forward;
    if (!normalise(camera.target - camera.eye, forward)) {
      // The squared distance overflows or underflows float short of equality.
      const double apart = glm::length(glm::dvec3(camera.target) - glm::dvec3(camera.eye));
      char what[160];
      std::snprintf(what, sizeof what,
                    "is %.3g units from eye, too %s to give the view direction in single "
                    "precision",
                    apart, apart > 1.0 ? "far" : "close");
      fail(p / "target", camera.target == camera.eye
                             ? std::string("must be a different point from eye")
                             : std::string(what));
    }
    glm::vec3 up;
    if (!normalise(camera.up, up)) fail(p / "up", "must be a non-zero vector");
    // sin of the angle between them: below this the camera's right vector,
    // normalize(cross(forward, up)), is mostly rounding error.
    if (glm::length(glm::cross(forward, up)) < 1e-4f)
      fail(p / "up", "up " + format(camera.up) +
                          " is parallel to the view direction (target - eye); give another up");
    return camera;
  }

  ImageDesc read_image(const Json& value, const JsonPointer& p) const {
    expect_object(value, p);
    check_keys(value, p, {"width", "height", "spp"});
    ImageDesc image;
    if (const Json* v = find(value, "width"))
      image.width = integer(*v, p / "width", 1, kMaxImageSide);
    if (const Json* v = find(value, "height"))
      image.height = integer(*v, p / "height", 1, kMaxImageSide);
    if (const Json* v = find(value, "spp")) image.spp = integer(*v, p / "spp", 1, kMaxSpp);
    return image;
  }

  void read_materials(const Json& value, const JsonPointer& p) {
    expect_object(value, p);
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& name = it.key();
      const JsonPointer mp = p / name;
      if (name.empty()) fail(mp, "a material needs a non-empty name");
      MaterialDesc material = read_material(it.value(), mp, name);
      if (name == scene_.materials[0].name) {
        scene_.materials[0] = std::move(material);  // restyles the built-in default
      } else {
        material_index_.emplace(name, static_cast<std::uint32_t>(scene_.materials.size()));
        scene_.materials.push_back(std::move(material));
      }
    }
  }

  MaterialDesc read_material(const Json& value, const JsonPointer& p,
                             const std::string& name) const {
    expect_object(value, p);
    check_keys(value, p, {"diffuse", "specular", "exponent", "mirror", "checker"});
    MaterialDesc m;
    m.name = name;
    if (const Json* v = find(value, "diffuse")) m.diffuse = color(*v, p / "diffuse");
    if (const Json* v = find(value, "specular")) m.specular = color(*v, p / "specular");
    if (const Json* v = find(value, "exponent"))
      m.exponent = integer(*v, p / "exponent", 0, kMaxExponent);
    if (const Json* v = find(value, "mirror")) {
      m.mirror = real(*v, p / "mirror");
      if (!(m.mirror >= 0.0f && m.mirror <= 1.0f))
        fail(p / "mirror", "must be in [0, 1], got " + v->dump());
    }
    if (const Json* v = find(value, "checker")) {
      const JsonPointer cp = p / "checker";
      expect_object(*v, cp);
      check_keys(*v, cp, {"color", "scale"});
      m.checker_scale = 1.0f;
      if (const Json* c = find(*v, "color")) m.checker_color = color(*c, cp / "color");
      if (const Json* s = find(*v, "scale")) {
        m.checker_scale = real(*s, cp / "scale");
        if (!(m.checker_scale > 0.0f))
          fail(cp / "scale", "must be greater than 0, got " + s->dump());
      }
    }
    return m;
  }

  std::uint32_t material(const Json& value, const JsonPointer& p) {
    std::string name = string(value, p);
    if (auto it = material_index_.find(name); it != material_index_.end()) return it->second;
    if (name == kFloorMaterialName) {
      auto index = static_cast<std::uint32_t>(scene_.materials.size());
      scene_.materials.push_back(builtin_floor_material());
      material_index_.emplace(name, index);
      return index;
    }
    std::string known;
    for (const MaterialDesc& m : scene_.materials) known += (known.empty() ? "" : ", ") + m.name;
    fail(p, "unknown material '" + name + "' (defined: " + known + ")");
  }

  void read_objects(const Json& value, const JsonPointer& p) {
    if (!value.is_array()) fail(p, "expected an array, got " + describe(value));
    for (std::size_t i = 0; i < value.size(); ++i)
      scene_.objects.push_back(read_object(value[i], p / i));
  }

  ObjectDesc read_object(const Json& value, const JsonPointer& p) {
    expect_object(value, p);
    check_keys(value, p, {"mesh", "smoothing", "level", "material", "weld", "keep_duplicates",
                          "transform", "crease_angle", "smoothing_groups", "normals",
                          "geometry"});
    ObjectDesc object;
    object.mesh_path = mesh_path(require(value, p, "mesh"), p / "mesh");
    if (const Json* v = find(value, "smoothing")) {
      std::string name = string(*v, p / "smoothing");
      object.smoothing = parse_smoothing_mode(name);
      if (!object.smoothing)
        fail(p / "smoothing",
             "unknown smoothing mode '" + name + "' (expected flat, bezier, pn or auto)");
    }
    if (const Json* v = find(value, "level"))
      object.level = integer(*v, p / "level", 1, kMaxLevel);
    if (const Json* v = find(value, "material")) object.material = material(*v, p / "material");
    if (const Json* v = find(value, "weld")) object.weld = boolean(*v, p / "weld");
    if (const Json* v = find(value, "keep_duplicates"))
      object.keep_duplicates = boolean(*v, p / "keep_duplicates");
    if (const Json* v = find(value, "transform"))
      object.transform = transform(*v, p / "transform");
    read_sharp_edges(value, p, object);
    return object;
  }

  // "crease_angle", "smoothing_groups" and "normals" (SPEC section 8).
  void read_sharp_edges(const Json& value, const JsonPointer& p, ObjectDesc& object) const {
    if (const Json* v = find(value, "crease_angle")) {
      const float degrees = real(*v, p / "crease_angle");
      if (!(degrees >= 0.0f && degrees <= 180.0f))
        fail(p / "crease_angle", "must be an angle in degrees in [0, 180], got " + v->dump());
      object.crease_angle = degrees;
    }
    if (const Json* v = find(value, "smoothing_groups"))
      object.smoothing_groups = boolean(*v, p / "smoothing_groups");
    if (const Json* v = find(value, "normals")) {
      const std::string name = string(*v, p / "normals");
      object.normals = parse_normals_mode(name);
      if (!object.normals)
        fail(p / "normals",
             "unknown normals '" + name + "' (expected interpolated or geometric)");
    }
    if (const Json* v = find(value, "geometry")) {
      const std::string name = string(*v, p / "geometry");
      object.geometry = parse_geometry_kind(name);
      if (!object.geometry)
        fail(p / "geometry", "unknown geometry '" + name + "' (expected triangles or patches)");
    }
  }

  // Relative paths are relative to the scene file's folder. The file itself
  // is opened (and its absence reported) when the mesh is loaded.
  std::string mesh_path(const Json& value, const JsonPointer& p) const {
    std::string mesh = string(value, p);
    if (mesh.empty()) fail(p, "must be a non-empty path");
    if (mesh.find('\0') != std::string::npos) fail(p, "must not contain a NUL character");
    std::filesystem::path relative(mesh);
    if (relative.is_absolute()) return mesh;
    return (std::filesystem::path(path_).parent_path() / relative).string();
  }

  // Object to world: scale, then rotate, then translate (M = T * R * S).
  glm::mat4 transform(const Json& value, const JsonPointer& p) const {
    expect_object(value, p);
    check_keys(value, p, {"translate", "rotate", "scale"});
    glm::mat4 identity(1.0f);
    glm::mat4 t = identity, r = identity, s = identity;
    if (const Json* v = find(value, "translate"))
      t = glm::translate(identity, vec3(*v, p / "translate"));
    if (const Json* v = find(value, "rotate")) {
      const JsonPointer rp = p / "rotate";
      expect_object(*v, rp);
      check_keys(*v, rp, {"axis", "degrees"});
      glm::vec3 axis = direction(require(*v, rp, "axis"), rp / "axis", "axis");
      float degrees = real(require(*v, rp, "degrees"), rp / "degrees");
      r = glm::rotate(identity, glm::radians(degrees), axis);
    }
    if (const Json* v = find(value, "scale")) {
      const JsonPointer sp = p / "scale";
      glm::vec3 factors;
      if (v->is_number()) {
        factors = glm::vec3(real(*v, sp));
        if (factors.x == 0.0f) fail(sp, "must not be zero");
      } else {
        if (!v->is_array())
          fail(sp, "expected a number or an array of 3 numbers, got " + describe(*v));
        factors = vec3(*v, sp);
        for (int i = 0; i < 3; ++i)
          if (factors[i] == 0.0f) fail(sp / i, "must not be zero");
      }
      s = glm::scale(identity, factors);
    }
    return t * r * s;
  }

  void read_lights(const Json& value, const JsonPointer& p) {
    if (!value.is_array()) fail(p, "expected an array, got " + describe(value));
    for (std::size_t i = 0; i < value.size(); ++i)
      scene_.lights.push_back(read_light(value[i], p / i));
  }

  LightDesc read_light(const Json& value, const JsonPointer& p) const {
    expect_object(value, p);
    std::string type = string(require(value, p, "type"), p / "type");
    LightDesc light;
    if (type == "point") {
      check_keys(value, p, {"type", "position", "color", "intensity"});
      light.type = LightDesc::Type::Point;
      light.position = vec3(require(value, p, "position"), p / "position");
    } else if (type == "directional") {
      check_keys(value, p, {"type", "direction", "color", "intensity"});
      light.type = LightDesc::Type::Directional;
      light.direction = direction(require(value, p, "direction"), p / "direction", "direction");
    } else {
      fail(p / "type", "unknown light type '" + type + "' (expected point or directional)");
    }
    if (const Json* v = find(value, "color")) light.color = color(*v, p / "color");
    if (const Json* v = find(value, "intensity")) {
      light.intensity = real(*v, p / "intensity");
      if (light.intensity < 0.0f) fail(p / "intensity", "must not be negative, got " + v->dump());
    }
    // The radiance the kernel is given, color * intensity, must be a float.
    const glm::vec3 radiance = light.color * light.intensity;
    if (!std::isfinite(radiance.x) || !std::isfinite(radiance.y) || !std::isfinite(radiance.z)) {
      const Json* intensity = find(value, "intensity");
      fail(intensity ? p / "intensity" : p / "color",
           "color " + format(light.color) + " times intensity " +
               (intensity ? intensity->dump() : std::string("1")) +
               " is past single precision (3.4e38)");
    }
    return light;
  }

  FloorDesc read_floor(const Json& value, const JsonPointer& p) {
    expect_object(value, p);
    check_keys(value, p, {"height", "size", "center", "material"});
    FloorDesc floor;
    if (const Json* v = find(value, "height")) floor.height = real(*v, p / "height");
    if (const Json* v = find(value, "center")) floor.center = numbers<2>(*v, p / "center");
    if (const Json* v = find(value, "size")) {
      floor.size = real(*v, p / "size");
      if (!(floor.size > 0.0f)) fail(p / "size", "must be greater than 0, got " + v->dump());
    }
    if (const Json* v = find(value, "material"))
      floor.material = material(*v, p / "material");
    else
      floor.material = material(Json(kFloorMaterialName), p / "material");
    return floor;
  }

  const std::string& path_;
  std::string_view text_;  // what root_ was parsed from
  const Json& root_;
  SceneDesc scene_;
  std::unordered_map<std::string, std::uint32_t> material_index_;
};

SceneDesc parse_scene_text(std::shared_ptr<const std::string> text, const std::string& path,
                           const std::function<void(double)>& progress) {
  SceneDesc scene;
  {
    const Json root = parse_json_document(*text, path, kMaxSceneNesting, progress);
    scene = SceneReader(path, *text, root).read();
  }
  scene.source_text = std::move(text);
  return scene;
}

}  // namespace

SceneDesc parse_scene(const std::string& text, const std::string& path,
                      const std::function<void(double)>& progress) {
  return parse_scene_text(std::make_shared<const std::string>(text), path, progress);
}

SceneDesc load_scene_file(const std::string& path, const std::function<void(double)>& progress) {
  return parse_scene_text(std::make_shared<const std::string>(read_input_file(path)), path,
                          progress);
}

std::uint32_t scene_line(const SceneDesc& scene, const std::string& pointer) {
  if (!scene.source_text) return 0;
  try {
    const Json root = parse_json_document(*scene.source_text, scene.source, kMaxSceneNesting);
    return line_of_pointer(root, *scene.source_text, pointer);
  } catch (const InputError&) {
    return 0;  // the text parsed once; a line is only a help
  }
}

}  // namespace smoothrt
