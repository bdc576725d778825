// A 2D Vulkan image in device memory with one view (colour or depth attachment, readback source).
// Owns and destroys the image, its memory and its view.
#pragma once

#include <vulkan/vulkan.h>

#include <utility>
#include <vector>

namespace airclay::vk {

class Context;

struct ImageCreateInfo {
  VkExtent2D extent{0, 0};
  VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;
  VkImageUsageFlags usage = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  uint32_t layers = 1;  // more than one: a 2D array (both eyes); view() sees all layers
};

class Image {
 public:
  // Owns its views; moving keeps them.
  Image() = default;
  Image(const Context& context, const ImageCreateInfo& info);
  ~Image();
  Image(Image&& other) noexcept { *this = std::move(other); }
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  // A 2D view of one layer (for rendering one eye at a time); the whole view for 1-layer images.
  VkImageView layer_view(uint32_t layer) const { return layer_views_.empty() ? view_ : layer_views_[layer]; }
  uint32_t layers() const { return layers_; }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  VkImageAspectFlags aspect() const { return aspect_; }
  explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  std::vector<VkImageView> layer_views_;
  uint32_t layers_ = 1;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  VkImageAspectFlags aspect_ = VK_IMAGE_ASPECT_COLOR_BIT;
};

// Records a layout transition of a whole single-mip image, all layers (synchronization2).
void transition(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                VkAccessFlags2 dst_access);

}  // namespace airclay::vk
