// The Vulkan instance, the chosen physical device, the logical device with one graphics queue, and
// the validation layer's messenger. Device choice prefers a discrete GPU, then integrated, then
// virtual, then CPU (lavapipe); a name substring (--device or AIRCLAY_DEVICE) overrides.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace airclay::vk {

struct ContextCreateInfo {
  std::string application = "airclay";
  // Validation: AIRCLAY_VALIDATION=1 in the environment forces it on (and fails if the layer is
  // missing); otherwise on in debug builds when the layer is installed.
  bool validation = false;
  std::vector<std::string> instance_extensions;  // e.g. from glfwGetRequiredInstanceExtensions
  std::string device_name;                       // substring to pick a device; empty: the best one
  // Creates the window surface once the instance exists; empty for headless use.
  std::function<VkSurfaceKHR(VkInstance)> make_surface;
};

class Context {
 public:
  explicit Context(const ContextCreateInfo& info);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  VkSurfaceKHR surface() const { return surface_; }
  VkCommandPool command_pool() const { return pool_; }
  const std::string& device_name() const { return device_name_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  bool supports_multiview() const { return multiview_; }  // VK_KHR_multiview (core since 1.1)
  VkDriverId driver_id() const { return driver_id_; }
  bool supports_imageless_framebuffer() const { return imageless_framebuffer_; }
  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }
  // Validation warnings and errors seen so far (each also printed to stderr).
  unsigned validation_messages() const { return validation_messages_.load(); }

  uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted) const;
  VkSampleCountFlagBits clamp_samples(unsigned wanted) const;

  // Records commands into a fresh command buffer, submits it and waits for it to finish.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;
  void wait_idle() const;

 private:
  void create_instance(const ContextCreateInfo& info);
  void pick_device(const std::string& wanted);
  void create_device();

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::string device_name_;
  bool multiview_ = false;
  bool imageless_framebuffer_ = false;
  VkDriverId driver_id_ = VkDriverId(0);
  std::atomic<unsigned> validation_messages_{0};
};

// Names of the physical devices Vulkan reports, best first (for --list-devices and errors).
std::vector<std::string> list_devices();

}  // namespace airclay::vk
