#include "scene/systems.hpp"

namespace airclay {

void update_bounds_system(Scene& scene, double) {
  scene.registry.each<MeshComponent, LocalBounds>([](Entity, MeshComponent& m, LocalBounds& b) {
    if (b.revision != m.asset->revision) {
      b.box = mesh_bounds(m.asset->mesh);
      b.revision = m.asset->revision;
    }
  });
}

}  // namespace airclay
