#include "scene/picking.hpp"

namespace airclay {

const FaceBvh& Picker::bvh_for(const MeshAssetPtr& asset) {
  Cached& c = cache_[asset.get()];
  if (!c.bvh || c.asset.expired() || c.revision != asset->revision) {
    c.bvh = std::make_unique<FaceBvh>(asset->mesh);
    c.asset = asset;
    c.revision = asset->revision;
  }
  return *c.bvh;
}

std::optional<PickHit> Picker::pick(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& direction) {
  std::optional<PickHit> best;
  const glm::dvec3 dir = glm::normalize(direction);
  for (Entity e : scene.objects()) {
    const auto* m = scene.registry.get<MeshComponent>(e);
    const glm::dmat4 model = model_matrix(scene.registry, e);
    const glm::dmat4 inverse = glm::inverse(model);
    // In object space the direction is not unit length; t stays a world-space parameter.
    Ray ray;
    ray.origin = to_vec3(glm::dvec3(inverse * glm::dvec4(origin, 1.0)));
    ray.direction = to_vec3(glm::dvec3(inverse * glm::dvec4(dir, 0.0)));
    if (best) ray.t_max = best->distance;
    if (auto hit = bvh_for(m->asset).ray_cast(ray)) {
      best = PickHit{e, hit->face, origin + dir * hit->t, hit->t};
    }
  }
  return best;
}

}  // namespace airclay
