#include "input/live_sources.hpp"

#include "input/leapc_source.hpp"
#include "input/openxr_source.hpp"

namespace airclay {
namespace {

// Opens the source and closes it again: present when it opened, else why not.
template <class Source>
SensorProbe probe(const char* name, const char* when_present) {
  SensorProbe p{name, false, ""};
  std::string why;
  p.present = Source::open(why) != nullptr;
  p.detail = p.present ? when_present : why;
  return p;
}

}  // namespace

std::vector<SensorProbe> probe_hand_sensors() {
  return {probe<LeapcHandSource>("Ultraleap (LeapC)", "the tracking service answered"),
          probe<OpenXrHandSource>("OpenXR hand tracking", "a runtime with XR_EXT_hand_tracking and a headless session")};
}

}  // namespace airclay
