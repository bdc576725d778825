// The panels in both eyes' images. In side-by-side and top-bottom output each eye sees one half of the
// window (a 3D television stretches each half to the whole screen), so a panel drawn once would be
// seen by one eye only: the UI is laid out for one half and drawn in both, and the mouse in either
// half works it.
#pragma once

#include <imgui.h>

#include "render/view_settings.hpp"

namespace airclay::app {

struct UiSplit {
  int axis = -1;     // -1: the whole window; 0: halves side by side; 1: one above the other
  float half = 0;    // the half's width (axis 0) or height (axis 1), pixels
  bool split() const { return axis >= 0; }
  // A window coordinate in the half's own (the right or lower half folded onto the first).
  ImVec2 fold(ImVec2 p) const;
};

UiSplit ui_split(const ViewSettings& view, unsigned width, unsigned height);

// After the platform backend's NewFrame: ImGui's display is one half, the mouse folded into it.
void fit_ui_to_half(const UiSplit& split);

// After ImGui::Render: every draw list drawn again in the second half.
void draw_ui_in_both_halves(const UiSplit& split, ImDrawData* draw_data);

}  // namespace airclay::app
