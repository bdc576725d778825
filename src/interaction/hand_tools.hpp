// Everything the hands do, in one place: each frame is checked (bad hands dropped, frames from the
// past skipped), the poses and gestures are recognised once, the tool keys switch tools, and the frame
// goes to the systems of the current tool: grab (global operations), navigation or the local edits.
// The window, `airclay replay`, the tests and the benchmarks all drive the hands through this.
#pragma once

#include <string>
#include <vector>

#include "interaction/boolean_hand_system.hpp"
#include "interaction/deform_system.hpp"
#include "interaction/grab_system.hpp"
#include "interaction/grasp_system.hpp"
#include "interaction/local_edit_system.hpp"
#include "interaction/navigation_system.hpp"
#include "interaction/tools.hpp"

namespace airclay {

class HandTools {
 public:
  explicit HandTools(const GestureThresholds& thresholds = {}) : poses_(thresholds), gestures_(thresholds) {}

  void update(HandFrame frame, Scene& scene, CommandStack& commands);
  // The Booleans the Boolean tool (F9) starts, shows and applies: the window attaches its own, so the
  // panel and the keys see the same job; otherwise (replay, tests) the tools keep one, polled each frame.
  void attach(BooleanTool* boolean) { boolean_ = boolean; }
  BooleanTool& boolean() { return boolean_ ? *boolean_ : own_boolean_; }
  // The source stopped: let go of everything, commit what is live.
  void release_all(Scene& scene, CommandStack& commands, double t);

  Tool tool() const { return tool_; }
  void set_tool(Tool tool, Scene& scene, CommandStack& commands);
  // The camera the user sees now: navigation starts from it. Set it before update() when it changes.
  void set_view_camera(const CameraState& camera) { view_camera_ = camera; }

  const std::vector<GrabEvent>& events() const { return grabs_.events(); }
  std::vector<GrabSystem::Held> held() const { return grabs_.held(); }
  const std::vector<ToolShape>& shapes() const {
    return tool_ == Tool::Boolean ? boolean_hands_.shapes() : edits_.shapes();
  }
  double sphere_radius() const { return edits_.sphere_radius(); }
  const DeformSystem& deform() const { return deform_; }
  std::size_t grasped() const { return grasps_.grasped(); }
  // Messages for the user since the last call (bad frames, cuts that found nothing), each once.
  std::vector<std::string> take_notices();

 private:
  PoseTracker poses_;
  GestureRecognizer gestures_;
  GrabSystem grabs_;
  GraspSystem grasps_;
  NavigationSystem navigation_;
  LocalEditSystem edits_;
  BooleanHandSystem boolean_hands_;
  DeformSystem deform_;
  BooleanTool* boolean_ = nullptr;
  BooleanTool own_boolean_;
  Tool tool_ = Tool::Grab;
  CameraState view_camera_;
  double last_t_ = -1e300;
  bool warned_bad_hand_ = false, warned_backwards_ = false;
  std::vector<std::string> notices_;
};

}  // namespace airclay
