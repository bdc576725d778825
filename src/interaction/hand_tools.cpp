#include "interaction/hand_tools.hpp"

#include <utility>

#include "input/frame_checks.hpp"

namespace airclay {

void HandTools::set_tool(Tool tool, Scene& scene, CommandStack& commands) {
  if (tool == tool_) return;
  // Whatever the old tool was doing ends here, committed where it is.
  if (tool_ == Tool::Grab) grabs_.release_all(scene, commands, last_t_);
  grasps_.release_all(scene, commands);
  navigation_.finish(scene, commands);
  edits_.finish(scene, commands);
  boolean_hands_.finish();
  deform_.finish(scene, commands);
  tool_ = tool;
}

void HandTools::update(HandFrame frame, Scene& scene, CommandStack& commands) {
  if (frame.t < last_t_) {
    if (!warned_backwards_)
      notices_.push_back("hand frames: time went backwards (" + std::to_string(frame.t) + " s after " +
                         std::to_string(last_t_) + " s); such frames are skipped");
    warned_backwards_ = true;
    return;
  }
  last_t_ = frame.t;
  if (auto bad = drop_bad_hands(frame)) {
    if (!warned_bad_hand_) notices_.push_back("hand frames: " + *bad + " (further ones silently)");
    warned_bad_hand_ = true;
  }
  for (const std::string& key : frame.keys)
    if (auto t = tool_for_key(key)) set_tool(*t, scene, commands);
  poses_.update(frame);
  const std::vector<Gesture> gestures = gestures_.update(frame);
  if (tool_ == Tool::Grab) grabs_.update(frame, poses_, gestures, scene, commands);
  if (tool_ == Tool::Grasp) grasps_.update(frame, gestures, scene, commands);
  if (tool_ == Tool::Navigate) navigation_.update(frame, poses_, view_camera_, scene, commands);
  if (!boolean_) own_boolean_.poll();
  if (tool_ == Tool::Boolean) boolean_hands_.update(frame, gestures, scene, commands, boolean());
  if (tool_ == Tool::Deform) deform_.update(frame, poses_, scene, commands);
  // Local edits see every frame: the cut and clear keys work whatever the tool.
  edits_.update(frame, tool_, poses_, gestures, scene, commands);
}

void HandTools::release_all(Scene& scene, CommandStack& commands, double t) {
  grabs_.release_all(scene, commands, t);
  grasps_.release_all(scene, commands);
  navigation_.finish(scene, commands);
  edits_.finish(scene, commands);
  deform_.finish(scene, commands);
}

std::vector<std::string> HandTools::take_notices() {
  std::vector<std::string> out = std::exchange(notices_, {});
  for (std::string& n : edits_.take_notices()) out.push_back(std::move(n));
  for (std::string& n : boolean_hands_.take_notices()) out.push_back(std::move(n));
  for (std::string& n : deform_.take_notices()) out.push_back(std::move(n));
  return out;
}

}  // namespace airclay
