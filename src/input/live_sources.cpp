#include "input/live_sources.hpp"

#include "input/leapc_source.hpp"
#include "input/openxr_source.hpp"

namespace airclay {
namespace {

SensorProbe probe_leapc() {
  SensorProbe p{"Ultraleap (LeapC)", false, ""};
  std::string why;
  p.present = LeapcHandSource::open(why) != nullptr;  // connected and closed again
  p.detail = p.present ? "the tracking service answered" : why;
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
