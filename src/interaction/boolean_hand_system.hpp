// Booleans with the hands (tool F9, thesis section 4.4: users place objects with their hands and ask
// for the result). Point at an object — a marker shows where the finger's ray meets it — and tap to
// select it or let it go; with two selected, a circle computes the four results in the background (as
// J does in the window); while they are shown, a circle shows the next one, a tap applies it (one
// undoable step) and a swipe cancels.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "input/gestures.hpp"
#include "input/hand_pose.hpp"
#include "interaction/boolean_tool.hpp"
#include "interaction/tool_shape.hpp"
#include "scene/picking.hpp"

namespace airclay {

class BooleanHandSystem {
 public:
  void update(const HandFrame& frame, const std::vector<Gesture>& gestures, Scene& scene, CommandStack& commands,
              BooleanTool& tool);
  void finish() { shapes_.clear(); }
  // The aim marker: a small sphere where the pointing ray meets an object (active while a tap would
  // pick that object).
  const std::vector<ToolShape>& shapes() const { return shapes_; }
  std::vector<std::string> take_notices();

 private:
  void tap(Scene& scene, CommandStack& commands, BooleanTool& tool, double t);
  void circle(Scene& scene, BooleanTool& tool);

  Picker picker_;
  std::vector<ToolShape> shapes_;
  Entity aimed_ = kNoEntity;
  double aimed_at_ = -1e300;  // when the ray last met aimed_: a tap dips the finger, the aim may slip
  std::vector<std::string> notices_;
};

}  // namespace airclay
