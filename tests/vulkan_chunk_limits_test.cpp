// The chunk shift a device's limits allow, without a device: what decides
// how big a scene a Vulkan device can take and that no texel index
// overflows the int texelFetch takes.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "gpu_layout/gpu_layout.h"
#include "vulkan/vk_scene_buffers.h"

namespace smoothrt::vk {
namespace {

// Texels of the largest chunked element (the BVH's WideNode: 128 bytes).
constexpr std::uint64_t kLargestTexels = sizeof(gpu::WideNode) / 16;

TEST(VulkanChunkLimits, LavapipeLimitsGiveTwoToThe24Elements) {
  // lavapipe (Mesa 22.3): 2^27 texels per view, 2 GiB per allocation: 2^24
  // nodes of 8 texels, and 8 chunks of 2^24 triangles, far past its memory.
  EXPECT_EQ(max_chunk_shift(1u << 27, VkDeviceSize(1) << 31), 24u);
}

TEST(VulkanChunkLimits, TheSpecMinimumStillGivesChunks) {
  // Vulkan's required minimum of 65536 texels: 2^13 eight-texel elements.
  EXPECT_EQ(max_chunk_shift(65536u, 0), 13u);
}

TEST(VulkanChunkLimits, TheAllocationLimitBindsWhenSmaller) {
  // 2^27 texels allowed, but allocations of at most 256 MiB: 128-byte
  // elements fit 2^21 (256 MiB), not 2^22 (512 MiB).
  EXPECT_EQ(max_chunk_shift(1u << 27, VkDeviceSize(256) << 20), 21u);
}

TEST(VulkanChunkLimits, UnlimitedTexelsStillFitTexelFetchsInt) {
  // Some drivers report 2^32 - 1 texels and no allocation limit.
  const std::uint32_t shift = max_chunk_shift(std::numeric_limits<std::uint32_t>::max(), 0);
  const std::uint64_t last_texel = (std::uint64_t(1) << shift) * kLargestTexels - 1;
  EXPECT_LE(last_texel, std::uint64_t(std::numeric_limits<std::int32_t>::max()));
  const std::uint64_t next_last = (std::uint64_t(1) << (shift + 1)) * kLargestTexels - 1;
  EXPECT_GT(next_last, std::uint64_t(std::numeric_limits<std::int32_t>::max()));
}

}  // namespace
}  // namespace smoothrt::vk
