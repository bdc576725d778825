#include "render/swapchain_target.hpp"

#include <algorithm>

#include "core/log.hpp"
#include "render/vk/check.hpp"
#include "render/vk/context.hpp"

namespace airclay {

SwapchainTarget::SwapchainTarget(vk::Context& context, SizeQuery size, bool vsync, VkSampleCountFlagBits samples)
    : context_(context), size_(std::move(size)), vsync_(vsync) {
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), context.surface(), &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), context.surface(), &count, formats.data());
  if (formats.empty()) throw vk::VulkanError("the window surface offers no formats");
  VkSurfaceFormatKHR chosen = formats[0];
  for (const auto& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      chosen = f;
      break;
    }
  format_.color = chosen.format;
  color_space_ = chosen.colorSpace;
  format_.depth = VK_FORMAT_D32_SFLOAT;
  format_.samples = samples;

  for (auto& f : frames_) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = context.command_pool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    AIRCLAY_VK(vkAllocateCommandBuffers(context.device(), &alloc, &f.cmd));
    VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    AIRCLAY_VK(vkCreateSemaphore(context.device(), &sem, nullptr, &f.acquired));
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    AIRCLAY_VK(vkCreateFence(context.device(), &fence, nullptr, &f.done));
  }
  create_swapchain();
}

SwapchainTarget::~SwapchainTarget() {
  vkDeviceWaitIdle(context_.device());
  destroy_swapchain();
  for (auto& f : frames_) {
    vkDestroySemaphore(context_.device(), f.acquired, nullptr);
    vkDestroyFence(context_.device(), f.done, nullptr);
    vkFreeCommandBuffers(context_.device(), context_.command_pool(), 1, &f.cmd);
  }
}

void SwapchainTarget::create_swapchain() {
  VkSurfaceCapabilitiesKHR caps;
  AIRCLAY_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical_device(), context_.surface(), &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    const VkExtent2D wanted = size_();
    extent.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  extent_ = extent;
  if (extent.width == 0 || extent.height == 0) return;  // minimised: no swapchain until restored

  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  if (!vsync_) {
    uint32_t n = 0;
    vkGetPhysicalDeviceSurfacePresentModesKHR(context_.physical_device(), context_.surface(), &n, nullptr);
    std::vector<VkPresentModeKHR> modes(n);
    vkGetPhysicalDeviceSurfacePresentModesKHR(context_.physical_device(), context_.surface(), &n, modes.data());
    for (VkPresentModeKHR m : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), m) != modes.end()) {
        mode = m;
        break;
      }
  }
  uint32_t image_count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) image_count = std::min(image_count, caps.maxImageCount);

  VkSwapchainCreateInfoKHR create{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  create.surface = context_.surface();
  create.minImageCount = image_count;
  create.imageFormat = format_.color;
  create.imageColorSpace = color_space_;
  create.imageExtent = extent;
  create.imageArrayLayers = 1;
  create.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  create.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  create.preTransform = caps.currentTransform;
  create.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  create.presentMode = mode;
  create.clipped = VK_TRUE;
  AIRCLAY_VK(vkCreateSwapchainKHR(context_.device(), &create, nullptr, &swapchain_));

  uint32_t n = 0;
  vkGetSwapchainImagesKHR(context_.device(), swapchain_, &n, nullptr);
  images_.resize(n);
  vkGetSwapchainImagesKHR(context_.device(), swapchain_, &n, images_.data());
  for (VkImage image : images_) {
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format_.color;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView v;
    AIRCLAY_VK(vkCreateImageView(context_.device(), &view, nullptr, &v));
    views_.push_back(v);
    VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s;
    AIRCLAY_VK(vkCreateSemaphore(context_.device(), &sem, nullptr, &s));
    rendered_.push_back(s);
  }
  frame_images_ = FrameImages(context_, format_, extent);
  log::debug("swapchain " + std::to_string(extent.width) + "x" + std::to_string(extent.height) + ", " +
             std::to_string(images_.size()) + " images");
}

void SwapchainTarget::destroy_swapchain() {
  for (VkImageView v : views_) vkDestroyImageView(context_.device(), v, nullptr);
  for (VkSemaphore s : rendered_) vkDestroySemaphore(context_.device(), s, nullptr);
  views_.clear();
  rendered_.clear();
  images_.clear();
  frame_images_ = FrameImages();
  if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

std::optional<FrameAttachments> SwapchainTarget::begin_frame() {
  const VkExtent2D wanted = size_();
  if (wanted.width == 0 || wanted.height == 0) return std::nullopt;  // minimised
  if (resize_requested_ || !swapchain_ || wanted.width != extent_.width || wanted.height != extent_.height) {
    vkDeviceWaitIdle(context_.device());
    destroy_swapchain();
    create_swapchain();
    resize_requested_ = false;
    if (!swapchain_) return std::nullopt;
  }
  InFlight& f = frames_[frame_];
  AIRCLAY_VK(vkWaitForFences(context_.device(), 1, &f.done, VK_TRUE, UINT64_MAX));
  const VkResult acquired =
      vkAcquireNextImageKHR(context_.device(), swapchain_, UINT64_MAX, f.acquired, VK_NULL_HANDLE, &image_index_);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    resize_requested_ = true;
    return std::nullopt;
  }
  if (acquired != VK_SUBOPTIMAL_KHR) vk::check(acquired, "vkAcquireNextImageKHR");
  AIRCLAY_VK(vkResetFences(context_.device(), 1, &f.done));
  AIRCLAY_VK(vkResetCommandBuffer(f.cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  AIRCLAY_VK(vkBeginCommandBuffer(f.cmd, &begin));
  frame_images_.begin(f.cmd);
  begin_color_attachment(f.cmd, images_[image_index_]);
  FrameAttachments frame;
  frame.cmd = f.cmd;
  frame.extent = extent_;
  frame.depth = frame_images_.depth();
  frame.output = views_[image_index_];
  if (format_.samples == VK_SAMPLE_COUNT_1_BIT) {
    frame.color = views_[image_index_];
  } else {
    frame.color = frame_images_.msaa_color();
    frame.resolve = views_[image_index_];
  }
  return frame;
}

void SwapchainTarget::end_frame() {
  InFlight& f = frames_[frame_];
  vk::transition(f.cmd, images_[image_index_], VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, 0);
  AIRCLAY_VK(vkEndCommandBuffer(f.cmd));
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &f.acquired;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &f.cmd;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &rendered_[image_index_];
  AIRCLAY_VK(vkQueueSubmit(context_.queue(), 1, &submit, f.done));
  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &rendered_[image_index_];
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain_;
  present.pImageIndices = &image_index_;
  const VkResult r = vkQueuePresentKHR(context_.queue(), &present);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) resize_requested_ = true;
  else vk::check(r, "vkQueuePresentKHR");
  frame_ = (frame_ + 1) % kFramesInFlight;
}

}  // namespace airclay
