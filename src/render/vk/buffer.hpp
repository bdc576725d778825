// A Vulkan buffer with its own memory, host-visible and mapped for its whole life (vertex data and
// readback). Owns and destroys both.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <utility>

namespace airclay::vk {

class Context;

struct BufferCreateInfo {
  VkDeviceSize size = 0;
  VkBufferUsageFlags usage = 0;
};

class Buffer {
 public:
  Buffer() = default;
  Buffer(const Context& context, const BufferCreateInfo& info);
  ~Buffer();
  Buffer(Buffer&& other) noexcept { *this = std::move(other); }
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }
  void upload(const void* data, std::size_t bytes, std::size_t offset = 0);
  explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace airclay::vk
