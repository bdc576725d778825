// The multisampled colour and the depth image a target renders into, sized to its extent, and the
// barriers that make them ready at the start of each frame.
#pragma once

#include "render/render_target.hpp"
#include "render/vk/image.hpp"

namespace airclay {

namespace vk {
class Context;
}

class FrameImages {
 public:
  FrameImages() = default;
  // layers > 1: 2D arrays, one layer an eye (multiview).
  FrameImages(const vk::Context& context, const TargetFormat& format, VkExtent2D extent, uint32_t layers = 1);
  // Records the transitions of the msaa colour and depth images into attachment layouts.
  void begin(VkCommandBuffer cmd) const;
  VkImageView msaa_color() const { return msaa_ ? msaa_.view() : VK_NULL_HANDLE; }
  VkImageView depth() const { return depth_.view(); }

 private:
  vk::Image msaa_;
  vk::Image depth_;
};

// Transition of a single-sample colour image (swapchain or readback image) from UNDEFINED to colour
// attachment, for the start of a frame.
void begin_color_attachment(VkCommandBuffer cmd, VkImage image);

}  // namespace airclay
