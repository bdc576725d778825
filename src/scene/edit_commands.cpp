#include "scene/edit_commands.hpp"

#include <stdexcept>

namespace airclay {
namespace {

void require_alive(const Scene& scene, Entity e, const char* what) {
  if (!scene.registry.alive(e)) throw std::logic_error(std::string(what) + ": entity is not in the scene");
}

}  // namespace

void SetMeshCommand::apply(Scene& scene) {
  require_alive(scene, entity_, "set mesh");
  scene.registry.emplace(entity_, MeshComponent{to_});
}
void SetMeshCommand::undo(Scene& scene) {
  require_alive(scene, entity_, "set mesh");
  scene.registry.emplace(entity_, MeshComponent{from_});
}

void SetVertexSelectionCommand::apply(Scene& scene) {
  require_alive(scene, entity_, "select vertices");
  const auto* current = scene.registry.get<SelectedVertices>(entity_);
  had_ = current != nullptr;
  if (current) from_ = *current;
  if (to_.empty()) scene.registry.remove<SelectedVertices>(entity_);
  else scene.registry.emplace(entity_, SelectedVertices{to_});
}
void SetVertexSelectionCommand::undo(Scene& scene) {
  require_alive(scene, entity_, "select vertices");
  if (had_) scene.registry.emplace(entity_, from_);
  else scene.registry.remove<SelectedVertices>(entity_);
}

void SetDeformationRegionsCommand::apply(Scene& scene) {
  require_alive(scene, entity_, "set deformation regions");
  const auto* current = scene.registry.get<DeformationRegions>(entity_);
  had_ = current != nullptr;
  if (current) from_ = *current;
  if (to_.fixed.empty() && to_.handle.empty()) scene.registry.remove<DeformationRegions>(entity_);
  else scene.registry.emplace(entity_, DeformationRegions{to_});
}
void SetDeformationRegionsCommand::undo(Scene& scene) {
  require_alive(scene, entity_, "set deformation regions");
  if (had_) scene.registry.emplace(entity_, DeformationRegions{from_});
  else scene.registry.remove<DeformationRegions>(entity_);
}

void CommandGroup::apply(Scene& scene) {
  for (auto& c : commands_) c->apply(scene);
}
void CommandGroup::undo(Scene& scene) {
  for (auto it = commands_.rbegin(); it != commands_.rend(); ++it) (*it)->undo(scene);
}

const VertexSelection* selected_vertices(const Registry& registry, Entity e) {
  const auto* s = registry.get<SelectedVertices>(e);
  const auto* m = registry.get<MeshComponent>(e);
  if (!s || !m || !m->asset || s->vertices.empty() || !selection_fits(m->asset->mesh, s->vertices)) return nullptr;
  return &s->vertices;
}

const DeformationRegions* deformation_regions(const Registry& registry, Entity e) {
  const auto* r = registry.get<DeformationRegions>(e);
  const auto* m = registry.get<MeshComponent>(e);
  if (!r || !m || !m->asset || r->vertex_count != m->asset->mesh.n_vertices() ||
      !selection_fits(m->asset->mesh, r->fixed) || !selection_fits(m->asset->mesh, r->handle))
    return nullptr;
  return r;
}

MeshAssetPtr editable_copy(const MeshAsset& asset) {
  auto copy = std::make_shared<MeshAsset>();
  copy->mesh = asset.mesh;
  copy->revision = asset.revision + 1;
  return copy;  // no source: saving writes it as a new mesh file
}

}  // namespace airclay
