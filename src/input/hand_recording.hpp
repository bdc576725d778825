// Hand recordings: JSON Lines, one HandFrame a line (format in ../shared/design.md and
// docs/file-formats.md). The playback source for tests, demos and replays.
#pragma once

#include <filesystem>
#include <vector>

#include "input/hand_frame.hpp"

namespace airclay {

struct HandRecording {
  std::vector<HandFrame> frames;  // in time order
  double duration() const { return frames.empty() ? 0 : frames.back().t - frames.front().t; }
  // The frame shown at time t: the last one at or before t (the first for t before it).
  const HandFrame* at(double t) const;
};

// Throws InputError naming the file and line of the first malformed frame.
HandRecording read_hand_recording(const std::filesystem::path& path);
// Writes through a temporary file and a rename.
void write_hand_recording(const HandRecording& recording, const std::filesystem::path& path);

}  // namespace airclay
