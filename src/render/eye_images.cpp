#include "render/eye_images.hpp"

#include "render/vk/context.hpp"

namespace airclay {

EyeImages::EyeImages(const vk::Context& context, const TargetFormat& format, VkExtent2D extent) : format_(format) {
  if (format.samples != VK_SAMPLE_COUNT_1_BIT)
    msaa_ = vk::Image(context, {extent, format.color,
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                                format.samples, VK_IMAGE_ASPECT_COLOR_BIT, 2});
  depth_ = vk::Image(context, {extent, format.depth,
                               VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                               format.samples, VK_IMAGE_ASPECT_DEPTH_BIT, 2});
  resolved_ = vk::Image(context, {extent, format.color, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                  VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, 2});
}

void EyeImages::begin(VkCommandBuffer cmd) const {
  const VkAccessFlags2 color_rw = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
  if (msaa_)
    vk::transition(cmd, msaa_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, color_rw);
  const VkPipelineStageFlags2 tests =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  vk::transition(cmd, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, tests,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  // The previous frame's composite pass may still read the resolved image.
  vk::transition(cmd, resolved_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, color_rw);
}

void EyeImages::end(VkCommandBuffer cmd) const {
  vk::transition(cmd, resolved_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

FrameAttachments EyeImages::both(VkCommandBuffer cmd) const {
  FrameAttachments a;
  a.cmd = cmd;
  a.extent = extent();
  a.depth = depth_.view();
  a.color = msaa_ ? msaa_.view() : resolved_.view();
  a.resolve = msaa_ ? resolved_.view() : VK_NULL_HANDLE;
  a.output = resolved_.view();
  a.view_mask = 0b11;
  return a;
}

FrameAttachments EyeImages::eye(VkCommandBuffer cmd, uint32_t layer) const {
  FrameAttachments a;
  a.cmd = cmd;
  a.extent = extent();
  a.depth = depth_.layer_view(layer);
  a.color = msaa_ ? msaa_.layer_view(layer) : resolved_.layer_view(layer);
  a.resolve = msaa_ ? resolved_.layer_view(layer) : VK_NULL_HANDLE;
  a.output = resolved_.layer_view(layer);
  return a;
}

}  // namespace airclay
