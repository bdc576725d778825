// Navigation with the hand (thesis section 3.3.2): a single pointing finger flies the camera, its tip
// the camera's position and its direction the view direction; an open hand moved up and down zooms,
// keeping the view angle (the camera moves along its view direction, towards or away from what it
// looks at). Motion is relative to where the pose began, so starting a flight never makes the view
// jump. Each flight is one undoable camera command, committed when the pose ends.
#pragma once

#include <optional>

#include "input/hand_pose.hpp"
#include "scene/command.hpp"

namespace airclay {

// Zoom: the distance to the target scales by e for every kZoomHeight mm the open hand rises.
inline constexpr double kZoomHeight = 200.0;
// Flight: scene millimetres per millimetre of fingertip motion.
inline constexpr double kFlightGain = 2.0;

class NavigationSystem {
 public:
  // view: the camera the user sees now (a flight starts from it; the window's mouse may have moved it
  // since the scene's camera was last set).
  void update(const HandFrame& frame, const PoseTracker& poses, const CameraState& view, Scene& scene,
              CommandStack& commands);
  // Ends a flight (the tool changed, the hand left): commits it.
  void finish(Scene& scene, CommandStack& commands);

 private:
  struct Flight {
    int hand_id = 0;
    HandPose pose = HandPose::Unknown;
    std::optional<CameraState> before;  // the scene's camera when the flight began
    CameraState start;                  // the camera the flight moves from
    double yaw = 0;                     // the working volume's yaw then (kept: the camera turns under it)
    glm::dvec3 tip{0.0}, direction{0.0}, palm{0.0};
  };
  std::optional<Flight> flight_;
};

}  // namespace airclay
