// The pen's video chain for one stereo frame pair (thesis section 2.3.2): threshold and blobs in each
// frame, every pair of blobs on each other's epipolar lines triangulated as a candidate, the LEDs
// found among the candidates by their spacings along the pen (led_identification), and the tip from
// them (2.5-2.7). A room's still lights are learnt and left out: a candidate that stays within a few
// millimetres for half a second while the pen is tracked elsewhere is ambient, and is ignored until it
// has been gone a second. The sensor fusion (Kalman filter, orientation) comes after this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "input/pen/led_blobs.hpp"
#include "input/pen/led_identification.hpp"
#include "input/pen/pen_tip.hpp"
#include "input/pen/stereo_cameras.hpp"
#include "input/pen/synthetic_rig.hpp"

namespace airclay {

struct PenTrackerOptions {
  BlobOptions blobs;
  double epipolar_tolerance_px = 2.0;
  LedIdentificationOptions identification;
  int max_blobs = 64;         // per frame, brightest first: beyond this a frame is a floodlight, not a room
  double max_depth_mm = 3000; // candidates further from camera 1 are ghosts of far-apart blobs
  int prior_frames = 15;      // the last pose guides identification this many frames after it was seen
  // Ambient learning: a candidate still within `ambient_radius_mm` for `ambient_frames` tracked frames is
  // ambient; forgotten after `ambient_forget_frames` frames unseen.
  double ambient_radius_mm = 3.0;
  int ambient_frames = 15, ambient_forget_frames = 30;
  // An LED whose blob's area, in either frame, is beyond these multiples of the reading's median LED
  // area is partial (merged with another light, or half covered): left out when two others remain.
  // (A pen's LEDs at half a metre: 0.87-1.1 of their median; half covered 0.42-0.6.)
  double partial_area_high = 1.5, partial_area_low = 0.7;
};

class PenTracker {
 public:
  PenTracker(StereoCameras cameras, PenGeometry pen, PenTrackerOptions options = {})
      : cameras_(std::move(cameras)), pen_(pen), options_(options) {}

  // The tip in this frame pair, or nothing when fewer than two LEDs are seen in both frames and
  // identified (all occluded, out of view, a pair whose direction is not known yet, clutter that fits
  // the pen as well as the pen does); last_failure() says which.
  std::optional<TipEstimate> track(const FramePair& frames);

  const StereoCameras& cameras() const { return cameras_; }
  const PenGeometry& pen() const { return pen_; }
  const std::string& last_failure() const { return failure_; }
  std::size_t ambient_count() const;  // lights learnt as the room's
  std::size_t last_candidate_count() const { return last_candidates_; }

 private:
  struct Ambient {
    glm::dvec3 position{0.0};
    int seen = 0, missed = 0;
  };
  void learn_ambient(const std::vector<LedCandidate>& unused);
  bool is_ambient(const glm::dvec3& p) const;

  StereoCameras cameras_;
  PenGeometry pen_;
  PenTrackerOptions options_;
  std::optional<PenPrior> last_;  // the pen's last pose
  int since_seen_ = 0;            // frames since last_ was seen
  std::vector<Ambient> ambient_;
  std::string failure_;
  std::size_t last_candidates_ = 0;
};

}  // namespace airclay
