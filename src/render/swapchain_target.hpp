// Renders into a window's swapchain: two frames in flight, recreated on resize, skipped while the
// window is minimised, FIFO (vsync) or mailbox/immediate presentation. The window system stays
// outside: the surface lives in the context and the framebuffer size comes from a callback.
#pragma once

#include <functional>
#include <vector>

#include "render/frame_images.hpp"
#include "render/render_target.hpp"

namespace airclay {

namespace vk {
class Context;
}

class SwapchainTarget : public RenderTarget {
 public:
  using SizeQuery = std::function<VkExtent2D()>;  // the window's framebuffer size in pixels
  SwapchainTarget(vk::Context& context, SizeQuery size, bool vsync, VkSampleCountFlagBits samples);
  ~SwapchainTarget() override;

  TargetFormat format() const override { return format_; }
  std::optional<FrameAttachments> begin_frame() override;
  void end_frame() override;
  // Call when the window reports a new framebuffer size.
  void request_resize() { resize_requested_ = true; }
  VkExtent2D extent() const { return extent_; }

 private:
  void create_swapchain();
  void destroy_swapchain();

  static constexpr int kFramesInFlight = 2;
  struct InFlight {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkSemaphore acquired = VK_NULL_HANDLE;
    VkFence done = VK_NULL_HANDLE;
  };

  vk::Context& context_;
  SizeQuery size_;
  bool vsync_;
  TargetFormat format_;
  VkColorSpaceKHR color_space_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{0, 0};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkSemaphore> rendered_;  // one per swapchain image: signalled at submit, waited by present
  FrameImages frame_images_;
  InFlight frames_[kFramesInFlight];
  int frame_ = 0;
  uint32_t image_index_ = 0;
  bool resize_requested_ = false;
};

}  // namespace airclay
