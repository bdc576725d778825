// The hand tools and the keys that pick them. Keys travel in hand frames (GLFW names, lower case), so a
// recording holds the tool changes its user made, and the window sends the same names.
#pragma once

#include <optional>
#include <string>

namespace airclay {

enum class Tool {
  Grab,          // F1: capture, move, turn, scale and align whole objects (the default)
  Navigate,      // F2: the pointing finger flies the camera, the open hand zooms
  SelectPlane,   // F3: a plane on the palm; Enter selects the vertices on the palm's side
  SelectSphere,  // F4: a sphere on the fingertip; Enter (held) adds the vertices inside it
  Patch,         // F5: the grab gestures move, turn and scale the selected vertices
  Sculpt,        // F6: the fingertip sphere pushes the surface in
  Extrude,       // F7: the fingertip sphere pulls the surface out
  Grasp,         // F8: the thesis's first design: a three-finger grasp moves and turns objects
  Boolean,       // F9: point and tap to pick two objects, circle for their Booleans (boolean_hand_system)
  Deform,        // F10: R / Enter make the vertex selection the fixed / handle region, a fist drags the handle
};

inline constexpr const char* kSelectKey = "enter";
inline constexpr const char* kClearSelectionKey = "u";  // unselect
inline constexpr const char* kCutRemoveKey = "k";       // knife: cut the selection out and drop it
inline constexpr const char* kCutSplitKey = "d";        // detach: cut it out as an object of its own
// The deformation tool's: the selection becomes the fixed region (red; Enter: the handle, blue;
// Shift+Enter: one more handle, dragged on its own); the next energy; detail-preserving or linear
// constraints.
inline constexpr const char* kFixedRegionKey = "r";
inline constexpr const char* kAddHandleKey = "shift+enter";  // the selection becomes another handle
inline constexpr const char* kNextEnergyKey = "n";
inline constexpr const char* kDetailKey = "e";

const char* to_string(Tool tool);
// The tool a key picks ("f1" ... "f10"), if it picks one.
std::optional<Tool> tool_for_key(const std::string& key);
// Whether the tool draws the fingertip sphere (and a circle gesture resizes it).
inline bool uses_sphere(Tool t) { return t == Tool::SelectSphere || t == Tool::Sculpt || t == Tool::Extrude; }

}  // namespace airclay
