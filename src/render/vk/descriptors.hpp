// Descriptor set layouts and one pool with the sets allocated from it. Owns and destroys them.
#pragma once

#include <vulkan/vulkan.h>

#include <utility>
#include <vector>

namespace airclay::vk {

class Context;

struct DescriptorBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
  VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
};

// One layout and a pool holding `sets` sets of it.
class DescriptorSets {
 public:
  DescriptorSets() = default;
  DescriptorSets(const Context& context, const std::vector<DescriptorBinding>& bindings, uint32_t sets = 1);
  ~DescriptorSets();
  DescriptorSets(DescriptorSets&& other) noexcept { *this = std::move(other); }
  DescriptorSets& operator=(DescriptorSets&& other) noexcept;
  DescriptorSets(const DescriptorSets&) = delete;
  DescriptorSets& operator=(const DescriptorSets&) = delete;

  VkDescriptorSetLayout layout() const { return layout_; }
  VkDescriptorSet set(uint32_t i = 0) const { return sets_[i]; }

  void write_buffer(uint32_t set, uint32_t binding, VkDescriptorType type, VkBuffer buffer, VkDeviceSize range) const;
  void write_image(uint32_t set, uint32_t binding, VkSampler sampler, VkImageView view) const;

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets_;
};

}  // namespace airclay::vk
