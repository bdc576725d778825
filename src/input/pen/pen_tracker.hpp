// The pen's video chain for one stereo frame pair (thesis section 2.3.2): threshold and blobs in each
// frame, every pair of blobs on each other's epipolar lines triangulated as a candidate, the LEDs
// found among the candidates by their spacings along the pen (led_identification), and the tip from
// them (2.5-2.7). A room's still lights are learnt and left out: a candidate that stays within a few
// millimetres for half a second while the pen is tracked elsewhere is ambient, and is ignored until it
// has been gone a second. Cameras that expose apart (frames' t_left and t_right) see a moving pen in
// two places: each LED's blobs are triangulated with the cameras moved by how far the LED moves
// between its exposure and the pair's time (its velocity from the last reading), so the tip is the
// pen's at the pair's time. The sensor fusion (Kalman filter, orientation) comes after this.
#pragma once

#include <array>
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
  // Exposures apart: an LED's velocity is taken from its last reading this recent (s); without one, a
  // frame that finds no pen is tried again with the epipolar tolerance an LED this fast (mm/s) this
  // near (mm) would need.
  double velocity_seconds = 0.2;
  double fastest_mm_s = 1000, nearest_mm = 300;
};

class PenTracker {
 public:
  PenTracker(StereoCameras cameras, PenGeometry pen, PenTrackerOptions options = {})
      : cameras_(std::move(cameras)), pen_(pen), options_(options) {}

  // The tip at this frame pair's time, or nothing when fewer than two LEDs are seen in both frames and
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
  // Each LED of `reading` at the pair's time, when the cameras exposed apart (see above); returns the
  // mean velocity assumed (0 for LEDs with none known).
  glm::dvec3 align_exposures(LedReading& reading, const std::vector<LedCandidate>& candidates,
                       const std::vector<LedBlob>& left, const std::vector<LedBlob>& right, const FramePair& frames) const;
  // How a point near `p` seen by the two cameras moving at velocity u comes out triangulated: p + J u.
  glm::dmat3 exposure_skew(const glm::dvec3& p, const FramePair& frames) const;
  // How far (px) an LED may stray off its epipolar line by moving between the exposures.
  double exposure_slack_px(const FramePair& frames) const;
  bool is_ambient(const glm::dvec3& p) const;

  StereoCameras cameras_;
  PenGeometry pen_;
  PenTrackerOptions options_;
  std::optional<PenPrior> last_;  // the pen's last pose
  int since_seen_ = 0;            // frames since last_ was seen
  std::vector<Ambient> ambient_;
  // Each LED's last position (mm) and the pair's time it was at: its velocity across exposures.
  struct LedSeen {
    double t = 0;
    glm::dvec3 position{0.0};
    glm::dvec3 velocity{0.0};  // mm/s, mean over the interval up to it (from the reading before)
    bool known = false, moving = false;  // moving: velocity is known
  };
  std::array<LedSeen, 4> led_seen_{};
  // Whether `seen` is recent enough at time t to give a velocity from (and not of this instant).
  bool recent(const LedSeen& seen, double t) const;
  std::string failure_;
  std::size_t last_candidates_ = 0;
};

}  // namespace airclay
