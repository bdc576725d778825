// One frame from scene to target: upload what changed, fit the camera's depth range to what is
// visible, record (mono; or both eyes, in one multiview pass or two, then the composite pass), submit.
// The window loop, `airclay render`, `airclay run --headless`, the tests and the benchmarks all go
// through Viewer.
#pragma once

#include <functional>
#include <memory>

#include "render/compositor.hpp"
#include "render/cues.hpp"
#include "render/eye_images.hpp"
#include "render/ortho_layout.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/stereo_setup.hpp"
#include "render/view_settings.hpp"
#include "render/vk/context.hpp"

namespace airclay {

struct FrameInfo {
  bool drawn = false;  // false: the target had nothing to draw into (minimised window)
  bool stereo = false;
  bool multiview = false;  // both eyes in one pass
  StereoFrame stereo_frame;
  std::vector<Pane> panes;  // the orthogonal-view cue layout's panes, when it was drawn
  Cues cues;                // the cues drawn, if hands were given
};

class Viewer {
 public:
  Viewer(vk::Context& context, const TargetFormat& format);
  // hands: the tracked hands in device space (cues and avatar), or none.
  FrameInfo render(RenderTarget& target, const Scene& scene, const CameraState& camera, const ViewSettings& view,
                   const RenderOptions& options, const HandFrame* hands = nullptr,
                   const std::vector<CueLink>& links = {}, const std::vector<ToolShape>& shapes = {});
  SceneRenderer& scene_renderer() { return renderer_; }
  // Called after the scene (and the stereo composite) with the frame's single-sample output, for a UI.
  using Overlay = std::function<void(VkCommandBuffer cmd, VkImageView output, VkExtent2D extent)>;
  void set_overlay(Overlay overlay) { overlay_ = std::move(overlay); }
  // Whether stereo frames may use one multiview pass on this device. Not on lavapipe (Mesa llvmpipe):
  // its multiview sends every primitive of a draw that needs clipping to view 0, so both eyes of a
  // clipped mesh land in the left image (docs/architecture.md). AIRCLAY_FORCE_MULTIVIEW=1 overrides,
  // for comparisons and for the test that watches for the defect.
  bool multiview_usable() const;

 private:
  // objects: the scene's bounds; visible: with the grid (both computed once a frame).
  void record_stereo(const FrameAttachments& frame, const Scene& scene, const CameraState& camera,
                     const ViewSettings& view, const RenderOptions& options, const Cues* cues, const Bounds& objects,
                     const Bounds& visible, FrameInfo& info);
  void record_ortho_cues(const FrameAttachments& frame, const Scene& scene, const CameraState& camera,
                         const RenderOptions& options, const Cues& cues, const Bounds& visible, FrameInfo& info);

  vk::Context& context_;
  TargetFormat format_;
  SceneRenderer renderer_;
  Compositor compositor_;
  EyeImages eyes_;
  Overlay overlay_;
};

// The camera a scene is shown with when it has none saved: framing all objects.
CameraState default_camera(const Scene& scene, double aspect);

struct HeadlessCreateInfo {
  VkExtent2D size{1280, 720};
  unsigned samples = 4;  // clamped to what the device supports
  std::string device;    // name substring; empty: the best device
};

// A renderer without a window: the context, an offscreen target and the viewer together.
class HeadlessRenderer {
 public:
  explicit HeadlessRenderer(const HeadlessCreateInfo& info);
  RgbaImage render(const Scene& scene, const CameraState& camera, const RenderOptions& options,
                   const ViewSettings& view = {}, const HandFrame* hands = nullptr,
                   const std::vector<CueLink>& links = {}, const std::vector<ToolShape>& shapes = {});
  vk::Context& context() { return *context_; }
  SceneRenderer& scene_renderer() { return viewer_->scene_renderer(); }
  Viewer& viewer() { return *viewer_; }
  const FrameInfo& last_frame() const { return last_; }

 private:
  std::unique_ptr<vk::Context> context_;
  std::unique_ptr<OffscreenTarget> target_;
  std::unique_ptr<Viewer> viewer_;
  FrameInfo last_;
};

}  // namespace airclay
