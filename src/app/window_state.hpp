// What the window keeps between frames and its callbacks: the scene and its history, the camera and
// view, the tools, the mouse, and the document (its file, saving, autosave, the file dialogs).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/modal_transform.hpp"
#include "app/stereo_ui.hpp"
#include "app/window_document.hpp"
#include "input/simulated_hand.hpp"
#include "interaction/boolean_tool.hpp"
#include "interaction/sketch_tool.hpp"
#include "interaction/tools.hpp"
#include "render/camera.hpp"
#include "render/frame.hpp"
#include "render/scene_renderer.hpp"
#include "render/view_settings.hpp"
#include "scene/command.hpp"
#include "scene/picking.hpp"

namespace airclay {
class SwapchainTarget;
}

namespace airclay::app {

struct WindowState {
  Scene scene;
  CommandStack commands;
  Picker picker;
  OrbitCamera camera;
  RenderOptions render;
  ViewSettings view;
  FrameInfo last_frame;
  bool show_panel = true;
  bool show_help = false;  // ?: the list of keys
  std::optional<ModalTransform> transform;  // G, R, S: a move, turn or scale under way
  std::vector<Entity> pick_order;           // the objects clicked into the selection, first first
  std::optional<Transform> object_edit_from;  // the Object panel's edit under way began on this
  UiSplit ui_split;                            // side-by-side, top-bottom: the panels in both halves
  Tool hand_tool = Tool::Grab;              // the hand tool in use (its keys apply to it)
  bool simulated_hand = false;
  bool recorded_hands = false;
  SimulatedHandState hand;
  std::vector<std::string> hand_keys;  // tool keys pressed since the last hand frame
  BooleanTool boolean;                 // J: a Boolean of the two selected objects, previewed
  std::optional<Scene> boolean_preview;
  BooleanOp previewed = BooleanOp::Union;
  SketchTool sketch;                   // I: strokes to a curve network and its surface
  bool sketching = false;
  bool mouse_drawing = false;
  double plane_depth = 0;              // mm beyond the view's centre the drawing plane lies (shift + wheel)
  double clock_start = 0;              // glfwGetTime() when the frame clock (hand frames' t) was 0
  SwapchainTarget* target = nullptr;
  WindowDocument document;             // the scene's file, unsaved changes, autosave, file dialogs
  // Called before the scene is replaced (Open, Recover): the tools let go of the old one.
  std::function<void()> before_scene_replaced;
  double last_x = 0, last_y = 0, press_x = 0, press_y = 0;
  bool orbiting = false, panning = false, moved = false;
  unsigned width = 1, height = 1;
};

}  // namespace airclay::app
