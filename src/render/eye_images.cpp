#include "render/eye_images.hpp"

#include "render/vk/context.hpp"

namespace airclay {

EyeImages::Set EyeImages::make_set(const vk::Context& context, const TargetFormat& format, VkExtent2D extent,
                                   uint32_t layers) {
  Set s;
  s.attachments = FrameImages(context, format, extent, layers);
  s.resolved = vk::Image(context, {extent, format.color, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                   VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, layers});
  return s;
}

EyeImages::EyeImages(const vk::Context& context, const TargetFormat& format, VkExtent2D extent, bool multiview)
    : format_(format), extent_(extent), multiview_(multiview) {
  if (multiview) {
    sets_[0] = make_set(context, format, extent, 2);
  } else {
    sets_[0] = make_set(context, format, extent, 1);
    sets_[1] = make_set(context, format, extent, 1);
  }
}

void EyeImages::begin(VkCommandBuffer cmd) const {
  const VkAccessFlags2 color_rw = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
  for (const Set& s : sets_) {
    if (!s.resolved) continue;
    s.attachments.begin(cmd);
    // The previous frame's composite pass may still read the resolved image.
    vk::transition(cmd, s.resolved.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, color_rw);
  }
}

void EyeImages::end(VkCommandBuffer cmd) const {
  for (const Set& s : sets_) {
    if (!s.resolved) continue;
    vk::transition(cmd, s.resolved.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  }
}

namespace {
FrameAttachments attachments(VkCommandBuffer cmd, VkExtent2D extent, const FrameImages& images,
                             const vk::Image& resolved) {
  FrameAttachments a;
  a.cmd = cmd;
  a.extent = extent;
  a.depth = images.depth();
  a.color = images.msaa_color() ? images.msaa_color() : resolved.view();
  a.resolve = images.msaa_color() ? resolved.view() : VK_NULL_HANDLE;
  a.output = resolved.view();
  return a;
}
}  // namespace

FrameAttachments EyeImages::both(VkCommandBuffer cmd) const {
  FrameAttachments a = attachments(cmd, extent_, sets_[0].attachments, sets_[0].resolved);
  a.view_mask = 0b11;
  return a;
}

FrameAttachments EyeImages::eye(VkCommandBuffer cmd, uint32_t eye) const {
  return attachments(cmd, extent_, sets_[eye].attachments, sets_[eye].resolved);
}

VkImageView EyeImages::sampled_view(uint32_t eye) const {
  return multiview_ ? sets_[0].resolved.layer_view(eye) : sets_[eye].resolved.view();
}

}  // namespace airclay
