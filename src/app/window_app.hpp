// The interactive application window: GLFW, a Vulkan swapchain, the mouse camera, picking, undo.
#pragma once

#include <optional>
#include <string>

#include "render/view_settings.hpp"
#include "scene/autosave.hpp"
#include "scene/scene.hpp"

namespace airclay::app {

struct WindowOptions {
  std::string opened;  // the file the scene was read from (a scene, a mesh, a glTF file); empty: none
  std::optional<Recoverable> recovered;  // the scene is this autosave's work (airclay run --recover)
  unsigned width = 1280, height = 720;
  int frames = -1;  // quit after this many frames; -1: run until closed
  bool vsync = true;
  double max_fps = 0;  // > 0: at most this many frames a second
  unsigned samples = 4;
  std::string device;
  ViewSettings view;
  std::string hands;  // hand recording to play, "sensor" for a live sensor, empty: none
  std::string record;  // write the hand frames of the session here, empty: do not record
  std::string pen;     // "live", a pen recording folder, or empty: no pen
  std::string sketch;  // a curve network file to draw stroke by stroke in the sketch tool
};

// Runs until the window closes (or frames are done). Returns the exit status.
int run_window(Scene scene, const WindowOptions& options);

// The key and mouse bindings, as shown by --help and the README.
std::string window_bindings_help();

}  // namespace airclay::app
