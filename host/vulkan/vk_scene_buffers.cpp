#include "vulkan/vk_scene_buffers.h"

#include <algorithm>
#include <limits>
#include <span>
#include <stdexcept>

namespace smoothrt::vk {
namespace {

static_assert(sizeof(gpu::WideNode) == kNodeTexels * kTexelBytes);
static_assert(sizeof(gpu::TriGeom) == kTriGeomTexels * kTexelBytes);
static_assert(sizeof(gpu::TriShade) == kTriShadeTexels * kTexelBytes);
static_assert(sizeof(gpu::FrameParams) == kFrameTexels * kTexelBytes);
static_assert(sizeof(gpu::Material) == kMaterialTexels * kTexelBytes);
static_assert(sizeof(gpu::Light) == kLightTexels * kTexelBytes);
static_assert(sizeof(glm::vec2) * kSamplesPerTexel == kTexelBytes);
static_assert(sizeof(gpu::PatchGeom) == kPatchTexels * kTexelBytes);
static_assert(sizeof(gpu::SubPatch) == kSubPatchTexels * kTexelBytes);
// Patches are chunked texel by texel, so they are not among the elements.
constexpr VkDeviceSize kLargestChunkedElement = std::max(
    {sizeof(gpu::WideNode), sizeof(gpu::TriGeom), sizeof(gpu::TriShade), sizeof(gpu::SubPatch)});

// The patch records as the texels the shader fetches one by one.
std::span<const glm::uvec4> patch_texels(const std::vector<gpu::PatchGeom>& patches) {
  return {reinterpret_cast<const glm::uvec4*>(patches.data()), patches.size() * kPatchTexels};
}
// 1 << shift must stay a valid uint in GLSL; the int cap of max_chunk_shift
// binds first today (at 29), this guards the loop if that cap ever goes.
constexpr std::uint32_t kMaxChunkShift = 30;

constexpr VkBufferUsageFlags kTexelUsage =
    VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

VkDeviceSize chunk_capacity(std::uint32_t chunk_shift) { return VkDeviceSize(1) << chunk_shift; }

std::size_t chunks_needed(std::size_t count, std::uint32_t chunk_shift) {
  return std::size_t((count + chunk_capacity(chunk_shift) - 1) >> chunk_shift);
}

// Texels of `count` sample offsets, kSamplesPerTexel a texel (the last one
// padded when the count is odd).
std::size_t sample_texels(std::size_t count) {
  return (count + kSamplesPerTexel - 1) / kSamplesPerTexel;
}

// `used` bytes from `data` into `buffer` (grown if it is too small), seen
// through `view`; no view when there are none (the caller binds the dummy).
void upload_texels(const Device& device, Uploader& uploader, Buffer& buffer, TexelView& view,
                   const void* data, VkDeviceSize used, const char* label) {
  if (used == 0) {
    view = TexelView();
    return;
  }
  if (!buffer || buffer.size() < used) view = TexelView();  // before its buffer goes
  ensure_buffer(buffer, device, used, kTexelUsage, MemoryUse::kDeviceLocal, label);
  if (view.handle() == VK_NULL_HANDLE || view.range() != used)
    view = TexelView(device, buffer.handle(), used);
  uploader.upload(buffer, data, used);
}

}  // namespace

VkDeviceSize device_local_heap_size(const Device& device) {
  VkDeviceSize largest = 0;
  const VkPhysicalDeviceMemoryProperties& memory = device.memory();
  for (std::uint32_t i = 0; i < memory.memoryHeapCount; ++i)
    if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      largest = std::max(largest, memory.memoryHeaps[i].size);
  return largest;
}

VkDeviceSize scene_upload_bytes(const PackedScene& s) {
  return VkDeviceSize(scene_device_bytes(s));
}

std::uint32_t leaf_kinds(const PackedScene& scene) {
  std::uint32_t kinds = scene.tri_geom.empty() ? 0u : kLeafKindTriangles;
  if (!scene.sub_patches.empty()) {
    std::uint32_t patch_kinds = 0u;
    for (const gpu::PatchGeom& patch : scene.patches)
      patch_kinds |= patch.header.kind == gpu::kPatchQuad ? kLeafKindQuadPatches : kLeafKindTriPatches;
    kinds |= patch_kinds == 0u ? kLeafKindSubPatches : patch_kinds;
  }
  return kinds == 0u ? kLeafKindsAll : kinds;
}

std::uint32_t max_chunk_shift(std::uint32_t max_texel_buffer_elements,
                              VkDeviceSize max_allocation_size) {
  VkDeviceSize limit = VkDeviceSize(max_texel_buffer_elements) * kTexelBytes;
  if (max_allocation_size > 0) limit = std::min(limit, max_allocation_size);
  // texelFetch takes an int: some drivers allow 2^32 - 1 texels; a view of
  // 2^31 still ends at index INT_MAX.
  limit = std::min(limit,
                   (VkDeviceSize(std::numeric_limits<std::int32_t>::max()) + 1) * kTexelBytes);
  std::uint32_t shift = 0;
  while (shift < kMaxChunkShift && (chunk_capacity(shift + 1) * kLargestChunkedElement) <= limit)
    ++shift;
  return shift;
}

void check_scene_consistency(const PackedScene& s) {
  const gpu::FrameParams& f = s.frame;
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("PackedScene is inconsistent: " + what);
  };
  if (std::size_t(f.node_count) != s.nodes.size())
    fail("frame.node_count " + std::to_string(f.node_count) + " but " +
         std::to_string(s.nodes.size()) + " nodes");
  if (s.tri_shade.size() != s.tri_geom.size())
    fail(std::to_string(s.tri_geom.size()) + " tri_geom but " +
         std::to_string(s.tri_shade.size()) + " tri_shade");
  if (f.light_count > s.lights.size())
    fail("frame.light_count " + std::to_string(f.light_count) + " but " +
         std::to_string(s.lights.size()) + " lights");
  if (f.mode != gpu::kModeColor && f.mode != gpu::kModePrimary && f.mode != gpu::kModeDepthIds)
    fail("frame.mode " + std::to_string(f.mode));
  const std::size_t samples = gpu::samples_per_pixel(f.mode, f.spp);
  if (s.samples.size() < samples)
    fail(std::to_string(samples) + " samples per pixel but " + std::to_string(s.samples.size()) +
         " sample offsets");
  if (std::size_t(f.sub_patch_count) != s.sub_patches.size())
    fail("frame.sub_patch_count " + std::to_string(f.sub_patch_count) + " but " +
         std::to_string(s.sub_patches.size()) + " sub-patches");
  for (const gpu::SubPatch& piece : s.sub_patches)
    if (piece.patch_index >= s.patches.size())
      fail("a sub-patch of patch " + std::to_string(piece.patch_index) + " but " +
           std::to_string(s.patches.size()) + " patches");
  if (s.materials.empty() && (!s.tri_geom.empty() || !s.patches.empty())) fail("no materials");
}

SceneFootprint scene_footprint(const PackedScene& scene, const Device& device,
                               std::uint32_t chunk_shift, VkDeviceSize extra_bytes) {
  SceneFootprint footprint;
  footprint.device_bytes = scene_upload_bytes(scene) + extra_bytes;
  const std::string where = "the scene does not fit on Vulkan device '" + device.name() + "': ";
  const VkDeviceSize capacity = chunk_capacity(chunk_shift);

  auto check_array = [&](std::size_t count, VkDeviceSize element, const char* what,
                         const char* remedy = "Use a lower --level.") {
    if (!footprint.problem.empty() || chunks_needed(count, chunk_shift) <= kMaxChunks) return;
    footprint.problem =
        where + std::to_string(count) + " " + what + " take " + format_bytes(count * element) +
        ", more than " + std::to_string(kMaxChunks) + " texel buffers of " +
        std::to_string(capacity) + " (" + format_bytes(capacity * element) +
        ") can hold; maxTexelBufferElements is " +
        std::to_string(device.limits().maxTexelBufferElements) + ". " + remedy;
  };
  check_array(scene.nodes.size(), sizeof(gpu::WideNode), "BVH nodes");
  check_array(scene.tri_geom.size(), sizeof(gpu::TriGeom), "triangles (TriGeom)");
  check_array(scene.tri_shade.size(), sizeof(gpu::TriShade), "triangles (TriShade)");
  check_array(scene.patches.size() * kPatchTexels, kTexelBytes, "patch texels",
              "Trace fewer objects as patches.");
  check_array(scene.sub_patches.size(), sizeof(gpu::SubPatch), "sub-patches",
              "Trace fewer objects as patches.");
  // The small arrays are one texel buffer each, not chunked.
  auto check_whole = [&](std::size_t count, std::uint64_t texels, const char* what,
                         const char* remedy) {
    const std::uint32_t limit = device.limits().maxTexelBufferElements;
    if (!footprint.problem.empty() || texels <= limit) return;
    footprint.problem = where + std::to_string(count) + " " + what + " take " +
                        std::to_string(texels) + " texels, more than one texel buffer holds " +
                        "(maxTexelBufferElements is " + std::to_string(limit) + "). " + remedy;
  };
  check_whole(scene.materials.size(), std::uint64_t(scene.materials.size()) * kMaterialTexels,
              "materials", "Use fewer materials.");
  check_whole(scene.lights.size(), std::uint64_t(scene.lights.size()) * kLightTexels, "lights",
              "Use fewer lights.");
  check_whole(scene.samples.size(), sample_texels(scene.samples.size()), "sample offsets",
              "Use fewer samples per pixel.");

  const VkDeviceSize heap = device_local_heap_size(device);
  if (footprint.problem.empty() && footprint.device_bytes > heap)
    footprint.problem = where + "it needs an estimated " + format_bytes(footprint.device_bytes) +
                        " of device memory (" + std::to_string(scene.tri_geom.size()) +
                        " triangles, " + std::to_string(scene.nodes.size()) +
                        " BVH nodes), the largest device-local heap has " + format_bytes(heap) +
                        ". Use a lower --level.";
  return footprint;
}

SceneBuffers::SceneBuffers(const Device& device, std::uint32_t chunk_shift)
    : device_(device), chunk_shift_(chunk_shift) {}

template <class Array>
void SceneBuffers::upload_chunked(Uploader& uploader, Chunks& chunks, const Array& data,
                                  const char* label) {
  using T = typename Array::value_type;
  const std::size_t capacity = std::size_t(chunk_capacity(chunk_shift_));
  chunk_count_ = std::max(chunk_count_, std::uint32_t(chunks_needed(data.size(), chunk_shift_)));
  for (std::uint32_t c = 0; c < kMaxChunks; ++c) {
    const std::size_t first = std::min(data.size(), std::size_t(c) * capacity);
    const std::size_t count = std::min(data.size() - first, capacity);
    upload_texels(device_, uploader, chunks.buffers[c], chunks.views[c], data.data() + first,
                  VkDeviceSize(count) * sizeof(T), label);
  }
}

void SceneBuffers::upload(const PackedScene& scene, Buffer& staging) {
  Uploader uploader(device_, staging);
  upload_texels(device_, uploader, frame_, frame_view_, &scene.frame, sizeof(gpu::FrameParams),
                "FrameParams");

  // The small arrays whole, one view each.
  auto upload_whole = [&](Buffer& buffer, TexelView& view, const auto& data, const char* label) {
    upload_texels(device_, uploader, buffer, view, data.data(),
                  VkDeviceSize(data.size() * sizeof(data[0])), label);
  };
  upload_whole(materials_, materials_view_, scene.materials, "materials");
  upload_whole(lights_, lights_view_, scene.lights, "lights");
  // Whole texels of kSamplesPerTexel offsets: an odd count gets a zero pad.
  std::vector<glm::vec2> samples = scene.samples;
  samples.resize(sample_texels(samples.size()) * kSamplesPerTexel, glm::vec2(0.0f));
  upload_whole(samples_, samples_view_, samples, "samples");
  chunk_count_ = 1;
  upload_chunked(uploader, nodes_, scene.nodes, "BVH node");
  upload_chunked(uploader, tri_geom_, scene.tri_geom, "TriGeom");
  upload_chunked(uploader, tri_shade_, scene.tri_shade, "TriShade");
  upload_chunked(uploader, patches_, patch_texels(scene.patches), "PatchGeom");
  upload_chunked(uploader, sub_patches_, scene.sub_patches, "SubPatch");
  uploader.finish();
}

void SceneBuffers::fill(TraceDescriptors& d, VkBufferView dummy_texels) const {
  auto view_or_dummy = [&](const TexelView& view) {
    return view.handle() != VK_NULL_HANDLE ? view.handle() : dummy_texels;
  };
  d.frame = frame_view_.handle();
  d.materials = view_or_dummy(materials_view_);
  d.lights = view_or_dummy(lights_view_);
  d.samples = view_or_dummy(samples_view_);
  auto views = [&](const Chunks& chunks, std::array<VkBufferView, kMaxChunks>& out) {
    for (std::uint32_t c = 0; c < kMaxChunks; ++c) out[c] = view_or_dummy(chunks.views[c]);
  };
  views(nodes_, d.nodes);
  views(tri_geom_, d.tri_geom);
  views(tri_shade_, d.tri_shade);
  views(patches_, d.patches);
  views(sub_patches_, d.sub_patches);
}

}  // namespace smoothrt::vk
