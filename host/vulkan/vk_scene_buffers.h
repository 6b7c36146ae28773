// The PackedScene on the device: the big arrays (nodes, tri_geom, tri_shade,
// the patches as texels and their pieces)
// as texel buffers split into chunks of 2^chunk_shift elements so that no
// view exceeds maxTexelBufferElements, and FrameParams, the materials, the
// lights and the samples whole as one texel buffer each.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "render/packed_scene.h"
#include "vulkan/vk_buffers.h"
#include "vulkan/vk_pipeline.h"

namespace smoothrt::vk {

// The largest chunk shift whose chunks of the biggest element type stay
// within maxTexelBufferElements, maxMemoryAllocationSize (0: unknown) and
// texelFetch's int coordinate.
std::uint32_t max_chunk_shift(std::uint32_t max_texel_buffer_elements,
                              VkDeviceSize max_allocation_size);
inline std::uint32_t max_chunk_shift(const Device& device) {
  return max_chunk_shift(device.limits().maxTexelBufferElements, device.max_allocation_size());
}

// The largest device-local heap: where the scene buffers go.
VkDeviceSize device_local_heap_size(const Device& device);

// Bytes of all the scene's arrays and its FrameParams.
VkDeviceSize scene_upload_bytes(const PackedScene& scene);

// The kinds of primitive the scene's BVH leaves hold (kLeafKind* bits:
// triangles, pieces of quad patches, pieces of PN triangles): the pipeline
// variant's kLeafKinds. A scene with none gets kLeafKindsAll.
std::uint32_t leaf_kinds(const PackedScene& scene);

// Bytes of device memory a scene takes, and why it does not fit (empty when
// it does). `extra_bytes` is what the tracer needs besides the scene.
struct SceneFootprint {
  VkDeviceSize device_bytes = 0;
  std::string problem;
};
SceneFootprint scene_footprint(const PackedScene& scene, const Device& device,
                               std::uint32_t chunk_shift, VkDeviceSize extra_bytes);

// Throws std::invalid_argument when the arrays disagree with FrameParams in a
// way that would make the kernel read out of bounds.
void check_scene_consistency(const PackedScene& scene);

class SceneBuffers {
 public:
  SceneBuffers(const Device& device, std::uint32_t chunk_shift);

  // (Re)allocates where the old buffers are too small and uploads `scene`
  // through `staging`. The caller has checked the footprint.
  void upload(const PackedScene& scene, Buffer& staging);

  // Chunks the uploaded scene's longest array takes (at least 1).
  std::uint32_t chunk_count() const { return chunk_count_; }

  // The scene's bindings; `dummy_texels` stands in for empty
  // arrays and unused chunks.
  void fill(TraceDescriptors& descriptors, VkBufferView dummy_texels) const;

 private:
  // One chunked array: its buffers and, where the scene uses a chunk, the
  // view of the bytes it uses (a null view: bind the dummy).
  struct Chunks {
    std::array<Buffer, kMaxChunks> buffers;
    std::array<TexelView, kMaxChunks> views;
  };
  template <class Array>  // a std::vector of one of the chunked element types
  void upload_chunked(Uploader& uploader, Chunks& chunks, const Array& data, const char* label);

  const Device& device_;
  std::uint32_t chunk_shift_;
  std::uint32_t chunk_count_ = 1;
  Buffer frame_, materials_, lights_, samples_;
  TexelView frame_view_, materials_view_, lights_view_, samples_view_;
  Chunks nodes_, tri_geom_, tri_shade_, patches_, sub_patches_;
};

}  // namespace smoothrt::vk
