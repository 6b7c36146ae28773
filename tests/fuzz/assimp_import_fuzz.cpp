// libFuzzer target: bytes -> assimp's in-memory import (parse_with_assimp:
// ReadFileFromMemory, the finiteness and index checks, the joining of
// meshes, cleanup) -> smooth -> tessellate.
//
// The format hint comes from the bytes' own signature where they have one
// (so a seed is read as what it is), otherwise from the size (so mutated
// bytes meet every reader); assimp falls back to reading by content when the
// hinted reader refuses. Bad input must end in an InputError; anything else
// is a bug (pipeline_checks.h). assimp is Debian's library, not instrumented:
// the sanitizers see smoothrt's side and what assimp hands over.
#include <cstdint>
#include <cstring>
#include <string>

#include "mesh/assimp_loader.h"
#include "pipeline_checks.h"

namespace {

const char* format_name(const std::string& bytes) {
  struct Signature {
    const char* prefix;
    const char* name;
  };
  static constexpr Signature kSignatures[] = {
      {"ply", "fuzz.ply"},      {"OFF", "fuzz.off"},   {"solid", "fuzz.stl"},
      {"glTF", "fuzz.glb"},     {"{", "fuzz.gltf"},    {"<?xml", "fuzz.dae"},
      {"<COLLADA", "fuzz.dae"}, {"; FBX", "fuzz.fbx"}, {"Kaydara", "fuzz.fbx"}};
  for (const Signature& s : kSignatures)
    if (bytes.compare(0, std::strlen(s.prefix), s.prefix) == 0) return s.name;
  static constexpr const char* kBySize[] = {"fuzz.ply", "fuzz.stl", "fuzz.off",
                                            "fuzz.glb", "fuzz.fbx", "fuzz.dae"};
  return kBySize[bytes.size() % (sizeof kBySize / sizeof kBySize[0])];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace smoothrt;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const SurfaceOptions options = fuzz::options_for_size(size);
  const char* name = format_name(bytes);
  try {
    LoadedMesh loaded = parse_with_assimp(bytes, name, CleanupOptions{options.weld});
    fuzz::smooth_and_check(loaded, options, name);
  } catch (const InputError&) {
  }
  return 0;
}
