#include "render/frame.hpp"

#include "render/grid.hpp"

namespace airclay {

bool render_frame(RenderTarget& target, SceneRenderer& renderer, const Scene& scene, const CameraState& camera,
                  const RenderOptions& options) {
  renderer.prepare(scene);
  auto frame = target.begin_frame();
  if (!frame) return false;
  const double aspect = double(frame->extent.width) / double(frame->extent.height);
  const CameraView view = make_camera_view(camera, aspect, visible_bounds(scene_bounds(scene)));
  renderer.record(*frame, scene, view, options);
  target.end_frame();
  return true;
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
  renderer_ = std::make_unique<SceneRenderer>(*context_, target_->format());
}

RgbaImage HeadlessRenderer::render(const Scene& scene, const CameraState& camera, const RenderOptions& options) {
  render_frame(*target_, *renderer_, scene, camera, options);
  return target_->pixels();
}

}  // namespace airclay
