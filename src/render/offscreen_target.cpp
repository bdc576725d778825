#include "render/offscreen_target.hpp"

#include <cstring>

#include "render/vk/check.hpp"
#include "render/vk/context.hpp"

namespace airclay {

OffscreenTarget::OffscreenTarget(vk::Context& context, VkExtent2D extent, VkSampleCountFlagBits samples)
    : context_(context), extent_(extent) {
  format_.color = VK_FORMAT_R8G8B8A8_SRGB;
  format_.depth = VK_FORMAT_D32_SFLOAT;
  format_.samples = samples;
  frame_images_ = FrameImages(context, format_, extent);
  resolved_ = vk::Image(context, {extent, format_.color,
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT});
  readback_ = vk::Buffer(context, {VkDeviceSize(extent.width) * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT});
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = context.command_pool();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  AIRCLAY_VK(vkAllocateCommandBuffers(context.device(), &alloc, &cmd_));
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  AIRCLAY_VK(vkCreateFence(context.device(), &fence, nullptr, &fence_));
}

OffscreenTarget::~OffscreenTarget() {
  vkDeviceWaitIdle(context_.device());
  vkDestroyFence(context_.device(), fence_, nullptr);
  vkFreeCommandBuffers(context_.device(), context_.command_pool(), 1, &cmd_);
}

std::optional<FrameAttachments> OffscreenTarget::begin_frame() {
  AIRCLAY_VK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  AIRCLAY_VK(vkBeginCommandBuffer(cmd_, &begin));
  frame_images_.begin(cmd_);
  begin_color_attachment(cmd_, resolved_.handle());
  FrameAttachments frame;
  frame.cmd = cmd_;
  frame.extent = extent_;
  frame.depth = frame_images_.depth();
  frame.output = resolved_.view();
  if (format_.samples == VK_SAMPLE_COUNT_1_BIT) {
    frame.color = resolved_.view();
  } else {
    frame.color = frame_images_.msaa_color();
    frame.resolve = resolved_.view();
  }
  return frame;
}

void OffscreenTarget::end_frame() {
  vk::transition(cmd_, resolved_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {extent_.width, extent_.height, 1};
  vkCmdCopyImageToBuffer(cmd_, resolved_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(), 1, &copy);
  AIRCLAY_VK(vkEndCommandBuffer(cmd_));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd_;
  AIRCLAY_VK(vkQueueSubmit(context_.queue(), 1, &submit, fence_));
  AIRCLAY_VK(vkWaitForFences(context_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  AIRCLAY_VK(vkResetFences(context_.device(), 1, &fence_));
}

RgbaImage OffscreenTarget::pixels() const {
  RgbaImage image{extent_.width, extent_.height, std::vector<uint8_t>(size_t(extent_.width) * extent_.height * 4)};
  std::memcpy(image.pixels.data(), readback_.mapped(), image.pixels.size());
  return image;
}

}  // namespace airclay
