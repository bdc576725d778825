#include "render/compositor.hpp"

#include "render/vk/context.hpp"
#include "shaders/composite.frag.h"
#include "shaders/fullscreen.vert.h"

namespace airclay {
namespace {
struct CompositePush {
  int32_t mode[4];
  int32_t output_size[4];
};
}  // namespace

Compositor::Compositor(vk::Context& context, VkFormat output_format)
    : context_(context),
      sampler_(context),
      sets_(context, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}}) {
  vk::GraphicsPipelineCreateInfo info;
  info.vertex_spirv = {fullscreen_vert, sizeof fullscreen_vert / sizeof(uint32_t)};
  info.fragment_spirv = {composite_frag, sizeof composite_frag / sizeof(uint32_t)};
  info.depth_format = VK_FORMAT_UNDEFINED;
  info.push_constant_bytes = sizeof(CompositePush);
  info.set_layouts = {sets_.layout()};
  info.color_format = output_format;
  pipeline_ = vk::GraphicsPipeline(context, info);
}

void Compositor::bind(const EyeImages& eyes) {
  context_.wait_idle();  // the set may be in use by a frame in flight
  for (uint32_t i = 0; i < 2; ++i) {
    sets_.write_image(0, i, sampler_.handle(), eyes.sampled_view(i));
  }
}

void Compositor::record(VkCommandBuffer cmd, VkImageView output, VkExtent2D extent, const EyeImages& eyes,
                        OutputMode mode, bool swap_eyes) {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = output;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // every pixel is written
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  vkCmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
  VkDescriptorSet set = sets_.set();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.layout(), 0, 1, &set, 0, nullptr);
  const CompositePush push{{int32_t(mode), swap_eyes ? 1 : 0, int32_t(eyes.extent().width), int32_t(eyes.extent().height)},
                           {int32_t(extent.width), int32_t(extent.height), 0, 0}};
  vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push,
                     &push);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

EyeLayout eye_layout(OutputMode mode, VkExtent2D output) {
  const double full_aspect = double(output.width) / double(output.height);
  switch (mode) {
    case OutputMode::SideBySideFull:
      return {{std::max(1u, output.width / 2), output.height}, double(output.width / 2) / double(output.height)};
    case OutputMode::SideBySideHalf: return {{std::max(1u, output.width / 2), output.height}, full_aspect};
    case OutputMode::TopBottom: return {{output.width, std::max(1u, output.height / 2)}, full_aspect};
    default: return {output, full_aspect};
  }
}

}  // namespace airclay
