#include "interaction/grasp_system.hpp"

#include <algorithm>
#include <optional>

#include "interaction/grab_system.hpp"
#include "interaction/hand_space.hpp"

namespace airclay {
namespace {

struct Tips {
  glm::dvec3 thumb, index, middle;
  double spread() const { return glm::length(thumb - index) + glm::length(index - middle) + glm::length(middle - thumb); }
  glm::dvec3 barycentre() const { return (thumb + index + middle) / 3.0; }
  // The frame of the plane of the tips: x from thumb to index, z its normal (figure 3.7's two vectors).
  std::optional<glm::dquat> frame() const {
    const glm::dvec3 x = index - thumb, n = glm::cross(x, middle - thumb);
    if (glm::length(x) < 1e-6 || glm::length(n) < 1e-6) return std::nullopt;
    const glm::dvec3 ux = glm::normalize(x), uz = glm::normalize(n), uy = glm::cross(uz, ux);
    return glm::quat_cast(glm::dmat3(ux, uy, uz));
  }
};

std::optional<Tips> tips_of(const Hand& h, double yaw) {
  const Finger *t = h.finger(FingerType::Thumb), *i = h.finger(FingerType::Index), *m = h.finger(FingerType::Middle);
  if (!t || !i || !m) return std::nullopt;
  return Tips{device_to_scene(t->tip, yaw), device_to_scene(i->tip, yaw), device_to_scene(m->tip, yaw)};
}

}  // namespace

void GraspSystem::commit(Grasp& g, Scene& scene, CommandStack& commands) {
  if (!scene.registry.alive(g.entity)) return;
  const Transform now = *scene.registry.get<Transform>(g.entity);
  if (!(now == g.start))
    commands.execute(std::make_unique<SetTransformCommand>(g.entity, g.start, now, "grasp"), scene);
}

void GraspSystem::release_all(Scene& scene, CommandStack& commands) {
  for (auto& [hand, g] : grasps_) commit(g, scene, commands);
  grasps_.clear();
}

void GraspSystem::update(const HandFrame& frame, const std::vector<Gesture>& gestures, Scene& scene,
                         CommandStack& commands) {
  const double yaw = scene_yaw(scene);
  for (auto it = grasps_.begin(); it != grasps_.end();) {  // a hand that left lets go where it is
    const bool present = std::any_of(frame.hands.begin(), frame.hands.end(), [&](const Hand& h) { return h.id == it->first; });
    if (present) {
      ++it;
      continue;
    }
    commit(it->second, scene, commands);
    it = grasps_.erase(it);
  }
  for (const Hand& h : frame.hands) {
    const auto tips = tips_of(h, yaw);
    if (!tips) continue;
    const double spread = tips->spread();
    auto it = grasps_.find(h.id);
    if (it == grasps_.end()) {
      if (spread >= kGraspThreshold) continue;
      for (Entity e : scene.objects()) {
        const bool taken = std::any_of(grasps_.begin(), grasps_.end(), [&](const auto& g) { return g.second.entity == e; });
        if (taken || !inside(world_bounds(scene.registry, e), tips->barycentre())) continue;
        Grasp g;
        g.entity = e;
        g.start = *scene.registry.get<Transform>(e);
        g.barycentre = tips->barycentre();
        g.frame = tips->frame().value_or(glm::dquat(1, 0, 0, 0));
        grasps_[h.id] = g;
        break;
      }
      continue;
    }
    Grasp& g = it->second;
    if (spread > kGraspThreshold * kGraspReleaseMargin) {
      commit(g, scene, commands);
      grasps_.erase(it);
      continue;
    }
    Transform* t = scene.registry.get<Transform>(g.entity);
    const glm::dvec3 b = tips->barycentre();
    t->translation += b - g.barycentre;
    g.barycentre = b;
    if (const auto f = tips->frame()) {
      const glm::dquat turn = glm::normalize(*f * glm::inverse(g.frame));
      const glm::dvec3 centre = world_center(scene.registry, g.entity);
      t->translation = centre + turn * (t->translation - centre);
      t->rotation = glm::normalize(turn * t->rotation);
      g.frame = *f;
    }
  }
  // The other hand's circle scales what is grasped (the thesis's two-handed scale).
  for (const Gesture& c : gestures) {
    if (c.type != GestureType::Circle) continue;
    for (auto& [hand, g] : grasps_) {
      if (hand == c.hand_id || !scene.registry.alive(g.entity)) continue;
      Transform* t = scene.registry.get<Transform>(g.entity);
      const double f = circle_factor(c);
      const glm::dvec3 centre = world_center(scene.registry, g.entity);
      t->translation = centre + (t->translation - centre) * f;
      t->scale *= f;
    }
  }
}

}  // namespace airclay
