// The pen's video chain for one stereo frame pair (thesis section 2.3.2): threshold and blobs in each
// frame, blobs matched across the frames by the epipolar constraint, triangulated, identified as LEDs
// by their spacings along the pen, and the tip from them (2.5-2.7). The sensor fusion (Kalman filter,
// orientation) comes after this and is not part of it.
#pragma once

#include <optional>

#include "input/pen/led_blobs.hpp"
#include "input/pen/pen_tip.hpp"
#include "input/pen/stereo_cameras.hpp"
#include "input/pen/synthetic_rig.hpp"

namespace airclay {

struct PenTrackerOptions {
  BlobOptions blobs;
  double epipolar_tolerance_px = 2.0;
  double spacing_tolerance_mm = 6.0;
  int max_blobs = 8;  // per frame, brightest first: more are clutter
};

class PenTracker {
 public:
  PenTracker(StereoCameras cameras, PenGeometry pen, PenTrackerOptions options = {})
      : cameras_(std::move(cameras)), pen_(pen), options_(options) {}

  // The tip in this frame pair, or nothing when fewer than two LEDs are seen in both frames and
  // identified (all occluded, out of view, a pair whose direction is not known yet, clutter).
  std::optional<TipEstimate> track(const FramePair& frames);

  const StereoCameras& cameras() const { return cameras_; }
  const PenGeometry& pen() const { return pen_; }

 private:
  StereoCameras cameras_;
  PenGeometry pen_;
  PenTrackerOptions options_;
  std::optional<glm::dvec3> last_axis_;  // the pen's direction last seen: tells a pair of LEDs apart
};

}  // namespace airclay
