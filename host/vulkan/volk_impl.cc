// volk's implementation (Vulkan loaded with dlopen at run time), compiled once
// in its own target so the project's warning flags do not apply to it.
#define VOLK_IMPLEMENTATION
#include <volk.h>
