// A nearest-filtering, clamp-to-edge sampler (the composite pass reads eye images texel for texel).
#pragma once

#include <vulkan/vulkan.h>

#include <utility>

namespace airclay::vk {

class Context;

class Sampler {
 public:
  Sampler() = default;
  explicit Sampler(const Context& context);
  ~Sampler();
  Sampler(Sampler&& other) noexcept { *this = std::move(other); }
  Sampler& operator=(Sampler&& other) noexcept {
    if (this != &other) {
      release();
      device_ = std::exchange(other.device_, VK_NULL_HANDLE);
      sampler_ = std::exchange(other.sampler_, VK_NULL_HANDLE);
    }
    return *this;
  }
  VkSampler handle() const { return sampler_; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

}  // namespace airclay::vk
