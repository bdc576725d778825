#include "render/vk/descriptors.hpp"

#include <map>

#include "render/vk/check.hpp"
#include "render/vk/context.hpp"

namespace airclay::vk {

DescriptorSets::DescriptorSets(const Context& context, const std::vector<DescriptorBinding>& bindings, uint32_t sets)
    : device_(context.device()) {
  std::vector<VkDescriptorSetLayoutBinding> layout_bindings;
  std::map<VkDescriptorType, uint32_t> counts;
  for (const auto& b : bindings) {
    layout_bindings.push_back({b.binding, b.type, 1, b.stages, nullptr});
    counts[b.type] += sets;
  }
  VkDescriptorSetLayoutCreateInfo layout{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  layout.bindingCount = uint32_t(layout_bindings.size());
  layout.pBindings = layout_bindings.data();
  AIRCLAY_VK(vkCreateDescriptorSetLayout(device_, &layout, nullptr, &layout_));

  std::vector<VkDescriptorPoolSize> sizes;
  for (auto [type, count] : counts) sizes.push_back({type, count});
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = sets;
  pool.poolSizeCount = uint32_t(sizes.size());
  pool.pPoolSizes = sizes.data();
  AIRCLAY_VK(vkCreateDescriptorPool(device_, &pool, nullptr, &pool_));

  std::vector<VkDescriptorSetLayout> layouts(sets, layout_);
  sets_.resize(sets);
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_;
  alloc.descriptorSetCount = sets;
  alloc.pSetLayouts = layouts.data();
  AIRCLAY_VK(vkAllocateDescriptorSets(device_, &alloc, sets_.data()));
}

DescriptorSets::~DescriptorSets() { release(); }

DescriptorSets& DescriptorSets::operator=(DescriptorSets&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
    pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
    sets_ = std::move(other.sets_);
  }
  return *this;
}

void DescriptorSets::write_buffer(uint32_t set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                                  VkDeviceSize range) const {
  VkDescriptorBufferInfo info{buffer, 0, range};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = sets_[set];
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void DescriptorSets::write_image(uint32_t set, uint32_t binding, VkSampler sampler, VkImageView view) const {
  VkDescriptorImageInfo info{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = sets_[set];
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void DescriptorSets::release() {
  if (!device_) return;
  if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);
  if (layout_) vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
  pool_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  sets_.clear();
}

}  // namespace airclay::vk
