// Live hand sensors: the Ultraleap LeapC library (loaded with dlopen when installed) and an OpenXR
// runtime with XR_EXT_hand_tracking (input/openxr_source.hpp). Hands are read from OpenXR; LeapC is
// only found and named: no LeapC header is packaged for Debian, and declaring its structs from
// memory risks a wrong layout on real hardware (docs/architecture.md). The application reports each
// missing sensor once and falls back to the simulated hand.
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
