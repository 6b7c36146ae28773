// The compute pipeline (trace.comp with its chunk shift, chunk count, frame
// mode, leaf kinds, round and kernel math specialised; one per count, mode,
// kinds and round, made when a trace first needs it; the SPIR-V declares the
// device's float controls), its descriptor set layout and the single
// descriptor set the tracer rewrites.
#pragma once

#include <array>
#include <optional>
#include <cstdint>

#include "vulkan/trace_bindings.h"
#include "vulkan/vk_device.h"

namespace smoothrt::vk {

// A buffer range bound to one descriptor.
struct BufferRange {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize range = VK_WHOLE_SIZE;
};

// How the kernel divides and takes square roots (shaders/kernel/math.glsl).
struct KernelMath {
  bool exact = true;                 // correctly rounded routines, or the device's own
  // With `exact`: check the device's own result before the full routine (a
  // GPU), or run the full routine alone (a CPU device; kSpecExactCheck).
  bool exact_check = true;
  std::uint32_t imprecise_ulps = 0;  // the device's own made off by up to this many ulp
};

// What one trace binds, by kind of descriptor (trace_bindings.h has the order).
struct TraceDescriptors {
  VkBufferView frame = VK_NULL_HANDLE;
  VkBufferView materials = VK_NULL_HANDLE, lights = VK_NULL_HANDLE, samples = VK_NULL_HANDLE;
  std::array<VkBufferView, kMaxChunks> nodes{}, tri_geom{}, tri_shade{}, patches{}, sub_patches{};
  BufferRange pixels, states;  // one tile's slot; the offset is dynamic
  BufferRange status;          // the round's unfinished and broken pixel counts
};

// What one pipeline is specialised for, besides the kernel math.
struct PipelineVariant {
  std::uint32_t chunk_count = 1;  // 1 to kMaxChunks
  std::uint32_t mode = 0;         // FrameParams.mode
  std::uint32_t leaf_kinds = kLeafKindsAll;
  bool resume_round = false;      // a later round: pixels resume their saved state
};

class TracePipeline {
 public:
  TracePipeline(const Device& device, std::uint32_t chunk_shift, const KernelMath& math);
  ~TracePipeline();
  TracePipeline(const TracePipeline&) = delete;
  TracePipeline& operator=(const TracePipeline&) = delete;

  // Makes the pipelines for scenes of `chunk_count` chunks (1 to kMaxChunks),
  // FrameParams.mode `mode` and leaf kinds `leaf_kinds` (kLeafKind* bits, not
  // 0) the ones prepare_round makes and bind_pipeline binds.
  void use_variant(std::uint32_t chunk_count, std::uint32_t mode, std::uint32_t leaf_kinds);
  // Makes the variant's pipeline for the first round or the later ones if it
  // is not made yet; returns whether it is new (lavapipe compiles at the first
  // dispatch, so warm it up). The later rounds' is made only when a trace
  // first resumes a pixel: most never do.
  bool prepare_round(bool resume_round);

  // Rewrites the descriptor set; no submitted work may still use it.
  void write(const TraceDescriptors& descriptors) const;
  // Binds the variant's pipeline for that round (prepare_round made it).
  void bind_pipeline(VkCommandBuffer commands, bool resume_round) const;
  // Binds the set with the pixel and state slots at these byte offsets.
  void bind_set(VkCommandBuffer commands, std::uint32_t pixels_offset,
                std::uint32_t states_offset) const;
  VkPipelineLayout layout() const { return layout_; }

 private:
  void create();
  VkPipeline create_pipeline(const PipelineVariant& variant) const;
  // The variant's slot in pipelines_.
  static std::size_t slot_of(const PipelineVariant& variant);
  // The variant in use (use_variant) for that round.
  PipelineVariant round_variant(bool resume_round) const;
  void destroy();

  static constexpr std::uint32_t kModes = 3;  // kModeColor, kModePrimary, kModeDepthIds

  const Device& device_;
  std::uint32_t chunk_shift_;
  KernelMath math_;
  std::optional<PipelineVariant> current_;  // use_variant's, for the first round
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkShaderModule module_ = VK_NULL_HANDLE;
  // Leaf kinds run 1 to kLeafKindsAll (0 is never a variant), rounds 2.
  std::array<VkPipeline, 2 * kLeafKindsAll * kModes * kMaxChunks> pipelines_{};
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace smoothrt::vk
