// The view panel (Dear ImGui): output mode, layout, stereo parameters, the parallax range in use.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "input/hand_pose.hpp"
#include "interaction/boolean_tool.hpp"
#include "interaction/tools.hpp"
#include "interaction/sketch_tool.hpp"
#include "render/frame.hpp"
#include "render/view_settings.hpp"
#include "scene/scene.hpp"

namespace airclay::app {

struct PanelContext {
  const Scene& scene;
  CameraState camera;
  const FrameInfo& last_frame;
  const std::string& device;
  double frame_ms;
  std::string undo_name;
  std::string tool;  // the hand tool, empty without a hand
  double sphere_radius = 0;
  std::string tool_hint;  // what the hand tool's gestures do, under its name
  std::string pen_status;  // the pen's devices and tracking, empty without a pen
};

// Builds the panel for this frame (between ImGui::NewFrame and ImGui::Render), changing view in place.
// Returns true when the user asked to save the view settings as the default.
bool draw_view_panel(ViewSettings& view, const PanelContext& context);

// The simulated hand's legend (while H has it on): its pose, what each pose and key does in the tool
// in use, and what the hand holds.
void draw_simulated_hand_legend(Tool tool, HandPose pose, const std::vector<std::string>& holding);

// The selected object's position (mm), rotation (degrees about X, Y, Z in turn) and scale as numbers
// to type, and its size. While a field is edited the transform shown is `live`; when the edit ends
// (Enter, Tab, a click elsewhere) `done` says to keep it as one step from `from`, the transform the
// edit began on (kept by the caller between frames).
struct ObjectEdit {
  std::optional<Transform> live;
  bool done = false;
};
ObjectEdit draw_object_panel(const std::string& name, const Transform& now, const Vec3& size, std::optional<Transform>& from);

// A line along the window's bottom edge (what is under way, the selection's size, the grid).
void draw_status_line(const std::string& text);

// The Boolean window while one is under way: progress, the four results to choose from, apply/cancel.
enum class BooleanPanelAction { None, Apply, Cancel };
// `a`, `b`: the two objects' names, A picked first.
BooleanPanelAction draw_boolean_panel(BooleanTool& tool, const std::string& a, const std::string& b);

}  // namespace airclay::app

namespace airclay::app {

// The sketch window while sketching: the network and surface, the modes, the tools.
enum class SketchPanelAction { None, Skin, Clear, Save, ToggleSharp, Delete, CloseHoles, Flip };
// Docked along the window's left edge, this wide, so that it never covers the drawing area.
// `plane_depth`: how far beyond the view's centre the mouse's drawing plane lies (mm).
inline constexpr float kSketchPanelWidth = 250;
SketchPanelAction draw_sketch_panel(SketchTool& tool, double plane_depth);

}  // namespace airclay::app
