#include "render/frame.hpp"

#include <cstdlib>
#include <cstring>

#include "core/log.hpp"
#include "input/working_volume.hpp"
#include "render/grid.hpp"

namespace airclay {

Viewer::Viewer(vk::Context& context, const TargetFormat& format)
    : context_(context), format_(format), renderer_(context, format), compositor_(context, format.color) {}

bool Viewer::multiview_usable() const {
  if (!context_.supports_multiview()) return false;
  if (const char* force = std::getenv("AIRCLAY_FORCE_MULTIVIEW"); force && std::strcmp(force, "1") == 0) return true;
  if (context_.driver_id() == VK_DRIVER_ID_MESA_LLVMPIPE) {
    static bool said = false;
    if (!said) log::debug("lavapipe: multiview mis-routes clipped primitives; stereo renders the eyes in two passes");
    said = true;
    return false;
  }
  return true;
}

FrameInfo Viewer::render(RenderTarget& target, const Scene& scene, const CameraState& camera,
                         const ViewSettings& view, const RenderOptions& options, const HandFrame* hands,
                         const std::vector<CueLink>& links, const std::vector<ToolShape>& shapes) {
  FrameInfo info;
  renderer_.prepare(scene, options);
  const bool cue_layout = view.layout == Layout::OrthoCues;
  const Bounds objects = scene_bounds(scene);
  const GridLines grid = build_grid(objects);
  const Bounds visible = visible_bounds(objects, grid);
  const bool cues = wants_cues(scene, hands, links, shapes);
  if (cues || cue_layout)
    info.cues = build_cues(scene, hands, camera_yaw(camera.eye, camera.target), grid, cue_layout, links, shapes);
  auto frame = target.begin_frame();
  if (!frame) return info;
  info.drawn = true;
  if (cue_layout) {
    // The cue layout is the thesis's alternative to stereo: its views are mono.
    record_ortho_cues(*frame, scene, camera, options, info.cues, visible, info);
  } else if (is_stereo(view.stereo.mode)) {
    record_stereo(*frame, scene, camera, view, options, cues ? &info.cues : nullptr, objects,
                  visible, info);
  } else {
    const double aspect = double(frame->extent.width) / double(frame->extent.height);
    ViewSet views;
    views.view[0] = make_camera_view(camera, aspect, visible);
    const VkRect2D full{{0, 0}, frame->extent};
    renderer_.begin(*frame, options);
    renderer_.draw(*frame, views, full, scene, options);
    if (cues) renderer_.draw_cues(*frame, views, full, info.cues, true);
    renderer_.end(*frame);
  }
  if (overlay_) overlay_(frame->cmd, frame->output, frame->extent);
  target.end_frame();
  return info;
}

void Viewer::record_ortho_cues(const FrameAttachments& frame, const Scene& scene, const CameraState& camera,
                               const RenderOptions& options, const Cues& cues, const Bounds& visible,
                               FrameInfo& info) {
  info.panes = ortho_cue_panes(frame.extent, camera, visible);
  RenderOptions pane_options = options;
  pane_options.side_grid = true;
  renderer_.begin(frame, options);
  for (const Pane& pane : info.panes) {
    ViewSet views;
    views.view[0] = pane.view;
    renderer_.draw(frame, views, pane.area, scene, pane_options);
    renderer_.draw_cues(frame, views, pane.area, cues, pane.kind == PaneKind::Perspective);
  }
  renderer_.end(frame);
}

void Viewer::record_stereo(const FrameAttachments& frame, const Scene& scene, const CameraState& camera,
                           const ViewSettings& view, const RenderOptions& options, const Cues* cues,
                           const Bounds& objects, const Bounds& visible, FrameInfo& info) {
  const EyeLayout layout = eye_layout(view.stereo.mode, frame.extent);
  const bool multiview = view.stereo.multiview && multiview_usable();
  if (!eyes_ || eyes_.extent().width != layout.extent.width || eyes_.extent().height != layout.extent.height ||
      eyes_.multiview() != multiview) {
    context_.wait_idle();  // frames in flight may still read the old eye images
    eyes_ = EyeImages(context_, format_, layout.extent, multiview);
    compositor_.bind(eyes_);  // before this frame's commands use the set
  }
  info.stereo = true;
  info.stereo_frame = stereo_frame(camera, layout.aspect, objects, visible, view.stereo);
  const StereoViews views = stereo_views(camera, info.stereo_frame.params, view.stereo.method);
  const VkRect2D full{{0, 0}, layout.extent};

  eyes_.begin(frame.cmd);
  info.multiview = multiview;
  if (info.multiview) {
    const FrameAttachments both = eyes_.both(frame.cmd);
    ViewSet set;
    set.view[0] = views.eye[0];
    set.view[1] = views.eye[1];
    set.count = 2;
    renderer_.begin(both, options);
    renderer_.draw(both, set, full, scene, options);
    if (cues) renderer_.draw_cues(both, set, full, *cues, true);
    renderer_.end(both);
  } else {
    for (uint32_t i = 0; i < 2; ++i) {
      const FrameAttachments one = eyes_.eye(frame.cmd, i);
      ViewSet set;
      set.view[0] = views.eye[i];
      renderer_.begin(one, options);
      renderer_.draw(one, set, full, scene, options);
      if (cues) renderer_.draw_cues(one, set, full, *cues, true);
      renderer_.end(one);
    }
  }
  eyes_.end(frame.cmd);
  compositor_.record(frame.cmd, frame.output, frame.extent, eyes_, view.stereo.mode, view.stereo.swap_eyes);
}

CameraState default_camera(const Scene& scene, double aspect) {
  if (scene.camera) return *scene.camera;
  return frame_bounds(scene_bounds(scene), 50.0, aspect);
}

HeadlessRenderer::HeadlessRenderer(const HeadlessCreateInfo& info) {
  vk::ContextCreateInfo create;
  create.device_name = info.device;
  context_ = std::make_unique<vk::Context>(create);
  target_ = std::make_unique<OffscreenTarget>(*context_, info.size, context_->clamp_samples(info.samples));
  viewer_ = std::make_unique<Viewer>(*context_, target_->format());
}

RgbaImage HeadlessRenderer::render(const Scene& scene, const CameraState& camera, const RenderOptions& options,
                                   const ViewSettings& view, const HandFrame* hands,
                                   const std::vector<CueLink>& links, const std::vector<ToolShape>& shapes) {
  last_ = viewer_->render(*target_, scene, camera, view, options, hands, links, shapes);
  return target_->pixels();
}

}  // namespace airclay
