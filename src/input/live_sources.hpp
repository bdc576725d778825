// Live hand sensors: Ultraleap through the LeapC library (input/leapc_source.hpp, loaded with dlopen
// when installed) and an OpenXR runtime with XR_EXT_hand_tracking (input/openxr_source.hpp). The
// application uses the first that answers, reports each missing one once and falls back to the
// simulated hand.
#pragma once

#include <string>
#include <vector>

namespace airclay {

struct SensorProbe {
  std::string name;       // "Ultraleap (LeapC)", "OpenXR hand tracking"
  bool present = false;   // the library / runtime answered
  std::string detail;     // what was found, or why not
};

// Looks for both sensors; cheap, no device is opened for long.
std::vector<SensorProbe> probe_hand_sensors();

}  // namespace airclay
