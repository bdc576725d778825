// Live hand sensors: the Ultraleap LeapC library (loaded with dlopen when installed) and an OpenXR
// runtime with XR_EXT_hand_tracking (through the Khronos loader). This build can find out whether
// either is there and say why not; it cannot yet read hands from them (see docs/architecture.md:
// neither a LeapC header nor an OpenXR runtime exists on the machines airclay is built and tested
// on, and code that has never met its device is not shipped as if it worked). The application
// reports each missing sensor once and falls back to the simulated hand.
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
