#include "vulkan/vk_buffers.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace smoothrt::vk {
namespace {

// A memory type allowed by `type_bits` with all `required` flags, preferring
// one that also has `preferred` and none of `avoided`.
std::optional<std::uint32_t> find_memory_type(const VkPhysicalDeviceMemoryProperties& memory,
                                              std::uint32_t type_bits,
                                              VkMemoryPropertyFlags required,
                                              VkMemoryPropertyFlags preferred,
                                              VkMemoryPropertyFlags avoided) {
  std::optional<std::uint32_t> fallback;
  for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
    if (!(type_bits & (1u << i)) || (flags & required) != required) continue;
    if ((flags & preferred) == preferred && !(flags & avoided)) return i;
    if (!fallback) fallback = i;
  }
  return fallback;
}

// Failure injection for tests: SMOOTHRT_VK_FAIL_ALLOC=N makes the N-th device
// memory allocation of the process (counting from 1) fail with
// VK_ERROR_OUT_OF_DEVICE_MEMORY, as a full device would.
VkResult allocate_memory(VkDevice device, const VkMemoryAllocateInfo& info,
                         VkDeviceMemory* memory) {
  static const long fail_at = [] {
    const char* env = std::getenv("SMOOTHRT_VK_FAIL_ALLOC");
    return env != nullptr ? std::strtol(env, nullptr, 10) : 0L;
  }();
  static std::atomic<long> allocations{0};
  if (fail_at > 0 && ++allocations == fail_at) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  return vkAllocateMemory(device, &info, nullptr, memory);
}

}  // namespace

Buffer::Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
               const char* label)
    : device_(&device), size_(size) {
  const std::string what = std::string(label) + " buffer of " + format_bytes(size);
  VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                          .size = size,
                          .usage = usage,
                          .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
  device.check(vkCreateBuffer(device.handle(), &info, nullptr, &buffer_),
               "vkCreateBuffer (" + what + ")");
  try {
    VkMemoryRequirements requirements{};
    vkGetBufferMemoryRequirements(device.handle(), buffer_, &requirements);
    const VkMemoryPropertyFlags host =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    std::optional<std::uint32_t> type;
    switch (use) {
      case MemoryUse::kDeviceLocal:
        // Keep a small host-visible (BAR) heap free where there is another.
        type = find_memory_type(device.memory(), requirements.memoryTypeBits,
                                VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
        break;
      case MemoryUse::kUpload:
        type = find_memory_type(device.memory(), requirements.memoryTypeBits, host, 0,
                                VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        break;
      case MemoryUse::kReadback:
        type = find_memory_type(device.memory(), requirements.memoryTypeBits, host,
                                VK_MEMORY_PROPERTY_HOST_CACHED_BIT, 0);
        break;
    }
    if (!type)
      throw RuntimeError("Vulkan device '" + device.name() + "': no memory type for the " + what);
    VkMemoryAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                               .allocationSize = requirements.size,
                               .memoryTypeIndex = *type};
    device.check(allocate_memory(device.handle(), alloc, &memory_),
                 "vkAllocateMemory (" + what + ")");
    device.check(vkBindBufferMemory(device.handle(), buffer_, memory_, 0),
                 "vkBindBufferMemory (" + what + ")");
    if (use != MemoryUse::kDeviceLocal)
      device.check(vkMapMemory(device.handle(), memory_, 0, VK_WHOLE_SIZE, 0, &mapped_),
                   "vkMapMemory (" + what + ")");
  } catch (...) {
    release();
    throw;
  }
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& other) noexcept
    : device_(other.device_),
      buffer_(std::exchange(other.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(other.memory_, VK_NULL_HANDLE)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, nullptr)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    release();
    device_ = other.device_;
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
  }
  return *this;
}

void Buffer::release() {
  if (device_ == nullptr) return;
  if (buffer_ != VK_NULL_HANDLE) vkDestroyBuffer(device_->handle(), buffer_, nullptr);
  if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_->handle(), memory_, nullptr);  // unmaps
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  size_ = 0;
}

void ensure_buffer(Buffer& buffer, const Device& device, VkDeviceSize size,
                   VkBufferUsageFlags usage, MemoryUse use, const char* label) {
  // Usage and memory use are fixed per call site, so only the size can differ.
  if (buffer && buffer.size() >= size) return;
  buffer = Buffer();  // free the old memory before asking for more
  buffer = Buffer(device, size, usage, use, label);
}

TexelView::TexelView(const Device& device, VkBuffer buffer, VkDeviceSize range)
    : device_(&device), range_(range) {
  const VkBufferViewCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO,
                                    .buffer = buffer,
                                    .format = kFormat,
                                    .offset = 0,
                                    .range = range};
  device.check(vkCreateBufferView(device.handle(), &info, nullptr, &view_),
               "vkCreateBufferView (" + format_bytes(range) + ")");
}

TexelView::~TexelView() {
  if (device_ != nullptr && view_ != VK_NULL_HANDLE)
    vkDestroyBufferView(device_->handle(), view_, nullptr);
}

TexelView::TexelView(TexelView&& other) noexcept
    : device_(other.device_),
      view_(std::exchange(other.view_, VK_NULL_HANDLE)),
      range_(std::exchange(other.range_, 0)) {}

TexelView& TexelView::operator=(TexelView&& other) noexcept {
  if (this != &other) {
    if (device_ != nullptr && view_ != VK_NULL_HANDLE)
      vkDestroyBufferView(device_->handle(), view_, nullptr);
    device_ = other.device_;
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    range_ = std::exchange(other.range_, 0);
  }
  return *this;
}

Uploader::Uploader(const Device& device, Buffer& staging) : device_(device), staging_(staging) {}

void Uploader::upload(const Buffer& dst, const void* data, VkDeviceSize size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  VkDeviceSize done = 0;
  while (done < size) {
    if (used_ == staging_.size()) flush(false);
    const VkDeviceSize piece = std::min(size - done, staging_.size() - used_);
    std::memcpy(static_cast<unsigned char*>(staging_.mapped()) + used_, bytes + done, piece);
    copies_.push_back({dst.handle(), VkBufferCopy{used_, done, piece}});
    used_ += piece;
    done += piece;
  }
}

void Uploader::finish() { flush(true); }

void Uploader::flush(bool last) {
  if (copies_.empty() && !last) return;
  device_.submit_and_wait([&](VkCommandBuffer commands) {
    // Host writes to coherent memory are visible to a later submission.
    for (const Copy& copy : copies_)
      vkCmdCopyBuffer(commands, staging_.handle(), copy.dst, 1, &copy.region);
    if (last) {
      // Make every copy visible to the compute dispatches submitted after it.
      VkMemoryBarrier barrier{
          .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
          .srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
          .dstAccessMask = VK_ACCESS_SHADER_READ_BIT};
      vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0, nullptr, 0,
                           nullptr);
    }
  });
  copies_.clear();
  used_ = 0;
}

}  // namespace smoothrt::vk
