#include "render/ui_overlay.hpp"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include "render/vk/check.hpp"
#include "render/vk/context.hpp"

namespace airclay {
namespace {
void check_imgui(VkResult r) {
  if (r != VK_SUCCESS) throw vk::VulkanError(std::string("ImGui Vulkan backend: ") + vk::result_name(r));
}
}  // namespace

UiOverlay::UiOverlay(vk::Context& context, VkFormat color_format, uint32_t image_count)
    : context_(context), format_(color_format) {
  if (!context.supports_imageless_framebuffer())
    throw vk::VulkanError("the UI overlay needs imageless framebuffers (Vulkan 1.2)");
  VkAttachmentDescription attachment{};
  attachment.format = color_format;
  attachment.samples = VK_SAMPLE_COUNT_1_BIT;
  attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachment.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkSubpassDependency dependency{};
  dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
  dependency.dstSubpass = 0;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
  VkRenderPassCreateInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  pass.attachmentCount = 1;
  pass.pAttachments = &attachment;
  pass.subpassCount = 1;
  pass.pSubpasses = &subpass;
  pass.dependencyCount = 1;
  pass.pDependencies = &dependency;
  AIRCLAY_VK(vkCreateRenderPass(context.device(), &pass, nullptr, &render_pass_));

  VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool.maxSets = 16;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = sizes;
  AIRCLAY_VK(vkCreateDescriptorPool(context.device(), &pool, nullptr, &pool_));

  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = context.instance();
  init.PhysicalDevice = context.physical_device();
  init.Device = context.device();
  init.QueueFamily = context.queue_family();
  init.Queue = context.queue();
  init.DescriptorPool = pool_;
  init.MinImageCount = 2;
  init.ImageCount = std::max(2u, image_count);
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = check_imgui;
  if (!ImGui_ImplVulkan_Init(&init, render_pass_)) throw vk::VulkanError("ImGui_ImplVulkan_Init failed");
  context.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

UiOverlay::~UiOverlay() {
  context_.wait_idle();
  ImGui_ImplVulkan_Shutdown();
  if (framebuffer_) vkDestroyFramebuffer(context_.device(), framebuffer_, nullptr);
  vkDestroyDescriptorPool(context_.device(), pool_, nullptr);
  vkDestroyRenderPass(context_.device(), render_pass_, nullptr);
}

void UiOverlay::record(VkCommandBuffer cmd, VkImageView output, VkExtent2D extent, ImDrawData* draw_data) {
  if (!draw_data || draw_data->CmdListsCount == 0) return;
  if (!framebuffer_ || framebuffer_extent_.width != extent.width || framebuffer_extent_.height != extent.height) {
    context_.wait_idle();
    if (framebuffer_) vkDestroyFramebuffer(context_.device(), framebuffer_, nullptr);
    VkFramebufferAttachmentImageInfo image{VK_STRUCTURE_TYPE_FRAMEBUFFER_ATTACHMENT_IMAGE_INFO};
    image.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    image.width = extent.width;
    image.height = extent.height;
    image.layerCount = 1;
    image.viewFormatCount = 1;
    image.pViewFormats = &format_;
    VkFramebufferAttachmentsCreateInfo attachments{VK_STRUCTURE_TYPE_FRAMEBUFFER_ATTACHMENTS_CREATE_INFO};
    attachments.attachmentImageInfoCount = 1;
    attachments.pAttachmentImageInfos = &image;
    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.pNext = &attachments;
    fb.flags = VK_FRAMEBUFFER_CREATE_IMAGELESS_BIT;
    fb.renderPass = render_pass_;
    fb.attachmentCount = 1;
    fb.width = extent.width;
    fb.height = extent.height;
    fb.layers = 1;
    AIRCLAY_VK(vkCreateFramebuffer(context_.device(), &fb, nullptr, &framebuffer_));
    framebuffer_extent_ = extent;
  }
  VkRenderPassAttachmentBeginInfo views{VK_STRUCTURE_TYPE_RENDER_PASS_ATTACHMENT_BEGIN_INFO};
  views.attachmentCount = 1;
  views.pAttachments = &output;
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.pNext = &views;
  begin.renderPass = render_pass_;
  begin.framebuffer = framebuffer_;
  begin.renderArea = {{0, 0}, extent};
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(draw_data, cmd);
  vkCmdEndRenderPass(cmd);
}

}  // namespace airclay
