#include "app/stereo_ui.hpp"

#include <cmath>

namespace airclay::app {

ImVec2 UiSplit::fold(ImVec2 p) const {
  if (axis == 0 && p.x >= half) p.x -= half;
  if (axis == 1 && p.y >= half) p.y -= half;
  return p;
}

UiSplit ui_split(const ViewSettings& view, unsigned width, unsigned height) {
  UiSplit s;
  if (view.layout != Layout::Single) return s;  // the cue layout is drawn in mono
  if (view.stereo.mode == OutputMode::SideBySideFull || view.stereo.mode == OutputMode::SideBySideHalf) {
    s.axis = 0;
    s.half = float(width / 2);
  } else if (view.stereo.mode == OutputMode::TopBottom) {
    s.axis = 1;
    s.half = float(height / 2);
  }
  return s;
}

void fit_ui_to_half(const UiSplit& split) {
  if (!split.split()) return;
  ImGuiIO& io = ImGui::GetIO();
  (split.axis == 0 ? io.DisplaySize.x : io.DisplaySize.y) = split.half;
  if (io.MousePos.x > -1e30f) io.MousePos = split.fold(io.MousePos);  // -FLT_MAX: no mouse
}

void draw_ui_in_both_halves(const UiSplit& split, ImDrawData* draw_data) {
  if (!split.split() || !draw_data) return;
  const ImVec2 shift = split.axis == 0 ? ImVec2(split.half, 0) : ImVec2(0, split.half);
  for (int l = 0; l < draw_data->CmdListsCount; ++l) {
    ImDrawList* list = draw_data->CmdLists[l];
    const int vertices = list->VtxBuffer.Size, indices = list->IdxBuffer.Size, commands = list->CmdBuffer.Size;
    for (int v = 0; v < vertices; ++v) {
      ImDrawVert copy = list->VtxBuffer[v];
      copy.pos.x += shift.x;
      copy.pos.y += shift.y;
      list->VtxBuffer.push_back(copy);
    }
    for (int i = 0; i < indices; ++i) list->IdxBuffer.push_back(list->IdxBuffer[i]);
    for (int c = 0; c < commands; ++c) {
      ImDrawCmd copy = list->CmdBuffer[c];
      if (copy.UserCallback) continue;
      copy.VtxOffset += unsigned(vertices);
      copy.IdxOffset += unsigned(indices);
      copy.ClipRect.x += shift.x;
      copy.ClipRect.z += shift.x;
      copy.ClipRect.y += shift.y;
      copy.ClipRect.w += shift.y;
      list->CmdBuffer.push_back(copy);
    }
    draw_data->TotalVtxCount += vertices;
    draw_data->TotalIdxCount += indices;
  }
  // The whole window is drawn into, not the half ImGui laid out.
  (split.axis == 0 ? draw_data->DisplaySize.x : draw_data->DisplaySize.y) = 2 * split.half;
}

}  // namespace airclay::app
