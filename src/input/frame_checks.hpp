// Live sources can deliver frames a recording reader would refuse: a hand with NaN or absurd values
// (a tracking glitch), a timestamp that goes backwards (a driver restart). These checks keep such
// frames from reaching the tools: a bad hand is dropped from its frame (the tools treat it as lost and
// let go of what it held, where it is), a frame from the past is skipped.
#pragma once

#include <optional>
#include <string>

#include "input/hand_frame.hpp"

namespace airclay {

// Farther from the sensor than any tracker reaches, mm: values beyond are glitches.
inline constexpr double kAbsurdDistance = 5000.0;

// Whether every value of the hand is finite and within reach.
bool hand_is_sane(const Hand& hand);

// Removes bad hands from the frame; returns what was wrong (for a message) if anything was.
std::optional<std::string> drop_bad_hands(HandFrame& frame);

}  // namespace airclay
