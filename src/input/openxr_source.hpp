// Hands from an OpenXR runtime with XR_EXT_hand_tracking, through the Khronos loader. The session is
// headless (XR_MND_headless): airclay draws on its own screen, the runtime only tracks. A runtime that
// needs a graphics session, or has no hand tracking, is reported and not used.
#pragma once

#include <memory>
#include <string>

#include "input/hand_source.hpp"

namespace airclay {

class OpenXrHandSource : public HandSource {
 public:
  // nullptr, with the reason in why_not, when no usable runtime is there.
  static std::unique_ptr<OpenXrHandSource> open(std::string& why_not);
  ~OpenXrHandSource() override;
  // The hands tracked now; nullopt once the runtime ends the session.
  std::optional<HandFrame> poll(double now) override;
  std::string name() const override { return "OpenXR"; }

  struct State;

 private:
  explicit OpenXrHandSource(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace airclay
