// A minimal OpenXR runtime for tests, loaded by the real Khronos loader through XR_RUNTIME_JSON (the
// way Vulkan tests use a mock driver). It offers exactly what airclay's OpenXR hand source needs:
// XR_EXT_hand_tracking, XR_MND_headless, XR_KHR_convert_timespec_time, one headless session that is
// ready at once, and a scripted right hand: a pointing hand whose palm starts at (0, -0.35, -0.35) m
// in the LOCAL space and moves +x at 0.1 m/s. AIRCLAY_FAKE_XR_ACTIVE_S: seconds after the session
// began that the hand stays tracked; AIRCLAY_FAKE_XR_END_S: seconds until the runtime stops the session.
#define XR_USE_TIMESPEC
#include <time.h>

#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <cstdlib>
#include <cstring>
#include <deque>
#include <string>

namespace {

// The loader-runtime negotiation structs (OpenXR loader specification, interface version 1).
enum LoaderStruct : uint32_t { kLoaderInfo = 1, kRuntimeRequest = 3 };
struct NegotiateLoaderInfo {
  uint32_t structType, structVersion;
  size_t structSize;
  uint32_t minInterfaceVersion, maxInterfaceVersion;
  XrVersion minApiVersion, maxApiVersion;
};
struct NegotiateRuntimeRequest {
  uint32_t structType, structVersion;
  size_t structSize;
  uint32_t runtimeInterfaceVersion;
  XrVersion runtimeApiVersion;
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;
};

const char* kExtensions[] = {XR_EXT_HAND_TRACKING_EXTENSION_NAME, XR_MND_HEADLESS_EXTENSION_NAME,
                             XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME};

XrInstance const kInstance = reinterpret_cast<XrInstance>(0x1001);
XrSession const kSession = reinterpret_cast<XrSession>(0x1002);
XrSpace const kSpace = reinterpret_cast<XrSpace>(0x1003);

std::deque<XrSessionState> g_events;
XrTime g_began = 0;
bool g_stopped = false;

double env_seconds(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

XrTime now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return XrTime(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

XRAPI_ATTR XrResult XRAPI_CALL enumerate_extensions(const char*, uint32_t capacity, uint32_t* count,
                                                   XrExtensionProperties* out) {
  *count = 3;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 3) return XR_ERROR_SIZE_INSUFFICIENT;
  for (int i = 0; i < 3; ++i) {
    std::strncpy(out[i].extensionName, kExtensions[i], XR_MAX_EXTENSION_NAME_SIZE - 1);
    out[i].extensionVersion = 1;
  }
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL create_instance(const XrInstanceCreateInfo*, XrInstance* instance) {
  *instance = kInstance;
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL destroy_instance(XrInstance) { return XR_SUCCESS; }
XRAPI_ATTR XrResult XRAPI_CALL instance_properties(XrInstance, XrInstanceProperties* p) {
  p->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
  std::strncpy(p->runtimeName, "airclay test runtime", XR_MAX_RUNTIME_NAME_SIZE - 1);
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL get_system(XrInstance, const XrSystemGetInfo*, XrSystemId* id) {
  *id = 1;
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL system_properties(XrInstance, XrSystemId, XrSystemProperties* p) {
  for (auto* next = static_cast<XrBaseOutStructure*>(p->next); next; next = next->next)
    if (next->type == XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT)
      reinterpret_cast<XrSystemHandTrackingPropertiesEXT*>(next)->supportsHandTracking = XR_TRUE;
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL create_session(XrInstance, const XrSessionCreateInfo* info, XrSession* session) {
  if (info->next) return XR_ERROR_GRAPHICS_DEVICE_INVALID;  // headless only
  *session = kSession;
  g_events = {XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY};
  g_stopped = false;
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL destroy_session(XrSession) { return XR_SUCCESS; }
XRAPI_ATTR XrResult XRAPI_CALL begin_session(XrSession, const XrSessionBeginInfo*) {
  g_began = now_ns();
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL end_session(XrSession) { return XR_SUCCESS; }
XRAPI_ATTR XrResult XRAPI_CALL poll_event(XrInstance, XrEventDataBuffer* buffer) {
  const double end = env_seconds("AIRCLAY_FAKE_XR_END_S", -1);
  if (g_began && end >= 0 && !g_stopped && double(now_ns() - g_began) * 1e-9 > end) {
    g_events.push_back(XR_SESSION_STATE_STOPPING);
    g_stopped = true;
  }
  if (g_events.empty()) return XR_EVENT_UNAVAILABLE;
  auto* e = reinterpret_cast<XrEventDataSessionStateChanged*>(buffer);
  e->type = XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED;
  e->next = nullptr;
  e->session = kSession;
  e->state = g_events.front();
  e->time = now_ns();
  g_events.pop_front();
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL create_space(XrSession, const XrReferenceSpaceCreateInfo*, XrSpace* space) {
  *space = kSpace;
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL destroy_space(XrSpace) { return XR_SUCCESS; }
XRAPI_ATTR XrResult XRAPI_CALL convert_time(XrInstance, const timespec* ts, XrTime* time) {
  *time = XrTime(ts->tv_sec) * 1000000000 + ts->tv_nsec;
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL create_tracker(XrSession, const XrHandTrackerCreateInfoEXT* info, XrHandTrackerEXT* t) {
  *t = reinterpret_cast<XrHandTrackerEXT>(info->hand == XR_HAND_LEFT_EXT ? 0x2001 : 0x2002);
  return XR_SUCCESS;
}
XRAPI_ATTR XrResult XRAPI_CALL destroy_tracker(XrHandTrackerEXT) { return XR_SUCCESS; }

void set(XrHandJointLocationEXT& l, float x, float y, float z) {
  l.locationFlags = XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT |
                    XR_SPACE_LOCATION_POSITION_TRACKED_BIT | XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT;
  l.pose.position = {x, y, z};
  l.pose.orientation = {0, 0, 0, 1};
  l.radius = 0.008f;
}

XRAPI_ATTR XrResult XRAPI_CALL locate_joints(XrHandTrackerEXT tracker, const XrHandJointsLocateInfoEXT* info,
                                             XrHandJointLocationsEXT* out) {
  const double t = double(info->time - g_began) * 1e-9;
  const bool right = tracker == reinterpret_cast<XrHandTrackerEXT>(0x2002);
  out->isActive = right && g_began && t < env_seconds("AIRCLAY_FAKE_XR_ACTIVE_S", 1e9);
  if (!out->isActive) return XR_SUCCESS;
  const float px = float(0.1 * t), py = -0.35f, pz = -0.35f;
  XrHandJointLocationEXT* j = out->jointLocations;
  set(j[XR_HAND_JOINT_PALM_EXT], px, py, pz);
  set(j[XR_HAND_JOINT_WRIST_EXT], px, py, pz + 0.04f);
  // The thumb tucked under the palm, near the index finger's base.
  set(j[XR_HAND_JOINT_THUMB_METACARPAL_EXT], px - 0.03f, py, pz + 0.01f);
  set(j[XR_HAND_JOINT_THUMB_PROXIMAL_EXT], px - 0.04f, py - 0.01f, pz - 0.01f);
  set(j[XR_HAND_JOINT_THUMB_DISTAL_EXT], px - 0.025f, py - 0.02f, pz - 0.03f);
  set(j[XR_HAND_JOINT_THUMB_TIP_EXT], px - 0.01f, py - 0.025f, pz - 0.04f);
  for (int k = 1; k <= 4; ++k) {  // index straight ahead (-z), the others curled
    const float x = px + 0.02f * (float(k) - 2.5f);
    const int base = 1 + 5 * k;
    set(j[base], x, py, pz + 0.02f);
    set(j[base + 1], x, py, pz - 0.045f);
    if (k == 1) {
      set(j[base + 2], x, py, pz - 0.085f);
      set(j[base + 3], x, py, pz - 0.11f);
      set(j[base + 4], x, py, pz - 0.13f);
    } else {
      set(j[base + 2], x, py - 0.03f, pz - 0.06f);
      set(j[base + 3], x, py - 0.035f, pz - 0.035f);
      set(j[base + 4], x, py - 0.02f, pz - 0.02f);
    }
  }
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL get_proc(XrInstance, const char* name, PFN_xrVoidFunction* f) {
  struct Entry {
    const char* name;
    PFN_xrVoidFunction fn;
  };
#define AIRCLAY_ENTRY(n, fn) {n, reinterpret_cast<PFN_xrVoidFunction>(fn)}
  static const Entry entries[] = {
      AIRCLAY_ENTRY("xrGetInstanceProcAddr", get_proc),
      AIRCLAY_ENTRY("xrEnumerateInstanceExtensionProperties", enumerate_extensions),
      AIRCLAY_ENTRY("xrCreateInstance", create_instance),
      AIRCLAY_ENTRY("xrDestroyInstance", destroy_instance),
      AIRCLAY_ENTRY("xrGetInstanceProperties", instance_properties),
      AIRCLAY_ENTRY("xrGetSystem", get_system),
      AIRCLAY_ENTRY("xrGetSystemProperties", system_properties),
      AIRCLAY_ENTRY("xrCreateSession", create_session),
      AIRCLAY_ENTRY("xrDestroySession", destroy_session),
      AIRCLAY_ENTRY("xrBeginSession", begin_session),
      AIRCLAY_ENTRY("xrEndSession", end_session),
      AIRCLAY_ENTRY("xrPollEvent", poll_event),
      AIRCLAY_ENTRY("xrCreateReferenceSpace", create_space),
      AIRCLAY_ENTRY("xrDestroySpace", destroy_space),
      AIRCLAY_ENTRY("xrConvertTimespecTimeToTimeKHR", convert_time),
      AIRCLAY_ENTRY("xrCreateHandTrackerEXT", create_tracker),
      AIRCLAY_ENTRY("xrDestroyHandTrackerEXT", destroy_tracker),
      AIRCLAY_ENTRY("xrLocateHandJointsEXT", locate_joints),
  };
#undef AIRCLAY_ENTRY
  for (const Entry& e : entries)
    if (std::strcmp(e.name, name) == 0) {
      *f = e.fn;
      return XR_SUCCESS;
    }
  *f = nullptr;
  return XR_ERROR_FUNCTION_UNSUPPORTED;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) XrResult xrNegotiateLoaderRuntimeInterface(
    const NegotiateLoaderInfo* loader, NegotiateRuntimeRequest* request) {
  if (!loader || !request || loader->structType != kLoaderInfo || request->structType != kRuntimeRequest ||
      request->structSize != sizeof(NegotiateRuntimeRequest) || loader->minInterfaceVersion > 1)
    return XR_ERROR_INITIALIZATION_FAILED;
  request->runtimeInterfaceVersion = 1;
  request->runtimeApiVersion = XR_CURRENT_API_VERSION;
  request->getInstanceProcAddr = get_proc;
  return XR_SUCCESS;
}
