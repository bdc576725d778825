#include "interaction/grab_system.hpp"

#include <algorithm>
#include <cmath>

#include "input/working_volume.hpp"
#include "interaction/hand_space.hpp"

namespace airclay {
namespace {

// Turns or scales an object's transform about a world point, keeping that point fixed.
void about_point(Transform& t, const glm::dvec3& centre, const glm::dquat& rotation) {
  t.translation = centre + rotation * (t.translation - centre);
  t.rotation = glm::normalize(rotation * t.rotation);
}

}  // namespace

PalmTilt palm_tilt(const Hand& hand) {
  PalmTilt tilt;
  const glm::dvec3 d = glm::length(hand.direction) > 0 ? glm::normalize(hand.direction) : glm::dvec3(0, 0, -1);
  const glm::dvec3 n = glm::length(hand.palm_normal) > 0 ? glm::normalize(hand.palm_normal) : glm::dvec3(0, -1, 0);
  tilt.pitch = std::asin(std::clamp(d.y, -1.0, 1.0));
  tilt.yaw = std::atan2(-d.x, -d.z);
  tilt.roll = std::atan2(n.x, -n.y);
  return tilt;
}

glm::dquat tilt_rotation(const Hand& hand, double yaw, double dt) {
  const PalmTilt tilt = palm_tilt(hand);
  // The largest tilt picks the axis (device axes turned into the scene with the camera's yaw).
  double angle = tilt.pitch;
  glm::dvec3 axis(1, 0, 0);
  if (std::abs(tilt.roll) > std::abs(angle)) {
    angle = tilt.roll;
    axis = {0, 0, -1};  // rolling the palm to the right turns the object clockwise as the user sees it
  }
  if (std::abs(tilt.yaw) > std::abs(angle)) {
    angle = tilt.yaw;
    axis = {0, 1, 0};
  }
  const double beyond = std::abs(angle) - kRotationDeadZone;
  if (beyond <= 0 || dt <= 0) return glm::dquat(1, 0, 0, 0);
  const double turn = (angle > 0 ? 1 : -1) * kRotationGain * beyond * dt;
  return glm::angleAxis(turn, device_direction_to_scene(axis, yaw));
}

double circle_factor(const Gesture& circle) {
  const double factor = 1.0 + circle.radius / kScaleRadius;
  return circle.clockwise ? factor : 1.0 / factor;
}

glm::dvec3 pointing_axis(const Hand& hand, double yaw) {
  const Finger* index = hand.finger(FingerType::Index);
  const glm::dvec3 along = device_direction_to_scene(index ? index->direction : glm::dvec3(0, 0, -1), yaw);
  return glm::length(along) > 0 ? glm::normalize(along) : glm::dvec3(0, 0, -1);
}

void GrabSystem::rotate(Grab& grab, const Hand& hand, double yaw, double dt, Scene& scene) const {
  const glm::dquat turn = tilt_rotation(hand, yaw, dt);
  if (turn == glm::dquat(1, 0, 0, 0)) return;
  Transform* t = scene.registry.get<Transform>(grab.entity);
  about_point(*t, world_center(scene.registry, grab.entity), turn);
}

void GrabSystem::scale(Grab& grab, const Gesture& circle, const Hand& hand, HandPose pose, double yaw,
                       Scene& scene) const {
  const double factor = circle_factor(circle);
  Transform* t = scene.registry.get<Transform>(grab.entity);
  const glm::dvec3 centre = world_center(scene.registry, grab.entity);
  glm::dvec3 s(factor);
  if (pose == HandPose::TwoFingers) {
    // Along the object's local axis nearest to the scene axis the fingers point along.
    const glm::dvec3 along = pointing_axis(hand, yaw);
    int best = 0;
    double best_dot = -1;
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 local(0.0);
      local[k] = 1;
      const double d = std::abs(glm::dot(t->rotation * local, glm::normalize(along)));
      if (d > best_dot) {
        best_dot = d;
        best = k;
      }
    }
    s = glm::dvec3(1.0);
    s[best] = factor;
  }
  // Scale about the centre: the centre's offset from the origin scales in the object's frame.
  const glm::dvec3 offset = glm::inverse(t->rotation) * (t->translation - centre);
  t->scale *= s;
  t->translation = centre + t->rotation * (offset * s);
}

void GrabSystem::align(Grab& grab, const Hand& hand, double yaw, Scene& scene) const {
  // The hand's plane: its up side is opposite the palm normal. Turn that up onto the world's up.
  const glm::dvec3 n = device_direction_to_scene(hand.palm_normal, yaw);
  if (glm::length(n) < 1e-9) return;
  const glm::dvec3 hand_up = -glm::normalize(n), up(0, 1, 0);
  const glm::dvec3 axis = glm::cross(hand_up, up);
  const double angle = std::atan2(glm::length(axis), glm::dot(hand_up, up));
  if (angle < 1e-9) return;
  const glm::dquat turn =
      glm::length(axis) > 1e-12 ? glm::angleAxis(angle, glm::normalize(axis)) : glm::angleAxis(M_PI, glm::dvec3(1, 0, 0));
  about_point(*scene.registry.get<Transform>(grab.entity), world_center(scene.registry, grab.entity), turn);
}

void GrabSystem::commit(Grab& grab, Scene& scene, CommandStack& commands) {
  if (!scene.registry.alive(grab.entity)) return;
  const Transform now = *scene.registry.get<Transform>(grab.entity);
  if (!(now == grab.start))
    commands.execute(std::make_unique<SetTransformCommand>(grab.entity, grab.start, now, "move with the hand"), scene);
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
    g.last_t = t;
    grabs_[hand_id] = g;
    events_.push_back({GrabEvent::Kind::Capture, hand_id, e, t});
    return;
  }
}

void GrabSystem::update(const HandFrame& frame, const PoseTracker& poses, const std::vector<Gesture>& gestures,
                        Scene& scene, CommandStack& commands) {
  const double yaw = scene_yaw(scene);
  const bool space = frame.pressed("space");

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
    if (!scene.registry.alive(grab.entity)) continue;
    const HandPose pose = poses.pose(h.id);
    const bool fist = pose == HandPose::Fist;
    // All live; committed as one command on release.
    if (fist && grab.was_fist) scene.registry.get<Transform>(grab.entity)->translation += palm - grab.last_palm;
    if (pose == HandPose::FourFingers) rotate(grab, h, yaw, frame.t - grab.last_t, scene);
    if (pose == HandPose::OpenHand && frame.pressed("a"))
      align(grab, h, yaw, scene);
    for (const Gesture& g : gestures)
      if (g.hand_id == h.id && g.type == GestureType::Circle &&
          (pose == HandPose::Pointing || pose == HandPose::TwoFingers))
        scale(grab, g, h, pose, yaw, scene);
    grab.was_fist = fist;
    grab.last_palm = palm;
    grab.last_t = frame.t;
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
