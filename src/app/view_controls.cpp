#include "app/view_controls.hpp"

#include <algorithm>

#include "scene/scene_commands.hpp"

namespace airclay::app {

void cycle_output_mode(ViewSettings& view, int step) {
  const int n = int(output_mode_names().size());
  view.stereo.mode = OutputMode(((int(view.stereo.mode) + step) % n + n) % n);
}

void toggle_layout(ViewSettings& view) {
  view.layout = view.layout == Layout::Single ? Layout::OrthoCues : Layout::Single;
}

double focus_convergence(ViewSettings& view, const Scene& scene, const CameraState& camera) {
  Bounds selected;
  for (Entity e : selected_entities(scene)) {
    const Bounds b = world_bounds(scene.registry, e);
    if (!b.empty) {
      selected.extend(b.min);
      selected.extend(b.max);
    }
  }
  if (selected.empty) {
    view.stereo.convergence_mm = 0;
    return 0;
  }
  view.stereo.convergence_mm = std::max(1.0, glm::dot(to_glm(selected.center()) - camera.eye, camera.forward()));
  return view.stereo.convergence_mm;
}

void scale_eye_separation(ViewSettings& view, const FrameInfo& last_frame, double factor) {
  double current = view.stereo.eye_separation_mm;
  if (current <= 0) current = last_frame.stereo ? last_frame.stereo_frame.params.eye_separation : 20.0;
  view.stereo.eye_separation_mm = std::clamp(current * factor, 0.1, 500.0);
}

}  // namespace airclay::app
