// What the keys and the panel do to the view settings (shared, so both behave the same).
#pragma once

#include "render/frame.hpp"
#include "render/view_settings.hpp"
#include "scene/scene.hpp"

namespace airclay::app {

// Steps through the output modes (mono, the anaglyphs, side-by-side, top-bottom, interlaced).
void cycle_output_mode(ViewSettings& view, int step);
void toggle_layout(ViewSettings& view);
// Puts the convergence plane through the centre of the selected objects; with nothing selected,
// back to automatic (just behind the scene). Returns the convergence distance now set (0: automatic).
double focus_convergence(ViewSettings& view, const Scene& scene, const CameraState& camera);
// Multiplies the eye separation (starting from the one the last frame used when it is automatic).
void scale_eye_separation(ViewSettings& view, const FrameInfo& last_frame, double factor);

}  // namespace airclay::app
