#include <chrono>
#include <optional>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/output_paths.hpp"
#include "render/frame.hpp"
#include "input/hand_recording.hpp"
#include "render/png.hpp"
#include "scene/scene_file.hpp"

namespace airclay::app {

int run_render(const RenderCliOptions& options) {
  const Size size = parse_size(options.size);
  const auto start = std::chrono::steady_clock::now();
  image_format_from_path(options.output);  // an unknown extension is refused before the work
  const Scene scene = load_scene(options.input);
  std::vector<std::filesystem::path> inputs = mesh_sources(scene);
  inputs.insert(inputs.end(), {options.input, options.hands});
  refuse_output_over_inputs(options.output, inputs);
  const double aspect = double(size.width) / size.height;
  CameraState camera = default_camera(scene, aspect);
  if (!options.camera.empty()) camera = parse_camera(options.camera, camera);
  RenderOptions render;
  render.grid = !options.no_grid;
  render.outlines = !options.no_outlines;
  render.points = options.points;
  render.curvature = options.curvature;

  const ViewSettings view = resolve_view_settings(scene, options.view);
  std::optional<HandRecording> hands;
  if (!options.hands.empty()) hands = read_hand_recording(options.hands);
  const HandFrame* frame = hands ? hands->at(options.at) : nullptr;
  HeadlessRenderer renderer({{size.width, size.height}, options.samples, options.device});
  const RgbaImage image = renderer.render(scene, camera, render, view, frame);
  write_image(image, options.output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.json) {
    nlohmann::json j{{"output", options.output},
                     {"width", size.width},
                     {"height", size.height},
                     {"device", renderer.context().device_name()},
                     {"objects", scene.objects().size()},
                     {"seconds", seconds},
                     {"validation_messages", renderer.context().validation_messages()},
                     {"view", to_json(view)}};
    if (frame) {
      j["hands"] = {{"t", frame->t}, {"tips", renderer.last_frame().cues.tips.size()}, {"touched", nlohmann::json::array()}};
      for (const CaptureSphere& s : renderer.last_frame().cues.spheres)
        if (s.touched) j["hands"]["touched"].push_back(scene.registry.get<Name>(s.entity)->value);
    }
    if (const FrameInfo& f = renderer.last_frame(); f.stereo) {
      const StereoParams& p = f.stereo_frame.params;
      j["stereo"] = {{"multiview", f.multiview},
                     {"convergence_mm", p.convergence},
                     {"eye_separation_mm", p.eye_separation},
                     {"wanted_eye_separation_mm", f.stereo_frame.wanted_separation},
                     {"fov_deg", p.fov_deg},
                     {"aspect", p.aspect},
                     {"parallax_crossed_screen_mm", f.stereo_frame.parallax.crossed_mm},
                     {"parallax_uncrossed_screen_mm", f.stereo_frame.parallax.uncrossed_mm}};
    }
    std::cout << j.dump() << '\n';
  }
  return validation_status(renderer.context().validation_messages());
}

}  // namespace airclay::app
