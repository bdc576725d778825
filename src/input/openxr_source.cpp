#include "input/openxr_source.hpp"

#include <time.h>

#define XR_USE_TIMESPEC
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "input/xr_hand_joints.hpp"

namespace airclay {

struct OpenXrHandSource::State {
  XrInstance instance = XR_NULL_HANDLE;
  XrSession session = XR_NULL_HANDLE;
  XrSpace space = XR_NULL_HANDLE;
  XrHandTrackerEXT trackers[2] = {XR_NULL_HANDLE, XR_NULL_HANDLE};
  PFN_xrCreateHandTrackerEXT create_tracker = nullptr;
  PFN_xrDestroyHandTrackerEXT destroy_tracker = nullptr;
  PFN_xrLocateHandJointsEXT locate = nullptr;
  PFN_xrConvertTimespecTimeToTimeKHR convert_time = nullptr;
  bool running = false, ended = false;

  ~State() {
    for (XrHandTrackerEXT t : trackers)
      if (t != XR_NULL_HANDLE && destroy_tracker) destroy_tracker(t);
    if (space != XR_NULL_HANDLE) xrDestroySpace(space);
    if (session != XR_NULL_HANDLE) {
      if (running) xrEndSession(session);
      xrDestroySession(session);
    }
    if (instance != XR_NULL_HANDLE) xrDestroyInstance(instance);
  }

  template <class F>
  bool proc(const char* name, F& out) {
    return XR_SUCCEEDED(xrGetInstanceProcAddr(instance, name, reinterpret_cast<PFN_xrVoidFunction*>(&out))) && out;
  }

  // Handles the runtime's events; begins the session when it is ready, notes when it ends.
  void pump() {
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (xrPollEvent(instance, &event) == XR_SUCCESS) {
      if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
        const auto& changed = reinterpret_cast<const XrEventDataSessionStateChanged&>(event);
        if (changed.state == XR_SESSION_STATE_READY && !running) {
          XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
          begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
          running = XR_SUCCEEDED(xrBeginSession(session, &begin));
        } else if (changed.state == XR_SESSION_STATE_STOPPING || changed.state == XR_SESSION_STATE_EXITING ||
                   changed.state == XR_SESSION_STATE_LOSS_PENDING) {
          ended = true;
        }
      } else if (event.type == XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING) {
        ended = true;
      }
      event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
  }
};

OpenXrHandSource::OpenXrHandSource(std::unique_ptr<State> state) : state_(std::move(state)) {}
OpenXrHandSource::~OpenXrHandSource() = default;

std::unique_ptr<OpenXrHandSource> OpenXrHandSource::open(std::string& why_not) {
  setenv("XR_LOADER_DEBUG", "none", 0);  // the loader's own complaints; why_not says it in one line
  uint32_t count = 0;
  if (XR_FAILED(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr))) {
    why_not = "no OpenXR runtime is installed or active";
    return nullptr;
  }
  std::vector<XrExtensionProperties> extensions(count, {XR_TYPE_EXTENSION_PROPERTIES});
  xrEnumerateInstanceExtensionProperties(nullptr, count, &count, extensions.data());
  auto has = [&](const char* name) {
    for (const auto& e : extensions)
      if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
  };
  const char* needed[] = {XR_EXT_HAND_TRACKING_EXTENSION_NAME, XR_MND_HEADLESS_EXTENSION_NAME,
                          XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME};
  for (const char* n : needed)
    if (!has(n)) {
      why_not = std::string("the OpenXR runtime lacks ") + n;
      return nullptr;
    }
  auto s = std::make_unique<State>();
  XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
  std::strncpy(info.applicationInfo.applicationName, "airclay", XR_MAX_APPLICATION_NAME_SIZE - 1);
  info.applicationInfo.apiVersion = XR_CURRENT_API_VERSION;
  info.enabledExtensionCount = 3;
  info.enabledExtensionNames = needed;
  if (XR_FAILED(xrCreateInstance(&info, &s->instance))) {
    why_not = "the OpenXR runtime refused an instance";
    return nullptr;
  }
  XrSystemGetInfo system_info{XR_TYPE_SYSTEM_GET_INFO};
  system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  if (XR_FAILED(xrGetSystem(s->instance, &system_info, &system))) {
    why_not = "the OpenXR runtime sees no tracking system";
    return nullptr;
  }
  XrSystemHandTrackingPropertiesEXT hand_props{XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT};
  XrSystemProperties props{XR_TYPE_SYSTEM_PROPERTIES, &hand_props};
  if (XR_FAILED(xrGetSystemProperties(s->instance, system, &props)) || !hand_props.supportsHandTracking) {
    why_not = "the OpenXR system does not track hands";
    return nullptr;
  }
  if (!s->proc("xrCreateHandTrackerEXT", s->create_tracker) || !s->proc("xrDestroyHandTrackerEXT", s->destroy_tracker) ||
      !s->proc("xrLocateHandJointsEXT", s->locate) ||
      !s->proc("xrConvertTimespecTimeToTimeKHR", s->convert_time)) {
    why_not = "the OpenXR runtime does not give the hand-tracking functions";
    return nullptr;
  }
  XrSessionCreateInfo session_info{XR_TYPE_SESSION_CREATE_INFO};  // headless: no graphics binding
  session_info.systemId = system;
  if (XR_FAILED(xrCreateSession(s->instance, &session_info, &s->session))) {
    why_not = "the OpenXR runtime refused a headless session";
    return nullptr;
  }
  XrReferenceSpaceCreateInfo space_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  space_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
  space_info.poseInReferenceSpace.orientation.w = 1;
  if (XR_FAILED(xrCreateReferenceSpace(s->session, &space_info, &s->space))) {
    why_not = "the OpenXR runtime refused a reference space";
    return nullptr;
  }
  const XrHandEXT sides[2] = {XR_HAND_LEFT_EXT, XR_HAND_RIGHT_EXT};
  for (int k = 0; k < 2; ++k) {
    XrHandTrackerCreateInfoEXT tracker{XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT};
    tracker.hand = sides[k];
    tracker.handJointSet = XR_HAND_JOINT_SET_DEFAULT_EXT;
    if (XR_FAILED(s->create_tracker(s->session, &tracker, &s->trackers[k]))) {
      why_not = "the OpenXR runtime refused a hand tracker";
      return nullptr;
    }
  }
  s->pump();  // most runtimes are ready at once
  return std::unique_ptr<OpenXrHandSource>(new OpenXrHandSource(std::move(s)));
}

std::optional<HandFrame> OpenXrHandSource::poll(double now) {
  State& s = *state_;
  s.pump();
  if (s.ended) return std::nullopt;
  HandFrame frame;
  frame.t = now;
  if (!s.running) return frame;  // not ready yet: no hands
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  XrTime time = 0;
  if (XR_FAILED(s.convert_time(s.instance, &ts, &time))) return frame;
  for (int k = 0; k < 2; ++k) {
    XrHandJointLocationEXT locations[XR_HAND_JOINT_COUNT_EXT];
    XrHandJointLocationsEXT located{XR_TYPE_HAND_JOINT_LOCATIONS_EXT};
    located.jointCount = XR_HAND_JOINT_COUNT_EXT;
    located.jointLocations = locations;
    XrHandJointsLocateInfoEXT locate{XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT};
    locate.baseSpace = s.space;
    locate.time = time;
    if (XR_FAILED(s.locate(s.trackers[k], &locate, &located)) || !located.isActive) continue;
    XrJoints joints;
    for (int j = 0; j < XR_HAND_JOINT_COUNT_EXT; ++j) {
      const XrHandJointLocationEXT& l = locations[j];
      if (!(l.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT)) continue;
      JointPose p;
      p.position = {l.pose.position.x, l.pose.position.y, l.pose.position.z};
      if (l.locationFlags & XR_SPACE_LOCATION_ORIENTATION_VALID_BIT)
        p.orientation = glm::dquat(l.pose.orientation.w, l.pose.orientation.x, l.pose.orientation.y, l.pose.orientation.z);
      joints[j] = p;
    }
    // Ids 1 and 2 for the left and right hand: OpenXR tracks one of each.
    if (auto hand = hand_from_xr_joints(joints, k + 1, k == 0 ? HandSide::Left : HandSide::Right))
      frame.hands.push_back(*hand);
  }
  return frame;
}

}  // namespace airclay
