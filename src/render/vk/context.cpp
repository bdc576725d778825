#include "render/vk/context.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "render/vk/check.hpp"

namespace airclay::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                     void* user) {
  auto* count = static_cast<std::atomic<unsigned>*>(user);
  ++*count;
  const char* level = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
  std::cerr << "airclay: vulkan validation " << level << ": " << (data->pMessage ? data->pMessage : "") << '\n';
  return VK_FALSE;
}

bool layer_available(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> out(count);
  vkEnumeratePhysicalDevices(instance, &count, out.data());
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

Context::Context(const ContextCreateInfo& info) {
  create_instance(info);
  if (info.make_surface) surface_ = info.make_surface(instance_);
  std::string wanted = info.device_name;
  if (wanted.empty())
    if (const char* env = std::getenv("AIRCLAY_DEVICE")) wanted = env;
  pick_device(wanted);
  create_device();
}

Context::~Context() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

void Context::create_instance(const ContextCreateInfo& info) {
  const char* env = std::getenv("AIRCLAY_VALIDATION");
  const bool forced = env && std::strcmp(env, "1") == 0;
  const bool disabled = env && std::strcmp(env, "0") == 0;
#ifdef NDEBUG
  const bool build_default = false;
#else
  const bool build_default = true;
#endif
  bool validation = !disabled && (forced || info.validation || build_default);
  if (validation && !layer_available(kValidationLayer)) {
    if (forced)
      throw VulkanError(std::string("validation requested (AIRCLAY_VALIDATION=1) but ") + kValidationLayer +
                        " is not installed (Debian package vulkan-validationlayers)");
    validation = false;
  }

  std::vector<const char*> extensions;
  for (const auto& e : info.instance_extensions) extensions.push_back(e.c_str());
  if (validation) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  std::vector<const char*> layers;
  if (validation) layers.push_back(kValidationLayer);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = info.application.c_str();
  app.pEngineName = "airclay";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = on_validation_message;
  messenger_info.pUserData = &validation_messages_;

  VkInstanceCreateInfo create{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  create.pApplicationInfo = &app;
  create.enabledExtensionCount = uint32_t(extensions.size());
  create.ppEnabledExtensionNames = extensions.data();
  create.enabledLayerCount = uint32_t(layers.size());
  create.ppEnabledLayerNames = layers.data();
  if (validation) create.pNext = &messenger_info;  // also reports instance creation itself
  const VkResult r = vkCreateInstance(&create, nullptr, &instance_);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw VulkanError("no Vulkan 1.3 driver found (install mesa-vulkan-drivers for the CPU renderer lavapipe)");
  check(r, "vkCreateInstance");
  if (validation) {
    auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    AIRCLAY_VK(create_messenger(instance_, &messenger_info, nullptr, &messenger_));
  }
}

void Context::pick_device(const std::string& wanted) {
  VkPhysicalDevice best = VK_NULL_HANDLE;
  int best_rank = -1;
  std::string seen;
  for (VkPhysicalDevice pd : physical_devices(instance_)) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(pd, &props);
    seen += (seen.empty() ? "" : ", ") + std::string(props.deviceName);
    if (props.apiVersion < VK_API_VERSION_1_3) continue;
    if (!wanted.empty() && lower(props.deviceName).find(lower(wanted)) == std::string::npos) continue;
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &count, families.data());
    for (uint32_t q = 0; q < count; ++q) {
      if (!(families[q].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
      if (surface_) {
        VkBool32 present = VK_FALSE;
        vkGetPhysicalDeviceSurfaceSupportKHR(pd, q, surface_, &present);
        if (!present) continue;
      }
      const int rank = type_rank(props.deviceType);
      if (rank > best_rank) {
        best = pd;
        best_rank = rank;
        queue_family_ = q;
        properties_ = props;
      }
      break;
    }
  }
  if (!best) {
    if (!wanted.empty())
      throw VulkanError("no Vulkan 1.3 device matching '" + wanted + "' (devices: " + (seen.empty() ? "none" : seen) + ")");
    throw VulkanError("no Vulkan 1.3 device with a graphics queue (devices: " + (seen.empty() ? "none" : seen) + ")");
  }
  physical_ = best;
  device_name_ = properties_.deviceName;
}

void Context::create_device() {
  VkPhysicalDeviceFeatures available{};
  vkGetPhysicalDeviceFeatures(physical_, &available);
  VkPhysicalDeviceFeatures features{};
  features.fillModeNonSolid = available.fillModeNonSolid;
  features.wideLines = available.wideLines;
  features.largePoints = available.largePoints;

  VkPhysicalDeviceVulkan11Features have11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features have12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  have11.pNext = &have12;
  VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  have.pNext = &have11;
  vkGetPhysicalDeviceFeatures2(physical_, &have);
  multiview_ = have11.multiview == VK_TRUE;
  imageless_framebuffer_ = have12.imagelessFramebuffer == VK_TRUE;
  VkPhysicalDeviceVulkan12Properties props12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &props12;
  vkGetPhysicalDeviceProperties2(physical_, &props);
  driver_id_ = props12.driverID;

  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  v13.dynamicRendering = VK_TRUE;
  v13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceVulkan11Features v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  v11.multiview = have11.multiview;
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  v12.imagelessFramebuffer = have12.imagelessFramebuffer;
  v11.pNext = &v12;
  v13.pNext = &v11;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = queue_family_;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;

  std::vector<const char*> extensions;
  if (surface_) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

  VkDeviceCreateInfo create{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  create.pNext = &v13;
  create.queueCreateInfoCount = 1;
  create.pQueueCreateInfos = &queue;
  create.pEnabledFeatures = &features;
  create.enabledExtensionCount = uint32_t(extensions.size());
  create.ppEnabledExtensionNames = extensions.data();
  AIRCLAY_VK(vkCreateDevice(physical_, &create, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = queue_family_;
  AIRCLAY_VK(vkCreateCommandPool(device_, &pool, nullptr, &pool_));
}

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted) const {
  VkPhysicalDeviceMemoryProperties mem;
  vkGetPhysicalDeviceMemoryProperties(physical_, &mem);
  for (uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  throw VulkanError("no Vulkan memory type with the needed properties");
}

VkSampleCountFlagBits Context::clamp_samples(unsigned wanted) const {
  const VkSampleCountFlags supported = properties_.limits.framebufferColorSampleCounts &
                                       properties_.limits.framebufferDepthSampleCounts;
  for (unsigned s = wanted; s > 1; s /= 2)
    if (supported & s) return VkSampleCountFlagBits(s);
  return VK_SAMPLE_COUNT_1_BIT;
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd;
  AIRCLAY_VK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  AIRCLAY_VK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  AIRCLAY_VK(vkEndCommandBuffer(cmd));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  AIRCLAY_VK(vkQueueSubmit(queue_, 1, &submit, VK_NULL_HANDLE));
  AIRCLAY_VK(vkQueueWaitIdle(queue_));
  vkFreeCommandBuffers(device_, pool_, 1, &cmd);
}

void Context::wait_idle() const { vkDeviceWaitIdle(device_); }

std::vector<std::string> list_devices() {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo create{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  create.pApplicationInfo = &app;
  VkInstance instance;
  if (vkCreateInstance(&create, nullptr, &instance) != VK_SUCCESS) return {};
  std::vector<std::pair<int, std::string>> ranked;
  for (VkPhysicalDevice pd : physical_devices(instance)) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(pd, &props);
    ranked.emplace_back(-type_rank(props.deviceType), props.deviceName);
  }
  vkDestroyInstance(instance, nullptr);
  std::stable_sort(ranked.begin(), ranked.end());
  std::vector<std::string> out;
  for (auto& r : ranked) out.push_back(r.second);
  return out;
}

}  // namespace airclay::vk
