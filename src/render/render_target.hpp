// Where a frame goes: a window's swapchain or an offscreen image read back to memory. Both give the
// renderer the same attachments, so every render test runs the code the window runs.
#pragma once

#include <vulkan/vulkan.h>

#include <optional>

namespace airclay {

struct TargetFormat {
  VkFormat color = VK_FORMAT_R8G8B8A8_SRGB;
  VkFormat depth = VK_FORMAT_D32_SFLOAT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;
};

// The attachments of one frame, already in attachment layouts. With multisampling, color is the
// multisampled image and resolve the single-sampled one shown or read back; without, resolve is null.
struct FrameAttachments {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkImageView color = VK_NULL_HANDLE;
  VkImageView resolve = VK_NULL_HANDLE;
  VkImageView depth = VK_NULL_HANDLE;
  VkImageView output = VK_NULL_HANDLE;  // the single-sample image shown or read back (resolve or color)
  VkExtent2D extent{0, 0};
  uint32_t view_mask = 0;  // 0b11: color and depth are 2-layer arrays rendered with multiview
};

class RenderTarget {
 public:
  virtual ~RenderTarget() = default;
  virtual TargetFormat format() const = 0;
  // Starts recording a frame; nullopt when there is nothing to draw into (a minimised window).
  virtual std::optional<FrameAttachments> begin_frame() = 0;
  // Ends recording, submits, and presents or reads back.
  virtual void end_frame() = 0;
};

}  // namespace airclay
