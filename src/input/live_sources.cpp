#include "input/live_sources.hpp"

#include <dlfcn.h>

#include "input/openxr_source.hpp"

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

SensorProbe probe_openxr() {
  SensorProbe p{"OpenXR hand tracking", false, ""};
  std::string why;
  p.present = OpenXrHandSource::open(why) != nullptr;  // opened and closed again
  p.detail = p.present ? "a runtime with XR_EXT_hand_tracking and a headless session" : why;
  return p;
}

}  // namespace

std::vector<SensorProbe> probe_hand_sensors() { return {probe_leapc(), probe_openxr()}; }

}  // namespace airclay
