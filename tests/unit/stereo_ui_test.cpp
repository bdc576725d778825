// The panels in both eyes' halves (app/stereo_ui): side-by-side and top-bottom lay the UI out in one
// half and draw every vertex again shifted into the other; mono and the cue layout leave it alone.
#include <gtest/gtest.h>

#include <imgui.h>

#include "app/stereo_ui.hpp"

namespace airclay::app {
namespace {

// One ImGui frame without a window or a GPU: a panel with some text, laid out for the split.
struct HeadlessUi {
  HeadlessUi() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.DeltaTime = 1.0f / 60;
  }
  ~HeadlessUi() { ImGui::DestroyContext(); }
  ImDrawData* frame(const UiSplit& split, ImVec2 mouse) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(800, 600);
    io.MousePos = mouse;
    fit_ui_to_half(split);
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::Begin("panel");
    ImGui::Text("some text for both eyes");
    ImGui::End();
    ImGui::Render();
    return ImGui::GetDrawData();
  }
};

TEST(StereoUi, SideBySideDrawsThePanelInBothHalves) {
  ViewSettings view;
  view.stereo.mode = OutputMode::SideBySideHalf;
  const UiSplit split = ui_split(view, 800, 600);
  ASSERT_EQ(split.axis, 0);
  EXPECT_EQ(split.half, 400);
  HeadlessUi ui;
  ui.frame(split, ImVec2(610, 30));  // a window is hidden the frame it first appears
  ImDrawData* d = ui.frame(split, ImVec2(610, 30));
  EXPECT_EQ(ImGui::GetIO().DisplaySize.x, 400) << "laid out for one half";
  EXPECT_EQ(ImGui::GetIO().MousePos.x, 210) << "the mouse in the right half works the left copy";
  const int vertices = d->TotalVtxCount;
  ASSERT_GT(vertices, 0);
  float max_x = 0;
  for (int l = 0; l < d->CmdListsCount; ++l)
    for (const ImDrawVert& v : d->CmdLists[l]->VtxBuffer) max_x = std::max(max_x, v.pos.x);
  EXPECT_LT(max_x, 400);
  draw_ui_in_both_halves(split, d);
  EXPECT_EQ(d->TotalVtxCount, 2 * vertices);
  EXPECT_EQ(d->DisplaySize.x, 800) << "drawn into the whole window";
  for (int l = 0; l < d->CmdListsCount; ++l) {
    const ImDrawList* list = d->CmdLists[l];
    const int n = list->VtxBuffer.Size / 2;
    for (int v = 0; v < n; ++v) {
      EXPECT_FLOAT_EQ(list->VtxBuffer[v + n].pos.x, list->VtxBuffer[v].pos.x + 400);
      EXPECT_FLOAT_EQ(list->VtxBuffer[v + n].pos.y, list->VtxBuffer[v].pos.y);
    }
  }
}

TEST(StereoUi, TopBottomSplitsTheHeightAndMonoNothing) {
  ViewSettings view;
  view.stereo.mode = OutputMode::TopBottom;
  EXPECT_EQ(ui_split(view, 800, 600).axis, 1);
  EXPECT_EQ(ui_split(view, 800, 600).half, 300);
  EXPECT_EQ(ui_split(view, 800, 600).fold(ImVec2(50, 450)).y, 150);
  view.layout = Layout::OrthoCues;
  EXPECT_FALSE(ui_split(view, 800, 600).split()) << "the cue layout is drawn in mono";
  view.layout = Layout::Single;
  for (OutputMode m : {OutputMode::Mono, OutputMode::AnaglyphDubois, OutputMode::Interlaced}) {
    view.stereo.mode = m;
    EXPECT_FALSE(ui_split(view, 800, 600).split());
  }
}

}  // namespace
}  // namespace airclay::app
