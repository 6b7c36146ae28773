#include "vulkan/vk_pipeline.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpu_layout/gpu_layout.h"
#include "vulkan/vk_instance.h"
#include "trace_spv.h"  // generated: const uint32_t kTraceSpirv[]

namespace smoothrt::vk {
namespace {

struct BindingShape {
  std::uint32_t binding;
  VkDescriptorType type;
  std::uint32_t count;
};

constexpr VkDescriptorType kTexels = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;

constexpr std::array<BindingShape, 12> kBindings = {{
    {kBindingFrame, kTexels, 1},
    {kBindingNodes, kTexels, kMaxChunks},
    {kBindingTriGeom, kTexels, kMaxChunks},
    {kBindingTriShade, kTexels, kMaxChunks},
    {kBindingMaterials, kTexels, 1},
    {kBindingLights, kTexels, 1},
    {kBindingSamples, kTexels, 1},
    {kBindingPixels, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, 1},
    {kBindingStates, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, 1},
    {kBindingStatus, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1},
    {kBindingPatches, kTexels, kMaxChunks},
    {kBindingSubPatches, kTexels, kMaxChunks},
}};

// The device check (vk_instance.cpp) asks for what these bindings take.
constexpr std::uint32_t descriptors(bool texel_buffers) {
  std::uint32_t count = 0;
  for (const BindingShape& shape : kBindings)
    if ((shape.type == kTexels) == texel_buffers) count += shape.count;
  return count;
}
static_assert(descriptors(true) == kTexelBuffersNeeded);
static_assert(descriptors(false) == kStorageBuffersNeeded);

}  // namespace

TracePipeline::TracePipeline(const Device& device, std::uint32_t chunk_shift,
                             const KernelMath& math)
    : device_(device), chunk_shift_(chunk_shift), math_(math) {
  try {
    create();
  } catch (...) {
    destroy();  // a constructor that throws gets no destructor call
    throw;
  }
}

void TracePipeline::create() {
  const VkDevice vk_device = device_.handle();
  const Device& device = device_;

  std::vector<VkDescriptorSetLayoutBinding> bindings;
  std::uint32_t storage = 0, dynamic = 0, texels = 0;
  for (const BindingShape& shape : kBindings) {
    bindings.push_back({.binding = shape.binding,
                        .descriptorType = shape.type,
                        .descriptorCount = shape.count,
                        .stageFlags = VK_SHADER_STAGE_COMPUTE_BIT});
    if (shape.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) storage += shape.count;
    if (shape.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC) dynamic += shape.count;
    if (shape.type == kTexels) texels += shape.count;
  }
  VkDescriptorSetLayoutCreateInfo set_info{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
      .bindingCount = std::uint32_t(bindings.size()),
      .pBindings = bindings.data()};
  device.check(vkCreateDescriptorSetLayout(vk_device, &set_info, nullptr, &set_layout_),
               "vkCreateDescriptorSetLayout");

  const VkPushConstantRange push{.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT,
                                 .offset = 0,
                                 .size = sizeof(gpu::TileParams)};
  VkPipelineLayoutCreateInfo layout_info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                         .setLayoutCount = 1,
                                         .pSetLayouts = &set_layout_,
                                         .pushConstantRangeCount = 1,
                                         .pPushConstantRanges = &push};
  device.check(vkCreatePipelineLayout(vk_device, &layout_info, nullptr, &layout_),
               "vkCreatePipelineLayout");

  const std::vector<std::uint32_t> spirv =
      with_float_controls(kTraceSpirv, device.float_controls());
  VkShaderModuleCreateInfo module_info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                       .codeSize = spirv.size() * sizeof(std::uint32_t),
                                       .pCode = spirv.data()};
  device.check(vkCreateShaderModule(vk_device, &module_info, nullptr, &module_),
               "vkCreateShaderModule");

  const std::array<VkDescriptorPoolSize, 3> sizes = {{
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, storage},
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, dynamic},
      {kTexels, texels},
  }};
  VkDescriptorPoolCreateInfo pool_info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                       .maxSets = 1,
                                       .poolSizeCount = std::uint32_t(sizes.size()),
                                       .pPoolSizes = sizes.data()};
  device.check(vkCreateDescriptorPool(vk_device, &pool_info, nullptr, &pool_),
               "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                    .descriptorPool = pool_,
                                    .descriptorSetCount = 1,
                                    .pSetLayouts = &set_layout_};
  device.check(vkAllocateDescriptorSets(vk_device, &alloc, &set_), "vkAllocateDescriptorSets");
}

VkPipeline TracePipeline::create_pipeline(const PipelineVariant& variant) const {
  struct Constants {
    std::uint32_t chunk_shift, chunk_count, mode;
    VkBool32 exact_math;
    std::uint32_t imprecise_ulps, leaf_kinds;
    VkBool32 resume_round, exact_check;
  } constants{chunk_shift_,
              variant.chunk_count,
              variant.mode,
              math_.exact ? VK_TRUE : VK_FALSE,
              math_.imprecise_ulps,
              variant.leaf_kinds,
              variant.resume_round ? VK_TRUE : VK_FALSE,
              math_.exact_check ? VK_TRUE : VK_FALSE};
  const std::array<VkSpecializationMapEntry, 8> entries = {{
      {.constantID = kSpecChunkShift,
       .offset = offsetof(Constants, chunk_shift),
       .size = sizeof(std::uint32_t)},
      {.constantID = kSpecChunkCount,
       .offset = offsetof(Constants, chunk_count),
       .size = sizeof(std::uint32_t)},
      {.constantID = kSpecMode, .offset = offsetof(Constants, mode), .size = sizeof(std::uint32_t)},
      {.constantID = kSpecExactMath,
       .offset = offsetof(Constants, exact_math),
       .size = sizeof(VkBool32)},
      {.constantID = kSpecImpreciseUlps,
       .offset = offsetof(Constants, imprecise_ulps),
       .size = sizeof(std::uint32_t)},
      {.constantID = kSpecLeafKinds,
       .offset = offsetof(Constants, leaf_kinds),
       .size = sizeof(std::uint32_t)},
      {.constantID = kSpecResumeRound,
       .offset = offsetof(Constants, resume_round),
       .size = sizeof(VkBool32)},
      {.constantID = kSpecExactCheck,
       .offset = offsetof(Constants, exact_check),
       .size = sizeof(VkBool32)},
  }};
  const VkSpecializationInfo specialization{.mapEntryCount = std::uint32_t(entries.size()),
                                            .pMapEntries = entries.data(),
                                            .dataSize = sizeof constants,
                                            .pData = &constants};
  VkComputePipelineCreateInfo pipeline_info{
      .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
      .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                .module = module_,
                .pName = "main",
                .pSpecializationInfo = &specialization},
      .layout = layout_};
  VkPipeline pipeline = VK_NULL_HANDLE;
  device_.check(vkCreateComputePipelines(device_.handle(), VK_NULL_HANDLE, 1, &pipeline_info,
                                         nullptr, &pipeline),
                "vkCreateComputePipelines");
  return pipeline;
}

void TracePipeline::use_variant(std::uint32_t chunk_count, std::uint32_t mode,
                                std::uint32_t leaf_kinds) {
  if (chunk_count < 1 || chunk_count > kMaxChunks || mode >= kModes || leaf_kinds < 1 ||
      leaf_kinds > kLeafKindsAll)
    throw std::invalid_argument("TracePipeline: chunk count " + std::to_string(chunk_count) +
                                ", mode " + std::to_string(mode) + ", leaf kinds " +
                                std::to_string(leaf_kinds));
  current_ = PipelineVariant{chunk_count, mode, leaf_kinds, false};
}

PipelineVariant TracePipeline::round_variant(bool resume_round) const {
  if (!current_) throw std::logic_error("TracePipeline: no variant chosen yet");
  PipelineVariant variant = *current_;
  variant.resume_round = resume_round;
  return variant;
}

bool TracePipeline::prepare_round(bool resume_round) {
  const PipelineVariant variant = round_variant(resume_round);
  VkPipeline& pipeline = pipelines_[slot_of(variant)];
  if (pipeline != VK_NULL_HANDLE) return false;
  pipeline = create_pipeline(variant);
  return true;
}

std::size_t TracePipeline::slot_of(const PipelineVariant& v) {
  static_assert(kLeafKindsAll == (kLeafKindTriangles | kLeafKindQuadPatches | kLeafKindTriPatches),
                "leaf-kind masks 1 to kLeafKindsAll index the variants");
  return ((std::size_t(v.leaf_kinds - 1) * kModes + v.mode) * kMaxChunks + v.chunk_count - 1) * 2 +
         (v.resume_round ? 1 : 0);
}

TracePipeline::~TracePipeline() { destroy(); }

void TracePipeline::destroy() {
  const VkDevice vk_device = device_.handle();
  if (pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(vk_device, pool_, nullptr);  // frees set_
  for (VkPipeline& pipeline : pipelines_) {
    if (pipeline != VK_NULL_HANDLE) vkDestroyPipeline(vk_device, pipeline, nullptr);
    pipeline = VK_NULL_HANDLE;
  }
  current_.reset();
  if (module_ != VK_NULL_HANDLE) vkDestroyShaderModule(vk_device, module_, nullptr);
  if (layout_ != VK_NULL_HANDLE) vkDestroyPipelineLayout(vk_device, layout_, nullptr);
  if (set_layout_ != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(vk_device, set_layout_, nullptr);
  pool_ = VK_NULL_HANDLE;
  module_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  set_layout_ = VK_NULL_HANDLE;
}

void TracePipeline::write(const TraceDescriptors& d) const {
  // Gather every VkDescriptorBufferInfo first, then point the writes at them
  // (the vector must not grow once a write holds a pointer into it).
  struct Group {
    std::uint32_t binding;
    VkDescriptorType type;
    std::size_t first, count;
  };
  std::vector<VkDescriptorBufferInfo> infos;
  std::vector<Group> groups;
  auto add = [&](std::uint32_t binding, VkDescriptorType type, const BufferRange* ranges,
                 std::size_t count) {
    groups.push_back({binding, type, infos.size(), count});
    for (std::size_t i = 0; i < count; ++i)
      infos.push_back({.buffer = ranges[i].buffer, .offset = 0, .range = ranges[i].range});
  };
  const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  const VkDescriptorType dynamic = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC;
  add(kBindingPixels, dynamic, &d.pixels, 1);
  add(kBindingStates, dynamic, &d.states, 1);
  add(kBindingStatus, storage, &d.status, 1);

  std::vector<VkWriteDescriptorSet> writes;
  for (const Group& g : groups)
    writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                      .dstSet = set_,
                      .dstBinding = g.binding,
                      .dstArrayElement = 0,
                      .descriptorCount = std::uint32_t(g.count),
                      .descriptorType = g.type,
                      .pBufferInfo = infos.data() + g.first});
  auto add_texels = [&](std::uint32_t binding, const VkBufferView* views, std::uint32_t count) {
    writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                      .dstSet = set_,
                      .dstBinding = binding,
                      .dstArrayElement = 0,
                      .descriptorCount = count,
                      .descriptorType = kTexels,
                      .pTexelBufferView = views});
  };
  add_texels(kBindingFrame, &d.frame, 1);
  add_texels(kBindingMaterials, &d.materials, 1);
  add_texels(kBindingLights, &d.lights, 1);
  add_texels(kBindingSamples, &d.samples, 1);
  add_texels(kBindingNodes, d.nodes.data(), kMaxChunks);
  add_texels(kBindingTriGeom, d.tri_geom.data(), kMaxChunks);
  add_texels(kBindingTriShade, d.tri_shade.data(), kMaxChunks);
  add_texels(kBindingPatches, d.patches.data(), kMaxChunks);
  add_texels(kBindingSubPatches, d.sub_patches.data(), kMaxChunks);
  vkUpdateDescriptorSets(device_.handle(), std::uint32_t(writes.size()), writes.data(), 0,
                         nullptr);
}

void TracePipeline::bind_pipeline(VkCommandBuffer commands, bool resume_round) const {
  const VkPipeline pipeline = pipelines_[slot_of(round_variant(resume_round))];
  if (pipeline == VK_NULL_HANDLE)
    throw std::logic_error("TracePipeline: bind_pipeline before prepare_round");
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
}

void TracePipeline::bind_set(VkCommandBuffer commands, std::uint32_t pixels_offset,
                             std::uint32_t states_offset) const {
  const std::array<std::uint32_t, 2> offsets = {pixels_offset, states_offset};  // binding order
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_,
                          std::uint32_t(offsets.size()), offsets.data());
}

}  // namespace smoothrt::vk
