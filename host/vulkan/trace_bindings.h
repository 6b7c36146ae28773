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
  // A texel buffer rather than a uniform buffer, where lavapipe inlines the
  // values into the shader and recompiles it (seconds) for every new frame,
  // or a storage buffer, which llvmpipe reads in a loop over the lanes (the
  // frame's 128 bytes were 8 % of a depth pixel's instructions).
  kBindingFrame = 0,      // uniform texel buffer: one FrameParams (kFrameTexels)
  // The big arrays are uniform texel buffers of RGBA32UI texels (a WideNode
  // is 8, a TriGeom or TriShade 3): llvmpipe gathers a texel fetch with eight
  // vector loads, where it reads a storage buffer one lane and one component
  // at a time in a loop (Mesa 22, lp_bld_nir_soa.c): primary rays 1.4x faster.
  kBindingNodes = 1,      // uniform texel buffer[kMaxChunks]: WideNode chunks
  kBindingTriGeom = 2,    // uniform texel buffer[kMaxChunks]: TriGeom chunks
  kBindingTriShade = 3,   // uniform texel buffer[kMaxChunks]: TriShade chunks
  // The small arrays too, whole (one view each): shading read a Material and
  // a Light lane by lane from storage buffers, and every sample its offset.
  kBindingMaterials = 4,  // uniform texel buffer: Material[] (kMaterialTexels each)
  kBindingLights = 5,     // uniform texel buffer: Light[] (kLightTexels each)
  kBindingSamples = 6,    // uniform texel buffer: vec2[] sub-pixel offsets, kSamplesPerTexel a texel
  kBindingPixels = 7,     // dynamic storage buffer: PixelOut[] of one tile
  kBindingStates = 8,     // dynamic storage buffer: PixelState[] of one tile
  kBindingStatus = 9,     // storage buffer: unfinished and broken pixel counts
  // Patch mode (issue 13): PatchGeom records as texels, one element a texel
  // (the records are 24 texels, larger than any chunked element, and would
  // shrink every array's chunks), and the SubPatch pieces.
  kBindingPatches = 10,    // uniform texel buffer[kMaxChunks]: PatchGeom texels
  kBindingSubPatches = 11  // uniform texel buffer[kMaxChunks]: SubPatch chunks
SMOOTHRT_END_BINDINGS()

// Each big array is bound as up to kMaxChunks texel buffers of 2^kChunkShift
// elements, so no single binding exceeds maxTexelBufferElements.
SMOOTHRT_CONST kMaxChunks = 8u;
// Bytes of an RGBA32UI texel, and of each 16-byte word trace.comp stores.
SMOOTHRT_CONST kTexelBytes = 16u;
// Texels per element of each chunked array.
SMOOTHRT_CONST kNodeTexels = 8u;
SMOOTHRT_CONST kTriGeomTexels = 3u;
SMOOTHRT_CONST kTriShadeTexels = 3u;
SMOOTHRT_CONST kPatchTexels = 24u;  // texels of one PatchGeom in the kBindingPatches array
SMOOTHRT_CONST kSubPatchTexels = 1u;
SMOOTHRT_CONST kFrameTexels = 8u;  // the one FrameParams
SMOOTHRT_CONST kMaterialTexels = 3u;
SMOOTHRT_CONST kLightTexels = 2u;
SMOOTHRT_CONST kSamplesPerTexel = 2u;  // an odd count's last texel is padded
// 16-byte words of each pixel's PixelOut and PixelState, which trace.comp
// stores and loads as words (llvmpipe pays per store instruction, per lane).
SMOOTHRT_CONST kPixelOutWords = 3u;
SMOOTHRT_CONST kPixelStateWords = 16u;
SMOOTHRT_CONST kStatePhaseWord = 7u;  // PixelState::phase is this word's w
// Specialization constant ids: the chunk shift, and how many chunks the
// current scene uses. The count lets the compiler drop the unused chunks'
// branches: llvmpipe runs every branch of an if-chain under a mask, and
// with eight of them traversal was 3.5x slower.
SMOOTHRT_CONST kSpecChunkShift = 0u;
SMOOTHRT_CONST kSpecChunkCount = 1u;
// And FrameParams.mode (kModeColor, kModePrimary or kModeDepthIds), for the same reason:
// primary rays ran 1.4x faster without the masked-off shading code.
SMOOTHRT_CONST kSpecMode = 2u;
// Division and square root: exact routines (1) or the device's own (0); and
// SMOOTHRT_VK_IMPRECISE's ulps (0: none), see shaders/kernel/math.glsl.
SMOOTHRT_CONST kSpecExactMath = 3u;
SMOOTHRT_CONST kSpecImpreciseUlps = 4u;
// Which kinds of primitive the scene's leaves hold (kLeafKind* bits): a scene
// of triangles compiles the patch pieces' intersection and shading away,
// which llvmpipe ran under an empty mask at every leaf (primary rays up to 2x
// slower), and a scene of quad patches only compiles the PN triangle's
// evaluation away, and the other way round (a depth pixel of the quad bunny
// 9 % fewer instructions).
SMOOTHRT_CONST kSpecLeafKinds = 5u;
SMOOTHRT_CONST kLeafKindTriangles = 1u;
SMOOTHRT_CONST kLeafKindQuadPatches = 2u;  // pieces of bicubic patches (gpu::kPatchQuad)
SMOOTHRT_CONST kLeafKindTriPatches = 4u;   // pieces of PN triangles (gpu::kPatchTriangle)
SMOOTHRT_CONST kLeafKindSubPatches = kLeafKindQuadPatches | kLeafKindTriPatches;
SMOOTHRT_CONST kLeafKindsAll = kLeafKindTriangles | kLeafKindSubPatches;
// Whether the dispatch is a later round (pixels resume their saved state) or
// the first (every pixel starts): llvmpipe ran the masked-off resume read of
// the 256-byte state in every first round (primary rays 1.1-1.2x slower).
SMOOTHRT_CONST kSpecResumeRound = 6u;
// Whether exact division and square root first check the device's own result
// (1: a GPU's warp skips the full routine when no lane needs it) or run the
// full routine alone (0: a CPU device such as lavapipe runs both sides of
// every branch under a mask, so the check only added to the full routine's
// cost: without it a shaded frame runs 11 % fewer instructions, a depth
// frame 6 %). Same bits either way.
SMOOTHRT_CONST kSpecExactCheck = 7u;

#undef SMOOTHRT_START_BINDINGS
#undef SMOOTHRT_END_BINDINGS
#undef SMOOTHRT_CONST
#ifdef __cplusplus
}  // namespace smoothrt::vk
#endif
#endif  // SMOOTHRT_TRACE_BINDINGS_H
