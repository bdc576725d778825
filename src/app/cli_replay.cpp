#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "input/hand_recording.hpp"
#include "interaction/grab_system.hpp"
#include "scene/scene_file.hpp"
#include "scene/systems.hpp"

namespace airclay::app {

int run_replay(const ReplayOptions& options) {
  Scene scene = load_scene(options.scene);
  const HandRecording recording = read_hand_recording(options.session);
  CommandStack commands;
  GrabSystem grabs;
  SystemSchedule systems;
  systems.add("bounds", update_bounds_system);
  double last_t = recording.frames.front().t;
  for (const HandFrame& frame : recording.frames) {
    systems.run(scene, frame.t - last_t);
    grabs.update(frame, scene, commands);
    last_t = frame.t;
  }
  grabs.release_all(scene, commands, last_t);  // the recording ended: let go where things are
  save_scene(scene, options.output);
  if (options.json) {
    nlohmann::json j{{"frames", recording.frames.size()}, {"duration", recording.duration()},
                     {"commands", commands.size()}, {"events", nlohmann::json::array()}, {"output", options.output}};
    for (const GrabEvent& e : grabs.events()) {
      const char* kind = e.kind == GrabEvent::Kind::Capture ? "capture" : e.kind == GrabEvent::Kind::Release ? "release" : "lost";
      const auto* name = scene.registry.get<Name>(e.entity);
      j["events"].push_back({{"kind", kind}, {"hand", e.hand_id}, {"object", name ? name->value : ""}, {"t", e.t}});
    }
    std::cout << j.dump() << '\n';
  }
  return 0;
}

}  // namespace airclay::app
