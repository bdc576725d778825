// Replaying a recorded hand session through HandTools against a scene, for the interaction tests.
#pragma once

#include <string>

#include "input/hand_recording.hpp"
#include "input/simulated_hand.hpp"
#include "interaction/hand_tools.hpp"
#include "scene/scene_file.hpp"
#include "scene/systems.hpp"
#include "unit/test_paths.hpp"

namespace airclay::test {

inline Entity named(const Scene& scene, const std::string& name) {
  for (Entity e : scene.objects())
    if (scene.registry.get<Name>(e)->value == name) return e;
  return kNoEntity;
}

// A right hand (left for id 1) whose index fingertip is at tip, pointing, or a fist; its palm 15, 15,
// 75 mm from the tip, the other fingertips curled under the palm.
inline Hand pointing_hand(int id, const glm::dvec3& tip, bool fist) {
  Hand h;
  h.id = id;
  h.side = id == 1 ? HandSide::Left : HandSide::Right;
  h.palm_position = tip + glm::dvec3(15, 15, 75);
  for (int k = 0; k < 5; ++k) {
    Finger f;
    f.type = FingerType(k);
    f.tip = k == 1 ? tip : h.palm_position + glm::dvec3(10 * k - 20, -12, -25);
    f.extended = !fist && k == 1;
    h.fingers.push_back(f);
  }
  return h;
}

struct Replayed {
  Scene scene;
  CommandStack commands;
  HandTools tools;
};

// Plays assets/sessions/SESSION against assets/SCENE frame by frame (bounds kept current, the view
// camera the scene's own or the default), then lets go as the end of a recording does.
inline void replay(Replayed& r, const std::string& session, const std::string& scene) {
  r.scene = load_scene(asset(scene));
  const HandRecording rec = read_hand_recording(asset("sessions/" + session));
  for (const HandFrame& f : rec.frames) {
    update_bounds_system(r.scene, 0);
    r.tools.set_view_camera(r.scene.camera.value_or(CameraState{}));
    r.tools.update(f, r.scene, r.commands);
  }
  r.tools.release_all(r.scene, r.commands, rec.frames.back().t);
}

// The simulated hand played through HandTools at 60 Hz, as a user without a sensor drives the tools.
struct SimulatedSession {
  Scene scene;
  CommandStack commands;
  HandTools tools;
  SimulatedHandState hand;
  double t = 0;

  void play(double seconds) {
    for (const double end = t + seconds; t < end; t += 1.0 / 60) {
      tools.update(simulated_hand_frame(hand, t), scene, commands);
      hand.keys.clear();
    }
  }
};

}  // namespace airclay::test
