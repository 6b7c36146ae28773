// libFuzzer target: OBJ text -> parse_obj -> smooth -> tessellate.
//
// Bad input must end in an InputError; anything else escaping (another
// exception, a crash, a sanitizer report, a hang) is a bug, and so is a
// tessellation that breaks its own promises (pipeline_checks.h).
#include <cstdint>
#include <string>

#include "pipeline_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace smoothrt;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const SurfaceOptions options = fuzz::options_for_size(size);
  try {
    LoadedMesh loaded = parse_obj(text, "fuzz.obj", ObjLoadOptions{options.weld});
    fuzz::smooth_and_check(loaded, options, "fuzz.obj");
  } catch (const InputError&) {
    // Refused with a message: what bad input should get.
  }
  return 0;
}
