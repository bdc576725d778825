// Where hand frames come from, behind one interface: a recording played back in real time now; the
// simulated hand, OpenXR and Ultraleap sources of issue 4 plug in here.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "input/hand_recording.hpp"

namespace airclay {

class HandSource {
 public:
  virtual ~HandSource() = default;
  // The newest frame at time `now` (seconds since the source started); nullopt when the source has
  // stopped (a recording that ended, a sensor unplugged). Callers release what the hands held then.
  virtual std::optional<HandFrame> poll(double now) = 0;
  // Every frame since the last call up to `now`, oldest first (none: nothing new), so that the
  // recognisers see a gesture whole whatever the window's frame rate; nullopt when the source has
  // stopped. Sources that keep only their newest frame give that.
  virtual std::optional<std::vector<HandFrame>> poll_all(double now) {
    std::optional<HandFrame> f = poll(now);
    if (!f) return std::nullopt;
    return std::vector<HandFrame>{std::move(*f)};
  }
  virtual std::string name() const = 0;
};

// Plays a recording from its first frame; with loop, starts over at the end. A caller slower than the
// recording (a window at 20 frames a second playing 60) gets the newest frame with the keys of every
// frame it skipped, so no key press of the recording is lost.
class RecordingSource : public HandSource {
 public:
  RecordingSource(HandRecording recording, bool loop) : recording_(std::move(recording)), loop_(loop) {}
  std::optional<HandFrame> poll(double now) override;
  std::optional<std::vector<HandFrame>> poll_all(double now) override;
  std::string name() const override { return "recording"; }

 private:
  HandRecording recording_;
  bool loop_;
  std::size_t next_ = 0;  // the first frame whose keys have not been handed out
  double lap_ = 0;        // loops played to reach next_
};

}  // namespace airclay
