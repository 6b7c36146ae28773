// libFuzzer target: scene JSON text -> parse_scene.
//
// Bad input must end in an InputError; anything else escaping (another
// exception, a crash, a sanitizer report, a hang) is a bug, and so is a scene
// that parses but breaks the ranges parse_scene promises.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scene/scene_parser.h"
#include "util/errors.h"

namespace {

using namespace smoothrt;

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "scene_fuzz: %s\n", what);
  std::abort();
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check_scene(const SceneDesc& scene) {
  if (scene.image.width < 1 || scene.image.width > kMaxImageSide || scene.image.height < 1 ||
      scene.image.height > kMaxImageSide)
    broken("image size out of range");
  if (scene.image.spp < 1 || scene.image.spp > kMaxSpp) broken("spp out of range");
  if (scene.max_bounces > kMaxBounces) broken("max_bounces out of range");
  if (scene.materials.empty()) broken("no default material");
  if (scene.camera && (!finite(scene.camera->eye) || !finite(scene.camera->target)))
    broken("camera is not finite");
  for (const ObjectDesc& object : scene.objects) {
    if (object.mesh_path.empty()) broken("empty mesh path");
    if (object.level && (*object.level < 1 || *object.level > kMaxLevel))
      broken("level out of range");
    if (object.material >= scene.materials.size()) broken("material index out of range");
  }
  if (scene.floor && scene.floor->material >= scene.materials.size())
    broken("floor material index out of range");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_scene(parse_scene(text, "fuzz/scene.json"));
  } catch (const InputError&) {
    // Refused with a message: what bad input should get.
  }
  return 0;
}
