// The setup steps done with the pen itself in the cameras' view, on a recording of them:
// - alignment of the cameras to the world (the world_to_camera of cameras.json, which turns the sensor
//   unit's acceleration into the cameras' frame): while the pen is held still the LEDs give its axis in
//   the cameras' frame and the sensor unit's orientation (gravity and north) gives it in the world; a
//   few directions fix the rotation between the two frames (Wahba's problem, solved by SVD as Kabsch
//   does). No board and no tape measure: hold the pen still in a few directions.
// - the bent tip's pivot samples (bent_tip.hpp): the straight tip and the orientation at each frame.
#pragma once

#include <optional>
#include <vector>

#include "input/pen/pen_samples.hpp"

namespace airclay {

struct AxisPair {
  glm::dvec3 camera{0.0}, world{0.0};  // the pen's axis, unit, in each frame
};

struct CameraAlignment {
  glm::dmat3 world_to_camera{1.0};
  double rms_degrees = 0;     // how far the pairs' axes disagree after the rotation
  double spread_degrees = 0;  // the largest angle between two of the pairs' directions
  std::size_t pairs = 0;
};

// The pen's axis in both frames at every frame where it was tracked and the sensor unit said still.
std::vector<AxisPair> still_axis_pairs(const CameraSeries& series, const StillOptions& still = {});

// The rotation taking world directions to the cameras' frame. Nothing with fewer than 3 pairs or when
// the directions span less than 10 degrees (a rotation about a single direction is not fixed by it).
std::optional<CameraAlignment> align_cameras_to_world(const std::vector<AxisPair>& pairs);

// The straight tip and the orientation at every tracked frame once the orientation filter runs.
std::vector<PivotSample> pivot_samples(const CameraSeries& series);

}  // namespace airclay
