#include "input/live_sources.hpp"

#include <dlfcn.h>
#include <openxr/openxr.h>

#include <cstdlib>
#include <cstring>

namespace airclay {
namespace {

SensorProbe probe_leapc() {
  SensorProbe p{"Ultraleap (LeapC)", false, ""};
  for (const char* name : {"libLeapC.so", "libLeapC.so.5", "/usr/lib/ultraleap-hand-tracking-service/libLeapC.so"}) {
    if (void* lib = dlopen(name, RTLD_NOW | RTLD_LOCAL)) {
      const bool has_api = dlsym(lib, "LeapCreateConnection") && dlsym(lib, "LeapPollConnection");
      dlclose(lib);
      p.present = has_api;
      p.detail = has_api ? std::string("found ") + name + ", but this build has no LeapC frame reader yet"
                         : std::string(name) + " lacks LeapCreateConnection / LeapPollConnection";
      return p;
    }
  }
  p.detail = "libLeapC.so not installed (Ultraleap's Hand Tracking Software)";
  return p;
}

const char* xr_result_name(XrResult r) {
  switch (r) {
    case XR_ERROR_RUNTIME_UNAVAILABLE: return "no OpenXR runtime is installed or active";
    case XR_ERROR_RUNTIME_FAILURE: return "the OpenXR runtime failed to start";
    case XR_ERROR_INSTANCE_LOST: return "the OpenXR instance was lost";
    case XR_ERROR_FORM_FACTOR_UNAVAILABLE: return "the OpenXR runtime sees no headset";
    default: return "the OpenXR runtime refused";
  }
}

SensorProbe probe_openxr() {
  SensorProbe p{"OpenXR hand tracking", false, ""};
  // The loader writes its own multi-line complaints to stderr when no runtime is active; the probe's
  // one-line answer says the same. XR_LOADER_DEBUG set by the user still wins.
  setenv("XR_LOADER_DEBUG", "none", 0);
  uint32_t count = 0;
  XrResult r = xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr);
  if (XR_FAILED(r)) {
    p.detail = xr_result_name(r);
    return p;
  }
  std::vector<XrExtensionProperties> extensions(count, {XR_TYPE_EXTENSION_PROPERTIES});
  xrEnumerateInstanceExtensionProperties(nullptr, count, &count, extensions.data());
  bool hands = false;
  for (const auto& e : extensions) hands |= std::strcmp(e.extensionName, XR_EXT_HAND_TRACKING_EXTENSION_NAME) == 0;
  if (!hands) {
    p.detail = "the OpenXR runtime has no XR_EXT_hand_tracking";
    return p;
  }
  XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
  std::strncpy(info.applicationInfo.applicationName, "airclay", XR_MAX_APPLICATION_NAME_SIZE - 1);
  info.applicationInfo.apiVersion = XR_CURRENT_API_VERSION;
  const char* names[] = {XR_EXT_HAND_TRACKING_EXTENSION_NAME};
  info.enabledExtensionCount = 1;
  info.enabledExtensionNames = names;
  XrInstance instance = XR_NULL_HANDLE;
  r = xrCreateInstance(&info, &instance);
  if (XR_FAILED(r)) {
    p.detail = xr_result_name(r);
    return p;
  }
  XrSystemGetInfo system{XR_TYPE_SYSTEM_GET_INFO};
  system.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XrSystemId id = XR_NULL_SYSTEM_ID;
  r = xrGetSystem(instance, &system, &id);
  xrDestroyInstance(instance);
  p.present = XR_SUCCEEDED(r);
  p.detail = p.present ? "runtime with XR_EXT_hand_tracking found, but this build has no OpenXR session yet"
                       : xr_result_name(r);
  return p;
}

}  // namespace

std::vector<SensorProbe> probe_hand_sensors() { return {probe_leapc(), probe_openxr()}; }

}  // namespace airclay
