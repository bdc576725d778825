#include "app/window_keys.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <set>

#include "app/config_file.hpp"
#include "app/view_controls.hpp"
#include "app/view_options.hpp"
#include "app/window_document.hpp"
#include "app/window_state.hpp"
#include "core/log.hpp"
#include "input/hand_pose.hpp"
#include "interaction/tools.hpp"
#include "render/grid.hpp"
#include "scene/edit_commands.hpp"
#include "scene/scene_commands.hpp"

namespace airclay::app {
namespace {

constexpr int kShift = GLFW_MOD_SHIFT, kCtrl = GLFW_MOD_CONTROL, kAlt = GLFW_MOD_ALT;

using Act = std::function<void(WindowState&)>;
using Applies = std::function<bool(const WindowState&)>;

// The camera moved to see the box whole, looking the way it looks now.
void frame(WindowState& s, const Bounds& box) {
  if (box.empty) return;
  const CameraState now = s.camera.state();
  CameraState framed = frame_bounds(box, now.fov_deg, double(s.width) / s.height, now.eye - now.target);
  framed.orthographic = now.orthographic;
  s.camera.set_state(framed);
}

void frame_all(WindowState& s) { frame(s, scene_bounds(s.scene)); }

void frame_selection(WindowState& s) {
  Bounds box;
  for (Entity e : selected_entities(s.scene))
    if (const Bounds b = world_bounds(s.scene.registry, e); !b.empty) {
      box.extend(b.min);
      box.extend(b.max);
    }
  if (box.empty) log::info("frame the selection: nothing is selected (Home frames all)");
  frame(s, box);
}

// Numpad 1, 3, 7: looking from the front, the right, the top (opposite: from behind, the left,
// below), at the same target and distance.
void look_from(WindowState& s, const glm::dvec3& direction) {
  CameraState c = s.camera.state();
  c.eye = c.target + direction * glm::length(c.eye - c.target);
  s.camera.set_state(c);
}

void toggle_orthographic(WindowState& s) {
  CameraState c = s.camera.state();
  c.orthographic = !c.orthographic;
  s.camera.set_state(c);
  log::info(c.orthographic ? "view: orthographic (numpad 5: perspective)" : "view: perspective (numpad 5: orthographic)");
}

void select_all(WindowState& s) {
  std::set<Entity> all;
  for (Entity e : s.scene.objects()) all.insert(e);
  if (all != selected_entities(s.scene)) s.commands.execute(std::make_unique<SelectCommand>(all), s.scene);
}

// The selected objects removed as one undoable step.
void remove_selection(WindowState& s) {
  const std::set<Entity> selected = selected_entities(s.scene);
  if (selected.empty()) return;
  const auto* name = s.scene.registry.get<Name>(*selected.begin());
  auto group = std::make_unique<CommandGroup>(selected.size() == 1 && name ? "remove " + name->value
                                                                          : "remove " + std::to_string(selected.size()) + " objects");
  for (Entity e : selected) group->add(std::make_unique<RemoveObjectCommand>(e));
  s.commands.execute(std::move(group), s.scene);
}

void start_boolean(WindowState& s) {
  const std::set<Entity> picked = selected_entities(s.scene);
  if (picked.size() != 2) {
    log::warn("Boolean: select exactly two objects (click, then shift-click), then press J");
    return;
  }
  // A is the object picked first (Ctrl+A: the one made first).
  Entity a = *picked.begin(), b = *picked.rbegin();
  const auto first = std::find_if(s.pick_order.begin(), s.pick_order.end(), [&](Entity e) { return picked.count(e) > 0; });
  if (first != s.pick_order.end() && *first == b) std::swap(a, b);
  s.boolean.start(s.scene, a, b);
  log::info("Boolean: computing...");
}

void apply_boolean(WindowState& s) {
  log::info(std::string("Boolean: applied the ") + to_string(s.boolean.shown()) + " (" +
            std::to_string(s.boolean.result(s.boolean.shown()).n_faces()) + " faces); Ctrl+Z undoes it");
  s.boolean.apply(s.scene, s.commands);
  s.boolean_preview.reset();
}

void toggle_sketching(WindowState& s) {
  s.sketching = !s.sketching;
  s.sketch.cancel_stroke();
  log::info(s.sketching ? "sketch: on (left drag draws; I leaves)" : "sketch: off");
}

void save_view_default(WindowState& s) {
  try {
    save_user_view_settings(s.view);
    log::info("saved the view settings to " + user_config_path());
  } catch (const std::exception& e) {
    log::warn(std::string("could not save the config: ") + e.what());
  }
}

Act hand_key(const char* name) {
  return [name](WindowState& s) { s.hand_keys.push_back(name); };
}

bool boolean_ready(const WindowState& s) { return s.boolean.state() == BooleanTool::State::Ready; }

// G, R, S: the selection (or, with nothing selected, the object under the mouse) starts to move,
// turn or scale with the mouse.
void start_transform(WindowState& s, TransformKind kind) {
  std::set<Entity> picked = selected_entities(s.scene);
  const ViewOnScreen view = view_on_screen(s);
  const glm::dvec2 mouse(s.last_x, s.last_y);
  if (picked.empty()) {
    const auto [a, b] = view.ray(mouse);
    if (auto hit = s.picker.pick(s.scene, a, b - a)) {
      picked.insert(hit->entity);
      s.commands.execute(std::make_unique<SelectCommand>(picked), s.scene);
    }
  }
  ModalTransform::Objects start;
  Bounds box;
  for (Entity e : picked)
    if (const auto* t = s.scene.registry.get<Transform>(e)) {
      start.emplace_back(e, *t);
      if (const Bounds b = world_bounds(s.scene.registry, e); !b.empty) {
        box.extend(b.min);
        box.extend(b.max);
      }
    }
  if (start.empty()) {
    log::warn("move, turn, scale: select an object first (click it), or point at one and press the key");
    return;
  }
  const glm::dvec3 pivot = box.empty ? start.front().second.translation : to_glm(box.center());
  s.transform.emplace(kind, std::move(start), pivot, mouse, view, build_grid(scene_bounds(s.scene)).spacing);
  log::info(s.transform->status());
}

Act typed(char c) {
  return [c](WindowState& s) {
    s.transform->type(c);
    show_transform(s);
  };
}

std::vector<KeyBinding> make_bindings() {
  std::vector<KeyBinding> b;
  auto add = [&](int key, int mods, KeyContext c, std::string label, std::string help, Act act, Applies applies = {},
                 bool repeats = false) {
    b.push_back({key, mods, c, std::move(label), std::move(help), std::move(act), std::move(applies), repeats});
  };
  using C = KeyContext;

  // A move, turn or scale under way.
  for (int k = 0; k < 3; ++k)
    add(GLFW_KEY_X + k, 0, C::Transform, std::string(1, char('X' + k)), std::string("constrain to the ") + char('X' + k) +
        " axis (again: the object's own; a third time: free)", [k](WindowState& s) {
          s.transform->constrain(k);
          show_transform(s);
        });
  for (int k = 0; k < 10; ++k) {
    add(GLFW_KEY_0 + k, 0, C::Transform, "0-9", "type the amount (mm, degrees, factor)", typed(char('0' + k)), {}, true);
    add(GLFW_KEY_KP_0 + k, 0, C::Transform, "0-9", "type the amount (mm, degrees, factor)", typed(char('0' + k)), {}, true);
  }
  add(GLFW_KEY_PERIOD, 0, C::Transform, ".", "the typed amount's decimal point", typed('.'));
  add(GLFW_KEY_KP_DECIMAL, 0, C::Transform, ".", "the typed amount's decimal point", typed('.'));
  add(GLFW_KEY_MINUS, 0, C::Transform, "-", "the typed amount's sign", typed('-'));
  add(GLFW_KEY_KP_SUBTRACT, 0, C::Transform, "-", "the typed amount's sign", typed('-'));
  add(GLFW_KEY_BACKSPACE, 0, C::Transform, "Backspace", "take back the last typed character", [](WindowState& s) {
    s.transform->erase();
    show_transform(s);
  }, {}, true);
  add(GLFW_KEY_ENTER, 0, C::Transform, "Enter", "confirm (one undoable step)", confirm_transform);
  add(GLFW_KEY_KP_ENTER, 0, C::Transform, "Enter", "confirm (one undoable step)", confirm_transform);
  add(GLFW_KEY_ESCAPE, 0, C::Transform, "Esc", "cancel: everything back where it was", cancel_transform);

  // A Boolean on screen: its keys come first.
  add(GLFW_KEY_ESCAPE, 0, C::Boolean, "Esc", "cancel the Boolean", [](WindowState& s) {
    s.boolean.cancel();
    s.boolean_preview.reset();
  });
  add(GLFW_KEY_ENTER, 0, C::Boolean, "Enter", "apply the result shown (one undoable step)", apply_boolean, boolean_ready);
  add(GLFW_KEY_KP_ENTER, 0, C::Boolean, "Enter", "apply the result shown (one undoable step)", apply_boolean, boolean_ready);
  add(GLFW_KEY_J, 0, C::Boolean, "J", "show the next of union, intersection and the two differences",
      [](WindowState& s) { s.boolean.show_next(); }, boolean_ready);

  // Sketching.
  const Applies curve_picked = [](const WindowState& s) { return s.sketch.selected() >= 0; };
  add(GLFW_KEY_DELETE, 0, C::Sketch, "Delete", "remove the picked curve",
      [](WindowState& s) { s.sketch.delete_selected(s.scene, s.commands); }, curve_picked);
  add(GLFW_KEY_BACKSPACE, 0, C::Sketch, "Backspace", "remove the picked curve",
      [](WindowState& s) { s.sketch.delete_selected(s.scene, s.commands); }, curve_picked);
  add(GLFW_KEY_ESCAPE, 0, C::Sketch, "Esc", "drop the stroke under way", [](WindowState& s) { s.sketch.cancel_stroke(); },
      [](const WindowState& s) { return s.sketch.drawing(); });

  // The simulated hand: the mouse moves its fingertip, these its pose and gestures.
  const std::pair<HandPose, const char*> poses[] = {{HandPose::Pointing, "pointing (select, point, fly)"},
                                                     {HandPose::Fist, "fist (move what is held, drag the handle)"},
                                                     {HandPose::FourFingers, "four fingers (turn what is held)"},
                                                     {HandPose::OpenHand, "open hand (zoom, align)"},
                                                     {HandPose::TwoFingers, "two fingers (scale along one axis)"}};
  for (int k = 0; k < 5; ++k)
    add(GLFW_KEY_1 + k, 0, C::SimulatedHand, std::to_string(k + 1), std::string("pose: ") + poses[k].second,
        [pose = poses[k].first](WindowState& s) { s.hand.pose = pose; });
  add(GLFW_KEY_SPACE, 0, C::SimulatedHand, "Space", "capture or release the object the fingertip is in",
      [](WindowState& s) { s.hand.keys.push_back("space"); });
  add(GLFW_KEY_A, 0, C::SimulatedHand, "A", "align what is held to the open hand", [](WindowState& s) { s.hand.keys.push_back("a"); });
  add(GLFW_KEY_T, 0, C::SimulatedHand, "T", "tap (a key tap)", [](WindowState& s) { s.hand.tap_started = glfwGetTime() - s.clock_start; });
  add(GLFW_KEY_O, 0, C::SimulatedHand, "O", "draw a clockwise circle (scale up, larger sphere)", [](WindowState& s) {
    s.hand.circle_started = glfwGetTime() - s.clock_start;
    s.hand.circle_clockwise = true;
  });
  add(GLFW_KEY_O, kShift, C::SimulatedHand, "Shift+O", "draw an anticlockwise circle (scale down, smaller sphere)",
      [](WindowState& s) {
        s.hand.circle_started = glfwGetTime() - s.clock_start;
        s.hand.circle_clockwise = false;
      });
  add(GLFW_KEY_LEFT, 0, C::SimulatedHand, "Left", "turn the palm left", [](WindowState& s) { s.hand.yaw += 0.1; }, {}, true);
  add(GLFW_KEY_RIGHT, 0, C::SimulatedHand, "Right", "turn the palm right", [](WindowState& s) { s.hand.yaw -= 0.1; }, {}, true);
  add(GLFW_KEY_UP, 0, C::SimulatedHand, "Up", "tilt the palm up", [](WindowState& s) { s.hand.pitch += 0.1; }, {}, true);
  add(GLFW_KEY_DOWN, 0, C::SimulatedHand, "Down", "tilt the palm down", [](WindowState& s) { s.hand.pitch -= 0.1; }, {}, true);

  // Any hand (simulated or recorded): the tools and their keys.
  static const char* const kToolKeys[] = {"f1", "f2", "f3", "f4", "f5", "f6", "f7", "f8", "f9", "f10"};
  for (int k = 0; k < 10; ++k)
    add(GLFW_KEY_F1 + k, 0, C::Hand, "F" + std::to_string(k + 1), std::string("hand tool: ") + to_string(Tool(k)),
        hand_key(kToolKeys[k]));
  const Applies selecting = [](const WindowState& s) {
    return s.hand_tool == Tool::SelectPlane || s.hand_tool == Tool::SelectSphere || s.hand_tool == Tool::Deform;
  };
  const Applies deforming = [](const WindowState& s) { return s.hand_tool == Tool::Deform; };
  add(GLFW_KEY_ENTER, 0, C::Hand, "Enter", "select (F3: the palm's side; F4: held, paints); deform (F10): the handle",
      hand_key(kSelectKey), selecting);
  add(GLFW_KEY_KP_ENTER, 0, C::Hand, "Enter", "select (F3: the palm's side; F4: held, paints); deform (F10): the handle",
      hand_key(kSelectKey), selecting);
  add(GLFW_KEY_ENTER, kShift, C::Hand, "Shift+Enter", "deform (F10): the selected vertices are one more handle",
      hand_key(kAddHandleKey), deforming);
  add(GLFW_KEY_KP_ENTER, kShift, C::Hand, "Shift+Enter", "deform (F10): the selected vertices are one more handle",
      hand_key(kAddHandleKey), deforming);
  add(GLFW_KEY_R, 0, C::Hand, "R", "deform (F10): the selected vertices are the fixed region", hand_key(kFixedRegionKey), deforming);
  add(GLFW_KEY_N, 0, C::Hand, "N", "deform (F10): the next energy", hand_key(kNextEnergyKey), deforming);
  add(GLFW_KEY_E, 0, C::Hand, "E", "deform (F10): detail-preserving or linear constraints", hand_key(kDetailKey), deforming);
  add(GLFW_KEY_U, 0, C::Hand, "U", "clear the vertex selection", hand_key(kClearSelectionKey));
  add(GLFW_KEY_K, 0, C::Hand, "K", "cut the wholly selected faces out", hand_key(kCutRemoveKey));
  add(GLFW_KEY_D, 0, C::Hand, "D", "split the wholly selected faces off as an object", hand_key(kCutSplitKey));

  // The window.
  add(GLFW_KEY_O, kCtrl, C::Window, "Ctrl+O", "open a scene, a mesh or a glTF file", request_open);
  add(GLFW_KEY_S, kCtrl, C::Window, "Ctrl+S", "save the scene (Save As where it may not write)",
      [](WindowState& s) { request_save(s); });
  add(GLFW_KEY_S, kCtrl | kShift, C::Window, "Ctrl+Shift+S", "save the scene as", [](WindowState& s) { request_save_as(s); });
  add(GLFW_KEY_I, kCtrl, C::Window, "Ctrl+I", "import a mesh, glTF file or scene into the scene", request_import);
  add(GLFW_KEY_E, kCtrl, C::Window, "Ctrl+E", "export the selection (or the scene)", request_export);
  add(GLFW_KEY_Q, kCtrl, C::Window, "Ctrl+Q", "quit (unsaved changes are asked about)", request_quit);
  add(GLFW_KEY_Q, 0, C::Window, "Q", "quit (unsaved changes are asked about)", request_quit);
  add(GLFW_KEY_ESCAPE, 0, C::Window, "Esc", "quit (unsaved changes are asked about)", request_quit);
  add(GLFW_KEY_Z, kCtrl, C::Window, "Ctrl+Z", "undo", [](WindowState& s) { s.commands.undo(s.scene); }, {}, true);
  add(GLFW_KEY_Y, kCtrl, C::Window, "Ctrl+Y", "redo", [](WindowState& s) { s.commands.redo(s.scene); }, {}, true);
  add(GLFW_KEY_Z, kCtrl | kShift, C::Window, "Ctrl+Shift+Z", "redo", [](WindowState& s) { s.commands.redo(s.scene); }, {}, true);
  add(GLFW_KEY_A, kCtrl, C::Window, "Ctrl+A", "select all objects", select_all);
  add(GLFW_KEY_DELETE, 0, C::Window, "Delete", "remove the selected objects", remove_selection);
  add(GLFW_KEY_BACKSPACE, 0, C::Window, "Backspace", "remove the selected objects", remove_selection);
  add(GLFW_KEY_J, 0, C::Window, "J", "the Boolean of the two selected objects (computed in the background)", start_boolean);
  add(GLFW_KEY_I, 0, C::Window, "I", "sketching on or off", toggle_sketching);
  add(GLFW_KEY_H, 0, C::Window, "H", "the simulated hand on or off", [](WindowState& s) { s.simulated_hand = !s.simulated_hand; });
  add(GLFW_KEY_F, 0, C::Window, "F", "frame all objects, looking the way the view looks", frame_all);
  add(GLFW_KEY_HOME, 0, C::Window, "Home", "frame all objects, looking the way the view looks", frame_all);
  add(GLFW_KEY_KP_DECIMAL, 0, C::Window, "Numpad .", "frame the selection", frame_selection);
  add(GLFW_KEY_PERIOD, 0, C::Window, ".", "frame the selection", frame_selection);
  add(GLFW_KEY_KP_1, 0, C::Window, "Numpad 1", "look from the front", [](WindowState& s) { look_from(s, {0, 0, 1}); });
  add(GLFW_KEY_KP_1, kCtrl, C::Window, "Ctrl+Numpad 1", "look from behind", [](WindowState& s) { look_from(s, {0, 0, -1}); });
  add(GLFW_KEY_KP_3, 0, C::Window, "Numpad 3", "look from the right", [](WindowState& s) { look_from(s, {1, 0, 0}); });
  add(GLFW_KEY_KP_3, kCtrl, C::Window, "Ctrl+Numpad 3", "look from the left", [](WindowState& s) { look_from(s, {-1, 0, 0}); });
  add(GLFW_KEY_KP_7, 0, C::Window, "Numpad 7", "look from the top", [](WindowState& s) { look_from(s, {0, 1, 0}); });
  add(GLFW_KEY_KP_7, kCtrl, C::Window, "Ctrl+Numpad 7", "look from below", [](WindowState& s) { look_from(s, {0, -1, 0}); });
  add(GLFW_KEY_KP_5, 0, C::Window, "Numpad 5", "perspective or orthographic", toggle_orthographic);
  add(GLFW_KEY_W, 0, C::Window, "W", "polygon outlines on or off", [](WindowState& s) { s.render.outlines = !s.render.outlines; });
  add(GLFW_KEY_P, 0, C::Window, "P", "vertex points on or off", [](WindowState& s) { s.render.points = !s.render.points; });
  add(GLFW_KEY_G, 0, C::Window, "G", "move the selection with the mouse (X, Y, Z constrain; type mm; Ctrl snaps to the grid)",
      [](WindowState& s) { start_transform(s, TransformKind::Move); });
  add(GLFW_KEY_R, 0, C::Window, "R", "turn the selection with the mouse (X, Y, Z constrain; type degrees; Ctrl snaps to 15)",
      [](WindowState& s) { start_transform(s, TransformKind::Rotate); });
  add(GLFW_KEY_S, 0, C::Window, "S", "scale the selection with the mouse (X, Y, Z constrain; type a factor; Ctrl snaps to 0.1)",
      [](WindowState& s) { start_transform(s, TransformKind::Scale); });
  add(GLFW_KEY_G, kShift, C::Window, "Shift+G", "ground grid on or off", [](WindowState& s) { s.render.grid = !s.render.grid; });
  add(GLFW_KEY_Y, 0, C::Window, "Y", "Gaussian-curvature colours on or off (red positive, blue saddles)",
      [](WindowState& s) { s.render.curvature = !s.render.curvature; });
  add(GLFW_KEY_M, 0, C::Window, "M", "next output mode (mono, anaglyphs, side-by-side, top-bottom, interlaced)",
      [](WindowState& s) { cycle_output_mode(s.view, 1); });
  add(GLFW_KEY_M, kShift, C::Window, "Shift+M", "previous output mode", [](WindowState& s) { cycle_output_mode(s.view, -1); });
  add(GLFW_KEY_L, 0, C::Window, "L", "layout: single view or the orthogonal-view cue mode", [](WindowState& s) { toggle_layout(s.view); });
  add(GLFW_KEY_C, 0, C::Window, "C", "converge the stereo pair on the selection (nothing selected: automatic)",
      [](WindowState& s) { focus_convergence(s.view, s.scene, s.camera.state()); });
  add(GLFW_KEY_LEFT_BRACKET, 0, C::Window, "[", "smaller eye separation",
      [](WindowState& s) { scale_eye_separation(s.view, s.last_frame, 1 / 1.25); }, {}, true);
  add(GLFW_KEY_RIGHT_BRACKET, 0, C::Window, "]", "larger eye separation",
      [](WindowState& s) { scale_eye_separation(s.view, s.last_frame, 1.25); }, {}, true);
  add(GLFW_KEY_V, 0, C::Window, "V", "stereo in one multiview pass or two passes",
      [](WindowState& s) { s.view.stereo.multiview = !s.view.stereo.multiview; });
  add(GLFW_KEY_X, 0, C::Window, "X", "swap the eyes", [](WindowState& s) { s.view.stereo.swap_eyes = !s.view.stereo.swap_eyes; });
  add(GLFW_KEY_B, 0, C::Window, "B", "parallax budget on or off",
      [](WindowState& s) { s.view.stereo.parallax_budget = !s.view.stereo.parallax_budget; });
  add(GLFW_KEY_TAB, 0, C::Window, "Tab", "the panels on or off", [](WindowState& s) { s.show_panel = !s.show_panel; });
  add(GLFW_KEY_S, kCtrl | kAlt, C::Window, "Ctrl+Alt+S", "save the view settings as your default (user config)", save_view_default);
  add(GLFW_KEY_SLASH, kShift, C::Window, "?", "this list of keys on or off", [](WindowState& s) {
    s.show_help = !s.show_help;
    if (s.show_help) log::info("keys: the list of " + std::to_string(window_key_bindings().size()) + " keys is on screen (? hides it)");
  });
  return b;
}

}  // namespace

const char* describe(KeyContext context) {
  switch (context) {
    case KeyContext::Transform: return "Moving, turning or scaling (G, R, S)";
    case KeyContext::Boolean: return "With a Boolean on screen";
    case KeyContext::Sketch: return "Sketching (I)";
    case KeyContext::SimulatedHand: return "The simulated hand (H)";
    case KeyContext::Hand: return "With a hand (simulated or recorded)";
    case KeyContext::Window: return "The window";
  }
  return "";
}

ViewOnScreen view_on_screen(const WindowState& s) {
  const CameraView view = make_camera_view(s.camera.state(), double(s.width) / s.height, scene_bounds(s.scene));
  return {view.view_projection(), double(s.width), double(s.height), s.camera.state().forward()};
}

void show_transform(WindowState& s) {
  for (const auto& [e, t] : s.transform->current())
    if (auto* now = s.scene.registry.get<Transform>(e)) *now = t;
}

void confirm_transform(WindowState& s) {
  show_transform(s);
  auto group = std::make_unique<CommandGroup>(s.transform->name());
  const ModalTransform::Objects now = s.transform->current();
  for (std::size_t k = 0; k < now.size(); ++k)
    if (!(now[k].second == s.transform->start()[k].second))
      group->add(std::make_unique<SetTransformCommand>(now[k].first, s.transform->start()[k].second, now[k].second,
                                                       s.transform->name()));
  log::info(s.transform->summary() + ": done; Ctrl+Z undoes it");
  if (!group->empty()) s.commands.execute(std::move(group), s.scene);
  s.transform.reset();
}

void cancel_transform(WindowState& s) {
  for (const auto& [e, t] : s.transform->start())
    if (auto* now = s.scene.registry.get<Transform>(e)) *now = t;
  s.transform.reset();
  log::info("move, turn, scale: cancelled");
}

const std::vector<KeyBinding>& window_key_bindings() {
  static const std::vector<KeyBinding> bindings = make_bindings();
  return bindings;
}

bool context_active(const WindowState& s, KeyContext context) {
  if (s.transform) return context == KeyContext::Transform;  // it takes every key until it ends
  switch (context) {
    case KeyContext::Transform: return false;
    case KeyContext::Boolean: return s.boolean.state() != BooleanTool::State::Idle;
    case KeyContext::Sketch: return s.sketching;
    case KeyContext::SimulatedHand: return s.simulated_hand;
    case KeyContext::Hand: return s.simulated_hand || s.recorded_hands;
    case KeyContext::Window: return true;
  }
  return false;
}

const KeyBinding* binding_for(const WindowState& s, int key, int mods, bool repeat) {
  mods &= kShift | kCtrl | kAlt | GLFW_MOD_SUPER;  // Caps Lock and Num Lock change nothing
  for (KeyContext c : {KeyContext::Transform, KeyContext::Boolean, KeyContext::Sketch, KeyContext::SimulatedHand,
                       KeyContext::Hand, KeyContext::Window}) {
    if (!context_active(s, c)) continue;
    for (const KeyBinding& b : window_key_bindings())
      if (b.context == c && b.key == key && b.mods == mods && (!b.applies || b.applies(s)))
        return repeat && !b.repeats ? nullptr : &b;
  }
  return nullptr;
}

namespace {

// The table by context, the window's first, one line per label: bindings that share a label and a
// help (Enter and the keypad's Enter) are one line.
std::vector<std::pair<KeyContext, std::vector<std::pair<std::string, std::string>>>> by_context() {
  std::vector<std::pair<KeyContext, std::vector<std::pair<std::string, std::string>>>> out;
  for (KeyContext c : {KeyContext::Window, KeyContext::Transform, KeyContext::Boolean, KeyContext::Sketch,
                       KeyContext::SimulatedHand, KeyContext::Hand}) {
    auto& lines = out.emplace_back(c, std::vector<std::pair<std::string, std::string>>{}).second;
    for (const KeyBinding& b : window_key_bindings())
      if (b.context == c && std::find(lines.begin(), lines.end(), std::pair{b.label, b.help}) == lines.end())
        lines.emplace_back(b.label, b.help);
  }
  return out;
}

}  // namespace

std::string key_help_text() {
  std::string text;
  for (const auto& [context, lines] : by_context()) {
    text += std::string(describe(context)) + ":\n";
    for (const auto& [label, help] : lines) text += "  " + label + std::string(label.size() < 14 ? 14 - label.size() : 1, ' ') + help + "\n";
  }
  return text;
}

void draw_key_help(bool& open) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(720.f, display.x - 20), std::min(560.f, display.y - 20)), ImGuiCond_Appearing);
  if (!ImGui::Begin("Keys (? closes)", &open, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Mouse: left drag orbits, right or middle drag pans, wheel zooms, click selects (shift adds).");
  ImGui::PopStyleColor();
  for (const auto& [context, lines] : by_context()) {
    if (!ImGui::CollapsingHeader(describe(context), ImGuiTreeNodeFlags_DefaultOpen)) continue;
    if (ImGui::BeginTable(describe(context), 2, ImGuiTableFlags_RowBg)) {
      ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("Ctrl+Numpad 7 ").x);
      ImGui::TableSetupColumn("does", ImGuiTableColumnFlags_WidthStretch);
      for (const auto& [label, help] : lines) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(label.c_str());
        ImGui::TableSetColumnIndex(1);
        ImGui::TextWrapped("%s", help.c_str());  // never clipped, however narrow the window
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace airclay::app
