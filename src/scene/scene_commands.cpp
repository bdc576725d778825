#include "scene/scene_commands.hpp"

#include <stdexcept>

namespace airclay {
namespace {
void require_alive(const Scene& scene, Entity e, const char* what) {
  if (!scene.registry.alive(e)) throw std::logic_error(std::string(what) + ": entity is not in the scene");
}
void set_selection(Scene& scene, const std::set<Entity>& entities) {
  for (Entity e : scene.objects()) {
    if (entities.count(e)) scene.registry.emplace(e, Selected{});
    else scene.registry.remove<Selected>(e);
  }
}
}  // namespace

void AddObjectCommand::apply(Scene& scene) {
  if (entity_ == kNoEntity) entity_ = scene.registry.create();
  else scene.registry.revive(entity_);
  assign_object(scene.registry, entity_, spec_);
}
void AddObjectCommand::undo(Scene& scene) { scene.registry.destroy(entity_); }

void RemoveObjectCommand::apply(Scene& scene) {
  require_alive(scene, entity_, "remove");
  spec_ = snapshot_object(scene.registry, entity_);
  scene.registry.destroy(entity_);
}
void RemoveObjectCommand::undo(Scene& scene) {
  scene.registry.revive(entity_);
  assign_object(scene.registry, entity_, spec_);
}

void SetTransformCommand::apply(Scene& scene) {
  require_alive(scene, entity_, "move");
  if (!known_from_) from_ = *scene.registry.get<Transform>(entity_);
  scene.registry.emplace(entity_, to_);
}
void SetTransformCommand::undo(Scene& scene) {
  require_alive(scene, entity_, "move");
  scene.registry.emplace(entity_, from_);
}

void SetColorCommand::apply(Scene& scene) {
  require_alive(scene, entity_, "colour");
  from_ = scene.registry.get<Material>(entity_)->color;
  scene.registry.emplace(entity_, Material{to_});
}
void SetColorCommand::undo(Scene& scene) { scene.registry.emplace(entity_, Material{from_}); }

std::set<Entity> selected_entities(const Scene& scene) {
  std::set<Entity> out;
  for (Entity e : scene.objects())
    if (scene.registry.has<Selected>(e)) out.insert(e);
  return out;
}

void SelectCommand::apply(Scene& scene) {
  from_ = selected_entities(scene);
  set_selection(scene, to_);
}
void SelectCommand::undo(Scene& scene) { set_selection(scene, from_); }

}  // namespace airclay
