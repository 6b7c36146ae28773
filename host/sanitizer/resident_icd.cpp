// Linked into the executables of the sanitizer build only (SMOOTHRT_SANITIZE):
// keeps Mesa's lavapipe driver loaded for the whole process. The Vulkan loader
// unloads the driver when the instance goes; lavapipe (Debian 12's Mesa
// 22.3.6-1+deb12u2) keeps 128 bytes from its start-up in a global of its own,
// and once its module is unmapped LeakSanitizer reports them as leaked from
// "<unknown module>" in every process that made an instance, a bare
// vkCreateInstance / vkDestroyInstance included. Left resident, the global
// still points at them and nothing is reported, while our own leaks still are.
// Without the driver, dlopen returns null and nothing changes.
#include <dlfcn.h>

namespace {

[[maybe_unused]] void* const kResidentLavapipe =
    dlopen("libvulkan_lvp.so", RTLD_NOW | RTLD_NODELETE);

}  // namespace
