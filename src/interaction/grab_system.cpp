#include "interaction/grab_system.hpp"

#include <algorithm>

#include "input/working_volume.hpp"

namespace airclay {
namespace {

double scene_yaw(const Scene& scene) {
  return scene.camera ? camera_yaw(scene.camera->eye, scene.camera->target) : 0.0;
}

bool inside(const Bounds& b, const glm::dvec3& p) {
  return !b.empty && p.x >= b.min[0] && p.x <= b.max[0] && p.y >= b.min[1] && p.y <= b.max[1] && p.z >= b.min[2] &&
         p.z <= b.max[2];
}

}  // namespace

void MoveCommand::apply(Scene& scene) {
  if (scene.registry.alive(entity_)) scene.registry.emplace(entity_, to_);
}
void MoveCommand::undo(Scene& scene) {
  if (scene.registry.alive(entity_)) scene.registry.emplace(entity_, from_);
}

void GrabSystem::commit(Grab& grab, Scene& scene, CommandStack& commands) {
  if (!scene.registry.alive(grab.entity)) return;
  const Transform now = *scene.registry.get<Transform>(grab.entity);
  if (!(now == grab.start)) commands.execute(std::make_unique<MoveCommand>(grab.entity, grab.start, now), scene);
}

void GrabSystem::capture_or_release(int hand_id, const glm::dvec3& tip, Scene& scene, CommandStack& commands,
                                    double t) {
  auto it = grabs_.find(hand_id);
  if (it != grabs_.end()) {
    commit(it->second, scene, commands);
    events_.push_back({GrabEvent::Kind::Release, hand_id, it->second.entity, t});
    grabs_.erase(it);
    return;
  }
  for (Entity e : scene.objects()) {
    const bool taken = std::any_of(grabs_.begin(), grabs_.end(), [&](const auto& g) { return g.second.entity == e; });
    if (taken || !inside(world_bounds(scene.registry, e), tip)) continue;
    Grab g;
    g.entity = e;
    g.start = *scene.registry.get<Transform>(e);
    grabs_[hand_id] = g;
    events_.push_back({GrabEvent::Kind::Capture, hand_id, e, t});
    return;
  }
}

void GrabSystem::update(const HandFrame& frame, Scene& scene, CommandStack& commands) {
  const double yaw = scene_yaw(scene);
  poses_.update(frame);
  const std::vector<Gesture> gestures = gestures_.update(frame);
  const bool space = std::find(frame.keys.begin(), frame.keys.end(), "space") != frame.keys.end();

  // Hands that left the frame let go of what they held, where it is now.
  for (auto it = grabs_.begin(); it != grabs_.end();) {
    const bool present =
        std::any_of(frame.hands.begin(), frame.hands.end(), [&](const Hand& h) { return h.id == it->first; });
    if (present) {
      ++it;
      continue;
    }
    commit(it->second, scene, commands);
    events_.push_back({GrabEvent::Kind::Lost, it->first, it->second.entity, frame.t});
    it = grabs_.erase(it);
  }

  for (const Hand& h : frame.hands) {
    const Finger* index = h.finger(FingerType::Index);
    if (!index) continue;
    const glm::dvec3 tip = device_to_scene(index->tip, yaw);
    const glm::dvec3 palm = device_to_scene(h.palm_position, yaw);
    bool tapped = space;
    for (const Gesture& g : gestures) tapped |= g.hand_id == h.id && g.type == GestureType::KeyTap;
    if (tapped) capture_or_release(h.id, tip, scene, commands, frame.t);

    auto it = grabs_.find(h.id);
    if (it == grabs_.end()) continue;
    Grab& grab = it->second;
    const bool fist = poses_.pose(h.id) == HandPose::Fist;
    if (fist && grab.was_fist && scene.registry.alive(grab.entity)) {
      Transform* t = scene.registry.get<Transform>(grab.entity);
      t->translation += palm - grab.last_palm;  // live; committed as one command on release
    }
    grab.was_fist = fist;
    grab.last_palm = palm;
  }
}

void GrabSystem::release_all(Scene& scene, CommandStack& commands, double t) {
  for (auto& [hand, grab] : grabs_) {
    commit(grab, scene, commands);
    events_.push_back({GrabEvent::Kind::Release, hand, grab.entity, t});
  }
  grabs_.clear();
}

std::vector<GrabSystem::Held> GrabSystem::held() const {
  std::vector<Held> out;
  for (const auto& [hand, grab] : grabs_) out.push_back({grab.entity, grab.last_palm});
  return out;
}

}  // namespace airclay
