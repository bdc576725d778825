// Moving, turning and scaling the selection with the mouse and keys, Blender's way: G, R or S
// starts; the mouse sets the amount; X, Y or Z constrains to that world axis (pressed again: the
// first object's own axis; a third time: free again); digits typed set the amount exactly (mm,
// degrees, a factor); Ctrl held snaps (the grid's spacing, 15 degrees, tenths); Enter or a left click
// confirms it as one undoable step, Esc or a right click puts everything back. The geometry lives
// here, without the window; the keys and the mouse reach it through window_app.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/math.hpp"
#include "scene/components.hpp"
#include "scene/registry.hpp"

namespace airclay::app {

enum class TransformKind { Move, Rotate, Scale };

// What maps the world to the window's pixels (x right, y down).
struct ViewOnScreen {
  glm::dmat4 view_projection{1.0};
  double width = 1, height = 1;
  glm::dvec3 forward{0, 0, -1};  // the camera's viewing direction
  glm::dvec2 project(const glm::dvec3& world) const;
  // The point at the pixel on the plane through `at` facing the camera.
  glm::dvec3 unproject(const glm::dvec2& pixel, const glm::dvec3& at) const;
  // The ray under the pixel: its points on the near and the far plane.
  std::pair<glm::dvec3, glm::dvec3> ray(const glm::dvec2& pixel) const;
};

class ModalTransform {
 public:
  using Objects = std::vector<std::pair<Entity, Transform>>;
  // `start`: the objects and their transforms as the transform begins; `pivot`: the selection's
  // centre (world); `grid_mm`: the snapping step of a move.
  ModalTransform(TransformKind kind, Objects start, glm::dvec3 pivot, glm::dvec2 mouse, ViewOnScreen view,
                 double grid_mm);

  void set_mouse(glm::dvec2 mouse);
  void set_snap(bool snap) { snap_ = snap; }
  // An axis key: world axis, then the first object's own, then free again.
  void constrain(int axis);
  // A typed character of the amount (digits, '.', '-' turns the sign); false if it is none of those.
  bool type(char c);
  void erase();  // Backspace: the last typed character

  Objects current() const;  // the objects' transforms now
  std::string summary() const;  // what it does now: "Move along X (world): 20.0, 0.0, 0.0 mm"
  std::string status() const;   // the summary, what was typed, and the keys
  TransformKind kind() const { return kind_; }
  const Objects& start() const { return start_; }
  std::string name() const;  // the undo step's: "move", "rotate", "scale"

 private:
  std::optional<double> typed_amount() const;
  glm::dvec3 axis_direction() const;  // unit, world
  double move_amount_along(const glm::dvec3& direction) const;  // mm the mouse moved along it
  double angle() const;  // a turn's: radians about axis_direction(), typed or the mouse's (snapped)

  TransformKind kind_;
  Objects start_;
  glm::dvec3 pivot_;
  glm::dvec2 start_mouse_, mouse_;
  ViewOnScreen view_;
  double grid_mm_;
  int axis_ = -1;      // -1: free
  bool local_ = false;
  bool snap_ = false;
  std::string typed_;
  double turned_ = 0;  // the mouse's angle about the pivot, unwrapped past half turns
  double last_angle_ = 0;
};

}  // namespace airclay::app
