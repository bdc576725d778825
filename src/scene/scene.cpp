#include "scene/scene.hpp"

#include <algorithm>

namespace airclay {

std::vector<Entity> Scene::objects() const {
  std::vector<Entity> out;
  for (Entity e : registry.entities())
    if (registry.has<MeshComponent>(e)) out.push_back(e);
  std::sort(out.begin(), out.end());
  return out;
}

void assign_object(Registry& registry, Entity e, const ObjectSpec& spec) {
  registry.emplace(e, Name{spec.name});
  registry.emplace(e, MeshComponent{spec.mesh});
  registry.emplace(e, spec.transform);
  registry.emplace(e, Material{spec.color});
  registry.emplace(e, LocalBounds{mesh_bounds(spec.mesh->mesh), spec.mesh->revision});
  if (spec.selected) registry.emplace(e, Selected{});
  else registry.remove<Selected>(e);
}

ObjectSpec snapshot_object(const Registry& registry, Entity e) {
  ObjectSpec spec;
  if (auto* n = registry.get<Name>(e)) spec.name = n->value;
  if (auto* m = registry.get<MeshComponent>(e)) spec.mesh = m->asset;
  if (auto* t = registry.get<Transform>(e)) spec.transform = *t;
  if (auto* c = registry.get<Material>(e)) spec.color = c->color;
  spec.selected = registry.has<Selected>(e);
  return spec;
}

Bounds world_bounds(const Registry& registry, Entity e) {
  Bounds out;
  const auto* local = registry.get<LocalBounds>(e);
  if (!local || local->box.empty) return out;
  const glm::dmat4 m = model_matrix(registry, e);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p{corner & 1 ? local->box.max[0] : local->box.min[0],
                       corner & 2 ? local->box.max[1] : local->box.min[1],
                       corner & 4 ? local->box.max[2] : local->box.min[2]};
    out.extend(to_vec3(glm::dvec3(m * glm::dvec4(p, 1.0))));
  }
  return out;
}

glm::dmat4 model_matrix(const Registry& registry, Entity e) {
  const auto* t = registry.get<Transform>(e);
  return t ? t->matrix() : glm::dmat4(1.0);
}

glm::dvec3 world_center(const Registry& registry, Entity e) {
  const auto* local = registry.get<LocalBounds>(e);
  const glm::dmat4 m = model_matrix(registry, e);
  if (!local || local->box.empty) return glm::dvec3(m[3]);
  return glm::dvec3(m * glm::dvec4(to_glm(local->box.center()), 1.0));
}

Bounds scene_bounds(const Scene& scene) {
  Bounds out;
  for (Entity e : scene.objects()) {
    const Bounds b = world_bounds(scene.registry, e);
    if (!b.empty) {
      out.extend(b.min);
      out.extend(b.max);
    }
  }
  return out;
}

}  // namespace airclay
