// Hands from an Ultraleap sensor through LeapC, loaded with dlopen (libLeapC.so on the library path,
// or the file AIRCLAY_LEAPC names). LeapC reports in the thesis's own device frame (millimetres,
// origin at the sensor, y up, z towards the user), so hands pass through unchanged.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "input/hand_source.hpp"

namespace airclay {

namespace leapc {
struct Hand;
}

// One LeapC hand as airclay's Hand, with the 26 OpenXR joints filled from its bones.
Hand hand_from_leapc(const leapc::Hand& hand);

class LeapcHandSource : public HandSource {
 public:
  // nullptr, with the reason in why_not, when the library or the tracking service is missing.
  static std::unique_ptr<LeapcHandSource> open(std::string& why_not);
  ~LeapcHandSource() override;
  // The hands of the newest tracking frame; no hands while the device is lost.
  std::optional<HandFrame> poll(double now) override;
  std::string name() const override { return "Ultraleap"; }

  struct State;

 private:
  explicit LeapcHandSource(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// The names tried for the library, in order (AIRCLAY_LEAPC first when set).
std::vector<std::string> leapc_library_names();

}  // namespace airclay
