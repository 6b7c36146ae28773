// Descriptor bindings and specialization constants of shaders/trace.comp,
// written once for the GLSL shader and the C++ host (nvpro-samples'
// START_BINDING pattern: a C++ enum, `const uint`s in GLSL).
#ifndef SMOOTHRT_TRACE_BINDINGS_H
#define SMOOTHRT_TRACE_BINDINGS_H

#ifdef __cplusplus
#include <cstdint>
namespace smoothrt::vk {
#define SMOOTHRT_START_BINDINGS(name) enum name : std::uint32_t {
#define SMOOTHRT_END_BINDINGS() };
#define SMOOTHRT_CONST inline constexpr std::uint32_t
#else
#define SMOOTHRT_START_BINDINGS(name) const uint
#define SMOOTHRT_END_BINDINGS() ;
#define SMOOTHRT_CONST const uint
#endif

// All in descriptor set 0.
SMOOTHRT_START_BINDINGS(TraceBinding)
  // A storage buffer rather than a uniform buffer: lavapipe inlines uniform
  // values into the shader and recompiles it (seconds) for every new frame.
  kBindingFrame = 0,      // storage buffer: one FrameParams
  kBindingNodes = 1,      // storage buffer[kMaxChunks]: BvhNode chunks
  kBindingTriGeom = 2,    // storage buffer[kMaxChunks]: TriGeom chunks
  kBindingTriShade = 3,   // storage buffer[kMaxChunks]: TriShade chunks
  kBindingMaterials = 4,  // storage buffer: Material[]
  kBindingLights = 5,     // storage buffer: Light[]
  kBindingSamples = 6,    // storage buffer: vec2[] sub-pixel offsets
  kBindingPixels = 7,     // dynamic storage buffer: PixelOut[] of one tile
  kBindingRays = 8        // dynamic storage buffer: uint[] rays per pixel of one tile
SMOOTHRT_END_BINDINGS()

// Each big array is bound as up to kMaxChunks buffers of 2^kChunkShift
// elements, so no single binding exceeds maxStorageBufferRange.
SMOOTHRT_CONST kMaxChunks = 8u;
// Specialization constant id of the chunk shift.
SMOOTHRT_CONST kSpecChunkShift = 0u;

#undef SMOOTHRT_START_BINDINGS
#undef SMOOTHRT_END_BINDINGS
#undef SMOOTHRT_CONST
#ifdef __cplusplus
}  // namespace smoothrt::vk
#endif
#endif  // SMOOTHRT_TRACE_BINDINGS_H
