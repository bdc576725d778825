#include "app/window_app.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <chrono>
#include <thread>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <iostream>

#include "app/commands.hpp"
#include "app/panel.hpp"
#include "app/stereo_ui.hpp"
#include "app/view_controls.hpp"
#include "app/view_options.hpp"
#include "app/window_document.hpp"
#include "app/window_keys.hpp"
#include "app/window_state.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "render/frame.hpp"
#include "render/grid.hpp"
#include "render/swapchain_target.hpp"
#include "render/ui_overlay.hpp"
#include "app/pen_config.hpp"
#include "input/hand_source.hpp"
#include "input/pen/pen_source.hpp"
#include "input/working_volume.hpp"
#include "input/live_sources.hpp"
#include "input/leapc_source.hpp"
#include "input/openxr_source.hpp"
#include "input/simulated_hand.hpp"
#include "interaction/hand_tools.hpp"
#include "interaction/sketch_tool.hpp"
#include "modelling/sketch/network_file.hpp"
#include "render/vk/check.hpp"
#include "scene/picking.hpp"
#include "scene/scene_commands.hpp"
#include "scene/scene_file.hpp"
#include "scene/systems.hpp"

namespace airclay::app {

std::string window_bindings_help() {
  return "Mouse: left drag orbits, right or middle drag (or shift + left drag) pans, wheel zooms,\n"
         "       left click selects the object under the cursor (shift adds), click on empty space clears.\n"
         "Sketch (I): left drag draws a curve on the plane facing you through the view's centre (orbit: right\n"
         "       drag; pan, which moves the plane: middle drag; shift + wheel moves it nearer or farther), or draw\n"
         "       with the pen's tip switch down; shift + click picks a curve, ctrl + click opens the face under the\n"
         "       cursor, alt + click into a hole or near a face's middle picks it as a loop to skin.\n"
         "Deform (F10, with a hand): select vertices (F3, F4), R makes them the fixed region, Enter the handle;\n"
         "       a fist drags and turns the handle, the mesh follows.\n\n"
         "Keys (? in the window lists them too):\n" + key_help_text();
}

namespace {

// The panel's line under the hand tool's name: what its gestures do now.
std::string tool_hint(const HandTools& tools) {
  if (uses_sphere(tools.tool()))
    return "sphere radius " + std::to_string(int(std::lround(tools.sphere_radius()))) + " mm (circle gesture resizes)";
  if (tools.tool() == Tool::Boolean)
    return "point + tap: select; circle: compute, then next; tap: apply; swipe: cancel";
  if (tools.tool() == Tool::Deform) return "R: selection fixed, Enter: handle, fist drags; " + tools.deform().status();
  return "";
}

WindowState& state_of(GLFWwindow* w) { return *static_cast<WindowState*>(glfwGetWindowUserPointer(w)); }


// The ray under the cursor: from the near plane to the far one.
std::pair<glm::dvec3, glm::dvec3> cursor_ray(const WindowState& s, double x, double y) {
  const CameraView view = make_camera_view(s.camera.state(), double(s.width) / s.height, scene_bounds(s.scene));
  const glm::dmat4 inverse = glm::inverse(view.view_projection());
  const double ndc_x = 2.0 * x / s.width - 1.0, ndc_y = 2.0 * y / s.height - 1.0;
  const glm::dvec4 near_point = inverse * glm::dvec4(ndc_x, ndc_y, 0.0, 1.0);
  const glm::dvec4 far_point = inverse * glm::dvec4(ndc_x, ndc_y, 1.0, 1.0);
  return {glm::dvec3(near_point) / near_point.w, glm::dvec3(far_point) / far_point.w};
}

void select_at(WindowState& s, double x, double y, bool add) {
  const auto [a, b] = cursor_ray(s, x, y);
  std::set<Entity> selection = add ? selected_entities(s.scene) : std::set<Entity>{};
  if (!add) s.pick_order.clear();
  if (auto hit = s.picker.pick(s.scene, a, b - a)) {
    if (add && selection.count(hit->entity)) selection.erase(hit->entity);
    else selection.insert(hit->entity);
    std::erase(s.pick_order, hit->entity);
    if (selection.count(hit->entity)) s.pick_order.push_back(hit->entity);
  }
  if (selection != selected_entities(s.scene))
    s.commands.execute(std::make_unique<SelectCommand>(selection), s.scene);
}

// The point under the cursor on the drawing plane: through the view's centre, facing the camera.
glm::dvec3 on_drawing_plane(const WindowState& s, double x, double y) {
  const auto [a, b] = cursor_ray(s, x, y);
  const glm::dvec3 normal = glm::normalize(s.camera.state().eye - s.camera.state().target);
  const glm::dvec3 centre = s.camera.state().target - normal * s.plane_depth;
  const double along = glm::dot(b - a, normal);
  return std::abs(along) < 1e-12 ? centre : a + (b - a) * (glm::dot(centre - a, normal) / along);
}

bool ui_wants_mouse() { return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse; }

// Whether a panel was drawn where the mouse is now. ImGui's WantCaptureMouse is a frame late: a mouse
// that jumps onto a panel and clicks within one frame (a quick flick, xdotool) would reach the scene
// too, and a click in a field would also clear the selection behind it.
bool ui_under(const WindowState& s, double x, double y) {
  if (!ImGui::GetCurrentContext()) return false;
  const ImVec2 p = s.ui_split.fold(ImVec2(float(x), float(y)));  // either eye's copy of a panel
  for (const ImGuiWindow* w : GImGui->Windows)
    if (w->WasActive && !w->Hidden && !(w->Flags & ImGuiWindowFlags_NoInputs) && w->ParentWindow == nullptr &&
        w->Rect().Contains(p))
      return true;
  return false;
}
bool ui_wants_keyboard() { return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard; }

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  WindowState& s = state_of(w);
  if (s.transform && (key == GLFW_KEY_LEFT_CONTROL || key == GLFW_KEY_RIGHT_CONTROL)) {  // snapping on or off
    s.transform->set_snap(action != GLFW_RELEASE);
    show_transform(s);
  }
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  if (s.document.modal()) {  // the dialog or the question on screen takes the keys
    if (action == GLFW_PRESS) s.document.keys.push_back(key);
    return;
  }
  if (ui_wants_keyboard()) return;
  if (const KeyBinding* b = binding_for(s, key, mods, action == GLFW_REPEAT)) b->act(s);
}

void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
  WindowState& s = state_of(w);
  if (s.document.modal() && action == GLFW_PRESS) return;
  if (s.transform) {  // a move, turn or scale: left click keeps it, right click puts it back
    if (action == GLFW_PRESS && button == GLFW_MOUSE_BUTTON_LEFT) confirm_transform(s);
    else if (action == GLFW_PRESS && button == GLFW_MOUSE_BUTTON_RIGHT) cancel_transform(s);
    s.moved = true;  // the release that follows selects nothing
    return;
  }
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  if (action == GLFW_PRESS && (ui_wants_mouse() || ui_under(s, x, y))) return;
  if (action == GLFW_PRESS) {
    s.last_x = s.press_x = x;
    s.last_y = s.press_y = y;
    s.moved = false;
    if (s.simulated_hand) return;  // the mouse moves the hand, not the camera
    if (s.sketching) {  // left draws (shift: picks a curve; ctrl: opens a face; alt: picks a loop), right orbits, middle pans
      if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT)) {
        const auto [a, b] = cursor_ray(s, x, y);
        s.sketch.select_near(a, b - a, 0.02 * glm::length(s.camera.state().eye - s.camera.state().target));
      } else if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_CONTROL)) {
        const auto [a, b] = cursor_ray(s, x, y);
        s.sketch.open_face_at(s.scene, s.commands, a, b - a);
      } else if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_ALT)) {
        const auto [a, b] = cursor_ray(s, x, y);
        s.sketch.pick_loop(a, b - a);
      } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
        s.mouse_drawing = true;
        s.sketch.begin_stroke();
        s.sketch.add_point(on_drawing_plane(s, x, y));
      } else if (button == GLFW_MOUSE_BUTTON_RIGHT) {
        s.orbiting = true;
      } else {
        s.panning = true;
      }
      return;
    }
    if (button == GLFW_MOUSE_BUTTON_LEFT && !(mods & GLFW_MOD_SHIFT)) s.orbiting = true;
    else s.panning = true;
  } else if (action == GLFW_RELEASE) {
    if (s.mouse_drawing && button == GLFW_MOUSE_BUTTON_LEFT) {
      s.mouse_drawing = false;
      s.sketch.end_stroke(s.scene, s.commands);
    } else if (button == GLFW_MOUSE_BUTTON_LEFT && !s.moved && !s.sketching) {
      select_at(s, x, y, mods & GLFW_MOD_SHIFT);
    }
    s.orbiting = s.panning = false;
  }
}

void on_cursor(GLFWwindow* w, double x, double y) {
  WindowState& s = state_of(w);
  const double dx = x - s.last_x, dy = y - s.last_y;
  s.last_x = x;
  s.last_y = y;
  if (std::abs(x - s.press_x) + std::abs(y - s.press_y) > 3) s.moved = true;
  if (s.transform) {
    s.transform->set_mouse({x, y});
    s.transform->set_snap(glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS);
    show_transform(s);
    return;
  }
  if (s.simulated_hand) {
    // The window spans the working volume: 400 mm across, 450 mm from the sensor up.
    s.hand.tip.x = (x / std::max(1u, s.width) - 0.5) * 400.0;
    s.hand.tip.y = (1.0 - y / std::max(1u, s.height)) * 450.0;
  }
  if (s.mouse_drawing) s.sketch.add_point(on_drawing_plane(s, x, y));
  if (s.orbiting) s.camera.orbit(dx * 0.008, dy * 0.008);
  if (s.panning) s.camera.pan(2.0 * dx / s.height, 2.0 * dy / s.height);
}

void on_scroll(GLFWwindow* w, double, double dy) {
  if (ui_wants_mouse()) return;
  WindowState& s = state_of(w);
  if (s.document.modal()) return;
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  if (s.simulated_hand) s.hand.tip.z = std::clamp(s.hand.tip.z - 10.0 * dy, -200.0, 200.0);
  else if (s.sketching && shift) s.plane_depth -= 5.0 * dy;  // the drawing plane nearer or farther
  else s.camera.zoom(std::pow(0.88, dy));
}

void on_resize(GLFWwindow* w, int, int) {
  if (state_of(w).target) state_of(w).target->request_resize();
}

// The line at the bottom: the move, turn or scale under way, else the selection's size and the grid.
std::string status_line(const WindowState& s) {
  if (s.transform) return s.transform->status();
  std::string line;
  const std::set<Entity> selected = selected_entities(s.scene);
  Bounds box;
  for (Entity e : selected)
    if (const Bounds b = world_bounds(s.scene.registry, e); !b.empty) {
      box.extend(b.min);
      box.extend(b.max);
    }
  char text[160];
  if (!box.empty) {
    const Vec3 size = box.size();
    const auto* name = selected.size() == 1 ? s.scene.registry.get<Name>(*selected.begin()) : nullptr;
    std::snprintf(text, sizeof text, "%s: %.1f x %.1f x %.1f mm   ",
                  name ? name->value.c_str() : (std::to_string(selected.size()) + " objects").c_str(), size[0], size[1], size[2]);
    line += text;
  }
  if (s.render.grid) {
    std::snprintf(text, sizeof text, "grid: %g mm squares   ", build_grid(scene_bounds(s.scene)).spacing);
    line += text;
  }
  return line + "? lists the keys";
}

// The close button asks like Q does: the window stays open until the user has decided.
void on_close(GLFWwindow* w) {
  glfwSetWindowShouldClose(w, GLFW_FALSE);
  request_quit(state_of(w));
}

}  // namespace

int run_window(Scene scene, const WindowOptions& options) {
  if (!glfwInit()) throw InputError("cannot open a window: GLFW could not initialise (no display?)");
  struct GlfwGuard {
    ~GlfwGuard() { glfwTerminate(); }
  } guard;
  if (!glfwVulkanSupported()) throw InputError("cannot open a window: GLFW finds no Vulkan loader");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(int(options.width), int(options.height), "airclay", nullptr, nullptr);
  if (!window) throw InputError("cannot open a window: GLFW could not create it");

  WindowState s;
  s.scene = std::move(scene);
  s.view = options.view;
  if (const std::filesystem::path root = autosave_root(); !root.empty())
    s.document.autosave = std::make_unique<AutosaveSlot>(root);
  if (options.recovered) {  // run --recover: the work a crash left, not yet in any file of the user's
    s.document.file.path = options.recovered->info.document;
    s.document.file.opened = options.recovered->info.opened;
    s.commands.mark_unsaved();
    s.document.recovered = true;
    s.document.adopted = options.recovered->folder;
  } else {
    if (!options.opened.empty()) s.document.file = document_for(options.opened);
    const std::vector<Recoverable> left = find_recoverable(autosave_root(), s.document.autosave ? s.document.autosave->folder() : "");
    if (!left.empty()) {
      s.document.offered = left.front();
      log::warn("airclay did not close properly: unsaved work autosaved at " + left.front().info.saved_at +
                " is offered in the window (airclay run --recover takes it without asking)");
    }
  }
  s.width = options.width;
  s.height = options.height;
  s.camera = OrbitCamera(default_camera(s.scene, double(options.width) / options.height));
  // Hands: a recording played in real time drives the grab system; what it holds is linked in the cues.
  std::unique_ptr<HandSource> hands;
  const bool sensor = options.hands == "sensor";
  if (sensor) {
    // The first usable sensor drives the hands; each one that is not usable is named once, and
    // without any the simulated hand stands in.
    std::string why_leap, why_xr;
    if (auto leap = LeapcHandSource::open(why_leap)) {
      log::info("hands: Ultraleap (LeapC)");
      hands = std::move(leap);
    } else if (auto xr = OpenXrHandSource::open(why_xr)) {
      log::info("hands: OpenXR hand tracking");
      hands = std::move(xr);
    } else {
      log::warn("hand sensor Ultraleap (LeapC): " + why_leap);
      log::warn("hand sensor OpenXR hand tracking: " + why_xr);
      log::warn("no hand sensor is usable: the simulated hand is on (H toggles it)");
      s.simulated_hand = true;
    }
  } else if (!options.hands.empty()) {
    hands = std::make_unique<RecordingSource>(read_hand_recording(options.hands), true);
  }
  // The pen: live devices or a recording (its video chain runs here, before the first frame).
  std::unique_ptr<PenSource> pen;
  if (options.pen == "live") {
    pen = LivePenSource::open(load_config_pen_settings());
    log::info("pen: live cameras and sensor unit (config/airclay.json \"pen\")");
  } else if (!options.pen.empty()) {
    log::info("pen: tracking the recording " + options.pen);
    pen = std::make_unique<RecordedPenSource>(read_pen_recording(options.pen), load_config_pen_settings().track);
  }
  std::optional<PenSample> pen_sample;
  std::string pen_status, pen_logged;
  bool pen_drawing = false;
  // --sketch: a network file's strokes drawn one every 10 frames, as the mouse would.
  std::vector<DrawnStroke> sketch_replay;
  if (!options.sketch.empty()) {
    sketch_replay = read_drawn_strokes(options.sketch);
    s.sketching = true;
    log::info("sketch: drawing the " + std::to_string(sketch_replay.size()) + " strokes of " + options.sketch);
  }
  std::size_t sketch_replayed = 0;
  int sketch_frames = 0;
  HandRecording recorded;  // --record: every hand frame the tools saw
  s.recorded_hands = hands != nullptr;
  HandTools grabs;
  grabs.attach(&s.boolean);  // the Boolean hand tool drives the window's Boolean, panel and keys alike
  std::optional<CameraState> synced_camera = s.scene.camera;  // the scene camera the orbit camera last took
  glfwSetWindowUserPointer(window, &s);
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_mouse_button);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetFramebufferSizeCallback(window, on_resize);
  glfwSetWindowCloseCallback(window, on_close);

  vk::ContextCreateInfo info;
  info.device_name = options.device;
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  for (uint32_t i = 0; i < count; ++i) info.instance_extensions.emplace_back(names[i]);
  info.make_surface = [window](VkInstance instance) {
    VkSurfaceKHR surface;
    if (glfwCreateWindowSurface(instance, window, nullptr, &surface) != VK_SUCCESS)
      throw vk::VulkanError("glfwCreateWindowSurface failed");
    return surface;
  };
  unsigned messages = 0;
  {
    vk::Context context(info);
    log::info("rendering on " + context.device_name());
    SwapchainTarget target(
        context,
        [window] {
          int w = 0, h = 0;
          glfwGetFramebufferSize(window, &w, &h);
          return VkExtent2D{uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
        },
        options.vsync, context.clamp_samples(options.samples));
    s.target = &target;
    Viewer viewer(context, target.format());
    // The panel: ImGui's GLFW backend chains to the callbacks set above.
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window, true);
    struct ImGuiGuard {
      std::unique_ptr<UiOverlay> overlay;
      ~ImGuiGuard() {
        overlay.reset();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
      }
    } imgui;
    imgui.overlay = std::make_unique<UiOverlay>(context, target.format().color, 3);
    ImDrawData* draw_data = nullptr;
    viewer.set_overlay([&](VkCommandBuffer cmd, VkImageView output, VkExtent2D extent) {
      if (s.show_panel || s.show_help || s.transform || s.document.modal()) imgui.overlay->record(cmd, output, extent, draw_data);
    });
    double frame_ms = 0;
    SystemSchedule systems;
    systems.add("bounds", update_bounds_system);

    int frames = 0;
    auto last = std::chrono::steady_clock::now();
    const auto started = last;
    s.clock_start = glfwGetTime();  // the hand frames' clock starts now too
    std::optional<HandFrame> hand_frame;
    double simulated_until = -1;  // the simulated hand's frames were given up to this time
    std::string shown_title;
    adopt_saved_sketch(s);
    // Opening a file or recovering replaces the scene: the tools let go of the old one first.
    s.before_scene_replaced = [&] {
      grabs.release_all(s.scene, s.commands, glfwGetTime() - s.clock_start);
      s.boolean.cancel();
      s.boolean_preview.reset();
      s.sketch.forget();
      s.sketching = s.mouse_drawing = false;
      hand_frame.reset();
    };
    while (!s.document.quit && (options.frames < 0 || frames < options.frames)) {
      glfwPollEvents();
      const auto now = std::chrono::steady_clock::now();
      systems.run(s.scene, std::chrono::duration<double>(now - last).count());
      autosave_if_changed(s, glfwGetTime());
      last = now;
      std::vector<CueLink> links;
      const double t_now = std::chrono::duration<double>(now - started).count();
      grabs.set_view_camera(s.camera.state());
      s.hand_tool = grabs.tool();
      auto drive = [&](HandFrame& frame) {
        frame.keys.insert(frame.keys.end(), s.hand_keys.begin(), s.hand_keys.end());
        s.hand_keys.clear();  // a key press counts in one frame
        if (!options.record.empty()) recorded.frames.push_back(frame);
        grabs.update(frame, s.scene, s.commands);
      };
      if (s.simulated_hand) {
        // The frames a 120 Hz sensor would give between two of the window's: a tap or a circle is
        // seen whole however slowly the window draws.
        for (HandFrame& f : simulated_hand_frames(s.hand, simulated_until, t_now)) {
          hand_frame = std::move(f);
          drive(*hand_frame);
        }
        simulated_until = t_now;
        s.hand.keys.clear();
        for (const auto& h : grabs.held()) links.push_back({h.entity, h.palm});
      } else if (hands) {
        if (std::optional<std::vector<HandFrame>> frames = hands->poll_all(t_now)) {
          for (HandFrame& f : *frames) {  // every frame since the last, so gestures are seen whole
            hand_frame = std::move(f);
            drive(*hand_frame);
          }
        } else {
          grabs.release_all(s.scene, s.commands, t_now);  // the source stopped: let go where things are
          if (sensor) {
            log::warn("the " + hands->name() + " session ended: the simulated hand is on (H toggles it)");
            hands.reset();
            s.recorded_hands = false;
            s.simulated_hand = true;
          }
        }
        for (const auto& h : grabs.held()) links.push_back({h.entity, h.palm});
      } else {
        if (hand_frame) grabs.release_all(s.scene, s.commands, t_now);  // the simulated hand was switched off
        hand_frame.reset();
      }
      if (!s.simulated_hand) simulated_until = -1;
      for (const std::string& n : grabs.take_notices()) log::warn(n);
      std::vector<ToolShape> shapes = hand_frame ? grabs.shapes() : std::vector<ToolShape>{};
      if (s.sketching)  // the places the sketch's surface is not sound, in red
        for (const SurfaceDefect& d : s.sketch.defects()) {
          ToolShape mark;
          mark.center = d.where;
          mark.radius = 10;
          mark.warning = true;
          shapes.push_back(mark);
        }
      std::optional<glm::dvec3> drawing_point;  // where the mouse draws, marked in the sketch's preview
      if (s.sketching && !s.simulated_hand) {
        double x = 0, y = 0;
        glfwGetCursorPos(window, &x, &y);
        drawing_point = on_drawing_plane(s, x, y);
      }
      if (pen) {
        for (const PenSample& p : pen->poll(t_now)) {
          pen_sample = p;
          // The tip switch down draws in the sketch tool; up, or the pen lost, ends the stroke.
          const bool down = s.sketching && (p.buttons & 1u) && p.quality != PenQuality::Lost;
          if (down && !pen_drawing) s.sketch.begin_stroke();
          if (down) s.sketch.add_point(device_to_scene(pen_to_device(p.tip), camera_yaw(s.camera.state().eye, s.camera.state().target)));
          if (!down && pen_drawing) s.sketch.end_stroke(s.scene, s.commands);
          pen_drawing = down;
        }
        const PenStatus status = pen->status();
        pen_status = status.text();
        // Logged when a device or the tracking changes (not for every change of the visible LEDs).
        PenStatus quiet = status;
        quiet.leds = {};
        if (const std::string line = quiet.text(); line != pen_logged) log::info("pen: " + pen_status), pen_logged = line;
        if (pen_sample && pen_sample->quality != PenQuality::Lost) {
          ToolShape tip;
          tip.center = device_to_scene(pen_to_device(pen_sample->tip), camera_yaw(s.camera.state().eye, s.camera.state().target));
          tip.active = (pen_sample->buttons & 1u) != 0;  // the tip switch: drawing
          tip.radius = tip.active ? 12.0 : 8.0;
          shapes.push_back(tip);
        }
      }
      if (s.sketching && sketch_replayed < sketch_replay.size() && ++sketch_frames % 10 == 0) {
        const DrawnStroke& stroke = sketch_replay[sketch_replayed++];
        const bool sharp = s.sketch.modes.sharp;
        s.sketch.modes.sharp = stroke.sharp;
        s.sketch.begin_stroke();
        for (const glm::dvec3& p : stroke.points) s.sketch.add_point(p);
        s.sketch.end_stroke(s.scene, s.commands);
        s.sketch.modes.sharp = sharp;
      }
      s.sketch.poll(s.scene);
      for (const std::string& n : s.sketch.take_notices()) log::info("sketch: " + n);
      const BooleanTool::State was = s.boolean.state();
      if (s.boolean.state() == BooleanTool::State::Idle) s.boolean_preview.reset();  // applied or cancelled by hand
      if (s.boolean.poll() == BooleanTool::State::Failed) {
        log::warn("Boolean: " + s.boolean.error());
        s.boolean.cancel();
      } else if (s.boolean.state() == BooleanTool::State::Ready &&
                 (was != BooleanTool::State::Ready || !s.boolean_preview || s.previewed != s.boolean.shown())) {
        if (was != BooleanTool::State::Ready)
          log::info(std::string("Boolean: results ready, showing the ") + to_string(s.boolean.shown()) +
                    "; J shows the next, Enter applies it, Escape cancels");
        s.boolean_preview = s.boolean.preview(s.scene);  // rebuilt only when the result shown changes
        s.previewed = s.boolean.shown();
      }
      // A hand flight (or its undo) moved the scene's camera: the orbit camera follows.
      if (s.scene.camera && (!synced_camera || synced_camera->eye != s.scene.camera->eye ||
                             synced_camera->target != s.scene.camera->target))
        s.camera.set_state(*s.scene.camera);
      synced_camera = s.scene.camera;
      int w = 0, h = 0;
      glfwGetFramebufferSize(window, &w, &h);
      if (w == 0 || h == 0) {
        glfwWaitEventsTimeout(0.1);  // minimised: sleep instead of spinning
        continue;
      }
      s.width = unsigned(w);
      s.height = unsigned(h);
      ImGui_ImplVulkan_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      const UiSplit split = ui_split(s.view, s.width, s.height);
      s.ui_split = split;
      fit_ui_to_half(split);
      ImGui::NewFrame();
      if (s.show_panel) {
        const bool hand_on = s.simulated_hand || s.recorded_hands;
        const PanelContext pc{s.scene, s.camera.state(), s.last_frame, context.device_name(), frame_ms,
                              s.commands.undo_name(), hand_on ? to_string(grabs.tool()) : "",
                              grabs.sphere_radius(), hand_on ? tool_hint(grabs) : "", pen_status};
        if (s.sketching) {
          switch (draw_sketch_panel(s.sketch, s.plane_depth)) {
            case SketchPanelAction::Skin: s.sketch.skin_last_loops(s.scene, s.commands); break;
            case SketchPanelAction::Clear: s.sketch.clear(s.scene, s.commands); break;
            case SketchPanelAction::ToggleSharp: s.sketch.toggle_sharp_selected(s.scene, s.commands); break;
            case SketchPanelAction::Delete: s.sketch.delete_selected(s.scene, s.commands); break;
            case SketchPanelAction::CloseHoles: s.sketch.close_holes(s.scene, s.commands); break;
            case SketchPanelAction::Flip: s.sketch.flip(s.scene, s.commands); break;
            case SketchPanelAction::Save: {
              const std::string path = s.document.file.suggested_path().replace_extension(".curves.json").string();
              try {
                write_curve_network(s.sketch.network(), path);
                log::info("sketch: saved the curve network to " + path);
              } catch (const std::exception& e) {
                log::warn(std::string("sketch: could not save: ") + e.what());
              }
              break;
            }
            default: break;
          }
        }
        auto name_of = [&](Entity e) {
          const auto* n = s.scene.registry.alive(e) ? s.scene.registry.get<Name>(e) : nullptr;
          return n ? n->value : std::string("?");
        };
        switch (draw_boolean_panel(s.boolean, name_of(s.boolean.a()), name_of(s.boolean.b()))) {
          case BooleanPanelAction::Apply:
            s.boolean.apply(s.scene, s.commands);
            s.boolean_preview.reset();
            break;
          case BooleanPanelAction::Cancel:
            s.boolean.cancel();
            s.boolean_preview.reset();
            break;
          default: break;
        }
        if (const std::set<Entity> selected = selected_entities(s.scene); !s.sketching && selected.size() == 1 && !s.transform) {
          const Entity e = *selected.begin();
          if (Transform* now = s.scene.registry.get<Transform>(e)) {
            const auto* name = s.scene.registry.get<Name>(e);
            const ObjectEdit edit =
                draw_object_panel(name ? name->value : "object", *now, world_bounds(s.scene.registry, e).size(), s.object_edit_from);
            if (edit.live) *now = *edit.live;
            if (edit.done && s.object_edit_from) {
              if (!(*s.object_edit_from == *now))
                s.commands.execute(std::make_unique<SetTransformCommand>(e, *s.object_edit_from, *now, "set the transform"), s.scene);
              s.object_edit_from.reset();
            }
          }
        } else {
          s.object_edit_from.reset();
        }
        if (!s.sketching && draw_view_panel(s.view, pc)) {  // sketching: the drawing area is the sketch panel's only
          try {
            save_user_view_settings(s.view);
            log::info("saved the view settings to " + user_config_path());
          } catch (const std::exception& e) {
            log::warn(std::string("could not save the config: ") + e.what());
          }
        }
      }
      if (s.show_help) draw_key_help(s.show_help);
      if (s.simulated_hand && s.show_panel) {
        std::vector<std::string> holding;
        for (const auto& h : grabs.held())
          if (const auto* n = s.scene.registry.alive(h.entity) ? s.scene.registry.get<Name>(h.entity) : nullptr)
            holding.push_back(n->value);
        draw_simulated_hand_legend(grabs.tool(), s.hand.pose, holding);
      }
      draw_status_line(status_line(s));
      // Last: ImGui 1.86 asserts when a window first appears after a modal opened in the same frame.
      draw_document_windows(s);
      ImGui::Render();
      draw_data = ImGui::GetDrawData();
      draw_ui_in_both_halves(split, draw_data);  // side-by-side, top-bottom: each eye sees the panels
      const auto frame_start = std::chrono::steady_clock::now();
      std::optional<Scene> sketch_preview;
      if (s.sketching && !s.boolean_preview) sketch_preview = s.sketch.preview(s.scene, drawing_point);
      const Scene& shown_scene = s.boolean_preview ? *s.boolean_preview : sketch_preview ? *sketch_preview : s.scene;
      s.last_frame = viewer.render(target, shown_scene, s.camera.state(), s.view, s.render,
                                   hand_frame ? &*hand_frame : nullptr, links, shapes);
      frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
      if (options.max_fps > 0)  // --max-fps: the rest of the frame's time asleep
        std::this_thread::sleep_until(now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(1.0 / options.max_fps)));
      if (s.last_frame.drawn) ++frames;
      if (const std::string t = document_title(s); t != shown_title) {
        glfwSetWindowTitle(window, t.c_str());
        shown_title = t;
      }
    }
    end_document(s);
    context.wait_idle();
    messages = context.validation_messages();
    if (!options.record.empty()) {
      if (recorded.frames.empty()) {
        log::warn("--record: no hand was active, nothing recorded (H switches the simulated hand on)");
      } else {
        write_hand_recording(recorded, options.record);
        log::info("recorded " + std::to_string(recorded.frames.size()) + " hand frames to " + options.record);
      }
    }
    s.target = nullptr;
  }
  glfwDestroyWindow(window);
  return validation_status(messages);
}

}  // namespace airclay::app
