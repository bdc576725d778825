#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/output_paths.hpp"
#include "input/hand_recording.hpp"
#include "interaction/hand_tools.hpp"
#include "render/frame.hpp"
#include "render/png.hpp"
#include "scene/scene_file.hpp"
#include "scene/systems.hpp"

namespace airclay::app {

int run_replay(const ReplayOptions& options) {
  if (!options.snapshot.empty()) image_format_from_path(options.snapshot);
  Scene scene = load_scene(options.scene);
  std::vector<std::filesystem::path> inputs = mesh_sources(scene);
  inputs.insert(inputs.end(), {options.scene, options.session});
  refuse_output_over_inputs(options.output, inputs);
  refuse_output_over_inputs(options.snapshot, inputs, "--snapshot");
  refuse_output_over_inputs(options.snapshot, {options.output}, "--snapshot");
  const HandRecording recording = read_hand_recording(options.session);
  CommandStack commands;
  HandTools grabs;
  SystemSchedule systems;
  systems.add("bounds", update_bounds_system);
  const Size size = parse_size(options.size);  // checked before the work
  systems.run(scene, 0);  // bounds for the default camera
  std::vector<std::string> notices;
  auto report = [&] {
    for (std::string& n : grabs.take_notices()) {
      std::cerr << "airclay replay: " << options.session << ": " << n << '\n';
      notices.push_back(std::move(n));
    }
  };
  double last_t = recording.frames.front().t;
  const HandFrame* last_frame = nullptr;
  for (const HandFrame& frame : recording.frames) {
    if (options.at >= 0 && frame.t > options.at) break;
    systems.run(scene, frame.t - last_t);
    grabs.set_view_camera(default_camera(scene, double(size.width) / size.height));
    grabs.update(frame, scene, commands);
    report();
    last_t = frame.t;
    last_frame = &frame;
  }
  unsigned validation = 0;
  if (!options.snapshot.empty()) {
    // The moment the replay stopped: the scene as it is, the hand, and what each hand holds.
    std::vector<CueLink> links;
    for (const auto& h : grabs.held()) links.push_back({h.entity, h.palm});
    const ViewSettings view = resolve_view_settings(scene, options.view);
    HeadlessRenderer renderer({{size.width, size.height}, 4, ""});
    const CameraState camera = default_camera(scene, double(size.width) / size.height);
    write_image(renderer.render(scene, camera, RenderOptions{}, view, last_frame, links, grabs.shapes()),
              options.snapshot);
    validation = renderer.context().validation_messages();
  }
  grabs.release_all(scene, commands, last_t);  // the recording ended: let go where things are
  report();
  save_scene(scene, options.output);
  if (options.json) {
    nlohmann::json j{{"frames", recording.frames.size()}, {"duration", recording.duration()},
                     {"commands", commands.size()}, {"events", nlohmann::json::array()}, {"output", options.output},
                     {"tool", to_string(grabs.tool())}, {"sphere_radius", grabs.sphere_radius()},
                     {"notices", notices}};
    for (const GrabEvent& e : grabs.events()) {
      const char* kind = e.kind == GrabEvent::Kind::Capture ? "capture" : e.kind == GrabEvent::Kind::Release ? "release" : "lost";
      const auto* name = scene.registry.get<Name>(e.entity);
      j["events"].push_back({{"kind", kind}, {"hand", e.hand_id}, {"object", name ? name->value : ""}, {"t", e.t}});
    }
    std::cout << j.dump() << '\n';
  }
  return validation_status(validation);
}

}  // namespace airclay::app
