// A graphics pipeline for dynamic rendering (no render pass objects), with its layout. Viewport and
// scissor are dynamic. Owns and destroys the pipeline, its layout and its shader modules.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace airclay::vk {

class Context;

struct GraphicsPipelineCreateInfo {
  std::span<const uint32_t> vertex_spirv;
  std::span<const uint32_t> fragment_spirv;
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkCullModeFlags cull = VK_CULL_MODE_NONE;
  bool depth_test = true;
  bool depth_write = true;
  // Pushes filled triangles back so the polygon outlines drawn over them win the depth test.
  float depth_bias_constant = 0.f;
  float depth_bias_slope = 0.f;
  bool blend = false;
  uint32_t push_constant_bytes = 0;
  std::vector<VkDescriptorSetLayout> set_layouts;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB;
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;  // VK_FORMAT_UNDEFINED: no depth attachment
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  uint32_t view_mask = 0;  // VK_KHR_multiview: 0b11 renders both eyes in one pass
};

class GraphicsPipeline {
 public:
  GraphicsPipeline() = default;
  GraphicsPipeline(const Context& context, const GraphicsPipelineCreateInfo& info);
  ~GraphicsPipeline();
  GraphicsPipeline(GraphicsPipeline&& other) noexcept { *this = std::move(other); }
  GraphicsPipeline& operator=(GraphicsPipeline&& other) noexcept;
  GraphicsPipeline(const GraphicsPipeline&) = delete;
  GraphicsPipeline& operator=(const GraphicsPipeline&) = delete;

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
};

}  // namespace airclay::vk
