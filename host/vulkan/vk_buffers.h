// Buffers with their own memory, and the staging path that fills
// device-local buffers from host arrays.
#pragma once

#include <cstdint>
#include <vector>

#include "vulkan/vk_device.h"

namespace smoothrt::vk {

enum class MemoryUse {
  kDeviceLocal,  // read or written by the shader only
  kUpload,       // host writes, the GPU copies from it (staging)
  kReadback,     // the GPU copies into it, the host reads
};

class Buffer {
 public:
  Buffer() = default;
  // Throws RuntimeError naming the device and the size when memory runs out.
  Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
         const char* label);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;

  explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }
  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  // Host pointer of kUpload / kReadback buffers (coherent memory); null otherwise.
  void* mapped() const { return mapped_; }

 private:
  void release();

  const Device* device_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

// A VkBufferView of RGBA32UI texels over the first `range` bytes of a
// buffer made with VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT: how the shader
// sees the chunked scene arrays (trace_bindings.h says why).
class TexelView {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_UINT;

  TexelView() = default;
  TexelView(const Device& device, VkBuffer buffer, VkDeviceSize range);
  ~TexelView();
  TexelView(TexelView&& other) noexcept;
  TexelView& operator=(TexelView&& other) noexcept;

  VkBufferView handle() const { return view_; }
  VkDeviceSize range() const { return range_; }

 private:
  const Device* device_ = nullptr;
  VkBufferView view_ = VK_NULL_HANDLE;
  VkDeviceSize range_ = 0;
};

// Keeps `buffer` if it already holds `size` bytes with the same usage,
// replaces it otherwise: lets trace() reuse device memory across calls.
void ensure_buffer(Buffer& buffer, const Device& device, VkDeviceSize size,
                   VkBufferUsageFlags usage, MemoryUse use, const char* label);

// Copies host arrays into device-local buffers through one staging buffer,
// filling it, flushing (one submission) and refilling as often as needed.
class Uploader {
 public:
  Uploader(const Device& device, Buffer& staging);
  void upload(const Buffer& dst, const void* data, VkDeviceSize size);
  // Submits what is queued and makes it visible to compute shaders.
  void finish();

 private:
  struct Copy {
    VkBuffer dst;
    VkBufferCopy region;
  };
  void flush(bool last);

  const Device& device_;
  Buffer& staging_;
  VkDeviceSize used_ = 0;
  std::vector<Copy> copies_;
};

}  // namespace smoothrt::vk
