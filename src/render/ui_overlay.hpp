// Dear ImGui drawn over the finished image (after the stereo composite, so the panel is never doubled
// into the anaglyph). ImGui 1.86's Vulkan backend needs a render pass; it loads the image as it is and
// uses an imageless framebuffer per size, so swapchain images need no framebuffers of their own.
#pragma once

#include <vulkan/vulkan.h>

struct ImDrawData;

namespace airclay {

namespace vk {
class Context;
}

class UiOverlay {
 public:
  // Call after ImGui::CreateContext() and the platform backend's init.
  UiOverlay(vk::Context& context, VkFormat color_format, uint32_t image_count);
  ~UiOverlay();
  UiOverlay(const UiOverlay&) = delete;
  UiOverlay& operator=(const UiOverlay&) = delete;

  // Records ImGui's draw data into output (single-sample, colour-attachment layout, left so).
  void record(VkCommandBuffer cmd, VkImageView output, VkExtent2D extent, ImDrawData* draw_data);

 private:
  vk::Context& context_;
  VkFormat format_;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
  VkExtent2D framebuffer_extent_{0, 0};
};

}  // namespace airclay
