// Vulkan result checking: a failed call becomes a VulkanError naming the call and the result.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace airclay::vk {

class VulkanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const char* result_name(VkResult result);

inline void check(VkResult result, const char* call) {
  if (result != VK_SUCCESS) throw VulkanError(std::string(call) + " failed: " + result_name(result));
}

}  // namespace airclay::vk

#define AIRCLAY_VK(call) ::airclay::vk::check((call), #call)
