#include <cmath>
#include <cstdio>
#include "app/panel.hpp"

#include <imgui.h>

#include "app/view_controls.hpp"

namespace airclay::app {

bool draw_view_panel(ViewSettings& view, const PanelContext& c) {
  bool save = false;
  // Bottom left, where neither the orthographic row nor the middle of the perspective view is.
  // Above the status line.
  ImGui::SetNextWindowPos(ImVec2(10, ImGui::GetIO().DisplaySize.y - 36), ImGuiCond_FirstUseEver, ImVec2(0, 1));
  ImGui::SetNextWindowSize(ImVec2(390, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("View (Tab hides)");
  ImGui::Text("%s  %.1f ms", c.device.c_str(), c.frame_ms);

  int layout = view.layout == Layout::Single ? 0 : 1;
  ImGui::RadioButton("single view", &layout, 0);
  ImGui::SameLine();
  ImGui::RadioButton("ortho views + cues", &layout, 1);
  view.layout = layout == 0 ? Layout::Single : Layout::OrthoCues;

  const auto& names = output_mode_names();
  int mode = int(view.stereo.mode);
  if (ImGui::BeginCombo("output", names[size_t(mode)].c_str())) {
    for (int i = 0; i < int(names.size()); ++i)
      if (ImGui::Selectable(names[size_t(i)].c_str(), i == mode)) mode = i;
    ImGui::EndCombo();
  }
  view.stereo.mode = OutputMode(mode);
  if (view.layout == Layout::OrthoCues && is_stereo(view.stereo.mode))
    ImGui::TextDisabled("the cue layout is drawn in mono");

  if (ImGui::CollapsingHeader("stereo", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool off_axis = view.stereo.method == StereoMethod::OffAxis;
    ImGui::Checkbox("off-axis (toe-in when off)", &off_axis);
    view.stereo.method = off_axis ? StereoMethod::OffAxis : StereoMethod::ToeIn;
    ImGui::Checkbox("multiview (one pass)", &view.stereo.multiview);
    ImGui::SameLine();
    ImGui::Checkbox("swap eyes", &view.stereo.swap_eyes);
    float convergence = float(view.stereo.convergence_mm);
    if (ImGui::SliderFloat("convergence mm", &convergence, 0.f, 3000.f, convergence == 0 ? "automatic" : "%.0f"))
      view.stereo.convergence_mm = convergence;
    if (ImGui::Button("converge on selection")) focus_convergence(view, c.scene, c.camera);
    float separation = float(view.stereo.eye_separation_mm);
    if (ImGui::SliderFloat("eye separation mm", &separation, 0.f, 200.f, separation == 0 ? "convergence / 30" : "%.1f"))
      view.stereo.eye_separation_mm = separation;
    ImGui::Checkbox("parallax budget", &view.stereo.parallax_budget);
    if (c.last_frame.stereo) {
      const StereoFrame& f = c.last_frame.stereo_frame;
      ImGui::Text("in use: convergence %.0f mm, separation %.1f mm", f.params.convergence, f.params.eye_separation);
      if (f.params.eye_separation < f.wanted_separation - 1e-9)
        ImGui::Text("budget cut the separation from %.1f mm", f.wanted_separation);
      ImGui::Text("parallax on screen: %.1f .. %.1f mm", f.parallax.crossed_mm, f.parallax.uncrossed_mm);
      ImGui::Text("(limits: -%.1f crossed, +%.1f uncrossed)",
                  view.stereo.max_crossed_mm > 0 ? view.stereo.max_crossed_mm : view.stereo.setup.max_crossed_mm(),
                  view.stereo.setup.interocular_mm);
      ImGui::Text("%s", c.last_frame.multiview ? "eyes in one multiview pass" : "eyes in two passes");
    }
  }
  if (ImGui::CollapsingHeader("display")) {
    float w = float(view.stereo.setup.screen_width_mm), d = float(view.stereo.setup.viewer_distance_mm),
          io = float(view.stereo.setup.interocular_mm);
    if (ImGui::InputFloat("screen width mm", &w) && w > 10) view.stereo.setup.screen_width_mm = w;
    if (ImGui::InputFloat("viewer distance mm", &d) && d > 10) view.stereo.setup.viewer_distance_mm = d;
    if (ImGui::InputFloat("interocular mm", &io) && io > 10) view.stereo.setup.interocular_mm = io;
  }
  if (!c.tool.empty()) {
    ImGui::Text("hand tool: %s (F1-F10)", c.tool.c_str());
    if (!c.tool_hint.empty()) {  // wrapped: the deformation tool's state is longer than the panel is wide
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
      ImGui::TextWrapped("%s", c.tool_hint.c_str());
      ImGui::PopStyleColor();
    }
  }
  if (!c.pen_status.empty()) ImGui::TextWrapped("pen: %s", c.pen_status.c_str());
  if (ImGui::Button("save as my default")) save = true;
  if (!c.undo_name.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("undo: %s", c.undo_name.c_str());
  }
  ImGui::End();
  return save;
}

BooleanPanelAction draw_boolean_panel(BooleanTool& tool, const std::string& a, const std::string& b) {
  if (tool.state() == BooleanTool::State::Idle) return BooleanPanelAction::None;
  BooleanPanelAction action = BooleanPanelAction::None;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::Begin("Boolean", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Text("A: %s (picked first)   B: %s", a.c_str(), b.c_str());
  if (tool.state() == BooleanTool::State::Computing) {
    ImGui::ProgressBar(float(tool.fraction_done()), ImVec2(220, 0));
    ImGui::Text("computing, %.1f s", tool.seconds_running());
    if (ImGui::Button("cancel (Esc)")) action = BooleanPanelAction::Cancel;
  } else if (tool.state() == BooleanTool::State::Ready) {
    for (BooleanOp op : kBooleanOps) {
      char label[256];
      const std::string what = op == BooleanOp::Union          ? a + " and " + b
                               : op == BooleanOp::Intersection ? "what " + a + " and " + b + " share"
                               : op == BooleanOp::AMinusB      ? a + " minus " + b
                                                               : b + " minus " + a;
      if (!tool.made(op)) {  // e.g. two objects sharing only an edge: their union is no manifold
        ImGui::TextDisabled("%s (%s): not a manifold", to_string(op), what.c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tool.why_not(op).c_str());
        continue;
      }
      std::snprintf(label, sizeof label, "%s: %s (%zu faces)", to_string(op), what.c_str(), std::size_t(tool.result(op).n_faces()));
      if (ImGui::RadioButton(label, tool.shown() == op)) tool.show(op);
    }
    ImGui::TextDisabled("J: next result");
    if (ImGui::Button("apply (Enter)")) action = BooleanPanelAction::Apply;
    ImGui::SameLine();
    if (ImGui::Button("cancel (Esc)")) action = BooleanPanelAction::Cancel;
  }
  ImGui::End();
  return action;
}

}  // namespace airclay::app

namespace airclay::app {

SketchPanelAction draw_sketch_panel(SketchTool& tool, double plane_depth) {
  SketchPanelAction action = SketchPanelAction::None;
  // Docked along the left edge, above the status line: it never sits on the drawing area, and a drag
  // that starts on it is the panel's.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kSketchPanelWidth, display.y - 30), ImGuiCond_Always);
  ImGui::Begin("Sketch (I leaves)", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                                 ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextWrapped("%s", tool.status().c_str());
  if (!tool.defects().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.35f, 0.3f, 1.f));
    ImGui::TextWrapped("not sound: %s (marked in red)", describe_defects(tool.defects()).c_str());
    ImGui::PopStyleColor();
  }
  ImGui::TextWrapped("drawing plane: %+.0f mm from the view's centre (shift + wheel)", plane_depth);
  ImGui::Checkbox("sharp curves", &tool.modes.sharp);
  ImGui::Checkbox("symmetry (x = 0)", &tool.modes.symmetry);
  ImGui::Checkbox("hole", &tool.modes.hole);
  ImGui::SameLine();
  ImGui::TextDisabled("the next loop opens one");
  ImGui::Checkbox("guide", &tool.modes.guide);
  ImGui::SameLine();
  ImGui::TextDisabled("the next stroke skins");
  ImGui::SetNextItemWidth(kSketchPanelWidth - 80);
  ImGui::SliderInt("levels", &tool.modes.levels, 0, 4);
  ImGui::TextWrapped("loops to skin: %zu of 2 (loops drawn; alt + click picks one)", tool.loops_for_skinning());
  if (ImGui::Button("skin the last two loops")) action = SketchPanelAction::Skin;
  if (ImGui::Button("clear")) action = SketchPanelAction::Clear;
  ImGui::SameLine();
  if (ImGui::Button("save curves")) action = SketchPanelAction::Save;
  if (tool.selected() >= 0) {
    if (ImGui::Button(tool.network().curve(tool.selected()).sharp ? "make the curve smooth" : "make the curve sharp"))
      action = SketchPanelAction::ToggleSharp;
    if (ImGui::Button("delete the curve (Delete)")) action = SketchPanelAction::Delete;
  }
  if (!tool.network().holes().empty()) {
    char label[48];
    std::snprintf(label, sizeof label, "close the holes (%zu)", tool.network().holes().size());
    if (ImGui::Button(label)) action = SketchPanelAction::CloseHoles;
    ImGui::SameLine();
  }
  if (ImGui::Button("flip the surface")) action = SketchPanelAction::Flip;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("left drag draws, shift + click picks a curve, ctrl + click opens a face, alt + click picks a loop "
                     "to skin; right orbits, middle pans; Ctrl+Z undoes; I leaves");
  ImGui::PopStyleColor();
  ImGui::End();
  return action;
}

void draw_status_line(const std::string& text) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSize(ImVec2(display.x, 0), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::TextUnformatted(text.c_str());
  ImGui::End();
}

namespace {

// What the poses and gesture keys do in each tool, as the legend says it.
std::vector<std::pair<const char*, const char*>> tool_legend(Tool tool) {
  switch (tool) {
    case Tool::Grab:
      return {{"1 pointing", "touch an object (its disk turns yellow); Space captures or lets go"},
              {"2 fist", "move what is held"},
              {"3 four fingers", "turn what is held (tilt the palm: arrows)"},
              {"4 open hand", "A aligns what is held to the palm"},
              {"5 two fingers", "a circle scales along the fingers' axis"},
              {"O / Shift+O", "a circle: scale up / down what is held"}};
    case Tool::Navigate:
      return {{"1 pointing", "fly where the finger points"}, {"4 open hand", "zoom: the wheel moves the hand in depth"}};
    case Tool::SelectPlane:
      return {{"4 open hand", "the plane on the palm (arrows tilt it)"}, {"Enter", "select the vertices on the palm's side"}};
    case Tool::SelectSphere:
    case Tool::Sculpt:
    case Tool::Extrude:
      return {{"1 pointing", tool == Tool::SelectSphere ? "the sphere on the fingertip; Enter (held) paints"
                                                        : tool == Tool::Sculpt ? "the fingertip sphere pushes the surface in"
                                                                               : "the fingertip sphere pulls the surface out"},
              {"O / Shift+O", "a circle: a larger / smaller sphere"}};
    case Tool::Patch:
      return {{"2 fist", "move the selected vertices"}, {"3 four fingers", "turn them"}, {"O / Shift+O", "scale them"}};
    case Tool::Grasp:
      return {{"(three fingertips)", "the simulated hand cannot grasp: use F1"}};
    case Tool::Boolean:
      return {{"1 pointing + T", "pick an object (twice: A, then B)"}, {"O", "compute, then show the next result"},
              {"T", "apply the one shown"}};
    case Tool::Deform:
      return {{"F3, F4", "select vertices; R makes them fixed, Enter the handle"}, {"2 fist", "drag and turn the handle"}};
  }
  return {};
}

}  // namespace

void draw_simulated_hand_legend(Tool tool, HandPose pose, const std::vector<std::string>& holding) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 10, 10), ImGuiCond_Always, ImVec2(1, 0));  // top right, clear of the view panel
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("Simulated hand (H)", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove);
  ImGui::Text("pose: %s    tool: F%d %s", to_string(pose), int(tool) + 1, to_string(tool));
  if (!holding.empty()) {
    std::string held;
    for (const std::string& h : holding) held += (held.empty() ? "" : ", ") + h;
    ImGui::TextColored(ImVec4(1.f, 0.9f, 0.3f, 1.f), "holding: %s", held.c_str());
  }
  ImGui::Separator();
  for (const auto& [keys, does] : tool_legend(tool)) {
    ImGui::TextUnformatted(keys);
    ImGui::SameLine(130);
    ImGui::TextUnformatted(does);
  }
  ImGui::TextDisabled("mouse: the fingertip; wheel: depth; T taps; F1-F10 tools; ? all keys");
  ImGui::End();
}

ObjectEdit draw_object_panel(const std::string& name, const Transform& now, const Vec3& size, std::optional<Transform>& from) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 10, 10), ImGuiCond_FirstUseEver, ImVec2(1, 0));
  ImGui::Begin("Object", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  ImGui::Text("%s: %.1f x %.1f x %.1f mm", name.c_str(), size[0], size[1], size[2]);
  Transform t = now;
  glm::dvec3 degrees = glm::degrees(glm::eulerAngles(now.rotation)) + glm::dvec3(0.0);  // no "-0.0"
  bool changed = false, activated = false, finished = false;
  auto row = [&](const char* label, double* values, const char* format) {
    ImGui::PushID(label);
    for (int k = 0; k < 3; ++k) {
      ImGui::PushID(k);
      ImGui::SetNextItemWidth(72);
      changed |= ImGui::InputDouble("##v", &values[k], 0, 0, format);
      activated |= ImGui::IsItemActivated();
      finished |= ImGui::IsItemDeactivatedAfterEdit();
      ImGui::PopID();
      ImGui::SameLine();
    }
    ImGui::TextUnformatted(label);
    ImGui::PopID();
  };
  row("position mm", &t.translation.x, "%.2f");
  row("rotation deg", &degrees.x, "%.1f");
  row("scale", &t.scale.x, "%.3f");
  ImGui::TextDisabled("type a value, Enter keeps it (one undoable step)");
  ImGui::End();
  if (activated && !from) from = now;
  ObjectEdit edit;
  if (changed || finished) {
    t.rotation = glm::normalize(glm::dquat(glm::radians(degrees)));
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(t.translation[k]) || !std::isfinite(t.scale[k]) || t.scale[k] == 0) return edit;  // not a transform
    edit.live = t;
  }
  edit.done = finished;
  return edit;
}

}  // namespace airclay::app
