// Which of a stereo frame pair's candidate points are the pen's LEDs, in a room with other infrared
// light (lamps, glints, reflections). Every blob of each frame is paired with every blob of the other
// that lies on its epipolar line, so a lamp on an LED's line leaves the LED's own pair among the
// candidates (with a ghost beside it); the search then takes every pair of candidates as two LEDs
// whose distance fits their known spacing (the spacings all differ: figure 2.9), predicts the other
// LEDs along their line, and keeps the readings whose points lie where their LEDs should, within a
// tolerance. The reading with the most LEDs wins, then the one fitting best and, when the filter knows
// where the pen is, nearest that. Two readings of as many LEDs that fit alike and put the tip apart
// are ambiguous: no answer (a clear "lost"), not a guess. A reading of two LEDs needs the pen's last
// pose: a pair of lamps at one of the pen's spacings is too common to take on its own.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "input/pen/pen_tip.hpp"

namespace airclay {

struct LedCandidate {
  glm::dvec3 position{0.0};  // mm, camera 1's frame
  int left = -1, right = -1; // the blobs it was triangulated from: one blob is one LED at most
};

// Where the pen was last seen (the tracker's last tip and axis).
struct PenPrior {
  glm::dvec3 tip{0.0};
  glm::dvec3 axis{0, 0, 1};  // unit, from the tip toward LED 4
};

struct LedIdentificationOptions {
  double tolerance_mm = 6.0;  // a point at most this far from where its LED should be
  double gate_mm = 60.0;      // with a prior: a reading whose tip is further from it is not the pen
  double margin_mm = 1.0;     // two readings whose fits differ by less are alike
  double apart_mm = 5.0;      // readings whose tips are closer describe the same pen
};

struct LedReading {
  std::vector<VisibleLed> leds;  // ordered from the tip (LED 1 first)
  std::vector<int> candidates;   // the candidate each LED is, same order
  double residual_mm = 0;        // the largest distance of a point from its LED on the fitted line
};

struct LedIdentification {
  std::optional<LedReading> reading;
  std::string why;  // when there is no reading: why (nothing fits, ambiguous, two LEDs and no prior)
};

LedIdentification identify_pen_leds(const std::vector<LedCandidate>& candidates, const PenGeometry& pen,
                                    const std::optional<PenPrior>& prior = std::nullopt,
                                    const LedIdentificationOptions& options = {});

}  // namespace airclay
