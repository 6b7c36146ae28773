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

// Texels of the largest chunked element (TriGeom and TriShade: 48 bytes).
constexpr std::uint64_t kLargestTexels = sizeof(gpu::TriGeom) / 16;

TEST(VulkanChunkLimits, LavapipeLimitsGiveTwoToThe25Elements) {
  // lavapipe (Mesa 22.3): 2^27 texels per view, 2 GiB per allocation.
  EXPECT_EQ(max_chunk_shift(1u << 27, VkDeviceSize(1) << 31), 25u);
}

TEST(VulkanChunkLimits, TheSpecMinimumStillGivesChunks) {
  // Vulkan's required minimum of 65536 texels: 2^14 three-texel elements.
  EXPECT_EQ(max_chunk_shift(65536u, 0), 14u);
}

TEST(VulkanChunkLimits, TheAllocationLimitBindsWhenSmaller) {
  // 2^27 texels allowed, but allocations of at most 256 MiB: 48-byte
  // elements fit 2^22 (192 MiB), not 2^23 (384 MiB).
  EXPECT_EQ(max_chunk_shift(1u << 27, VkDeviceSize(256) << 20), 22u);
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
