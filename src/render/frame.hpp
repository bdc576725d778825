// One frame from scene to target: upload what changed, fit the camera's depth range to what is
// visible, record, submit. The window loop, `airclay render` and the tests all go through here.
#pragma once

#include <memory>

#include "render/offscreen_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/vk/context.hpp"

namespace airclay {

// Returns false when the target had nothing to draw into (minimised window).
bool render_frame(RenderTarget& target, SceneRenderer& renderer, const Scene& scene, const CameraState& camera,
                  const RenderOptions& options);

// The camera a scene is shown with when it has none saved: framing all objects.
CameraState default_camera(const Scene& scene, double aspect);

struct HeadlessCreateInfo {
  VkExtent2D size{1280, 720};
  unsigned samples = 4;  // clamped to what the device supports
  std::string device;    // name substring; empty: the best device
};

// A renderer without a window: the context, an offscreen target and the scene renderer together.
class HeadlessRenderer {
 public:
  explicit HeadlessRenderer(const HeadlessCreateInfo& info);
  RgbaImage render(const Scene& scene, const CameraState& camera, const RenderOptions& options);
  vk::Context& context() { return *context_; }
  SceneRenderer& scene_renderer() { return *renderer_; }

 private:
  std::unique_ptr<vk::Context> context_;
  std::unique_ptr<OffscreenTarget> target_;
  std::unique_ptr<SceneRenderer> renderer_;
};

}  // namespace airclay
