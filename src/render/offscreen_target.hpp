// Renders into an image in memory and reads it back after each frame (tests, `airclay render`,
// `airclay run --headless`). Needs no window system.
#pragma once

#include "render/frame_images.hpp"
#include "render/png.hpp"
#include "render/render_target.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/image.hpp"

namespace airclay {

namespace vk {
class Context;
}

class OffscreenTarget : public RenderTarget {
 public:
  OffscreenTarget(vk::Context& context, VkExtent2D extent, VkSampleCountFlagBits samples);
  ~OffscreenTarget() override;

  TargetFormat format() const override { return format_; }
  std::optional<FrameAttachments> begin_frame() override;
  void end_frame() override;

  // The last frame's pixels, RGBA8 (sRGB-encoded), top row first.
  RgbaImage pixels() const;

 private:
  vk::Context& context_;
  TargetFormat format_;
  VkExtent2D extent_;
  FrameImages frame_images_;
  vk::Image resolved_;
  vk::Buffer readback_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace airclay
