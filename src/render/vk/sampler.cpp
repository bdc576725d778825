#include "render/vk/sampler.hpp"

#include "render/vk/check.hpp"
#include "render/vk/context.hpp"

namespace airclay::vk {

Sampler::Sampler(const Context& context) : device_(context.device()) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = VK_FILTER_NEAREST;
  info.minFilter = VK_FILTER_NEAREST;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.maxLod = 0;
  AIRCLAY_VK(vkCreateSampler(device_, &info, nullptr, &sampler_));
}

Sampler::~Sampler() { release(); }

void Sampler::release() {
  if (device_ && sampler_) vkDestroySampler(device_, sampler_, nullptr);
  sampler_ = VK_NULL_HANDLE;
}

}  // namespace airclay::vk
