// A scene: the registry of objects, the saved camera and free-form settings. Everything that changes
// a scene in the application goes through a command (commands.hpp) so it can be undone.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/math.hpp"
#include "scene/components.hpp"
#include "scene/registry.hpp"

namespace airclay {

struct CameraState {
  glm::dvec3 eye{0.0, 150.0, 600.0};
  glm::dvec3 target{0.0};
  double fov_deg = 50.0;
  // An orthographic view as wide at the target as the perspective one (numpad 5 switches).
  bool orthographic = false;
  // The unit view direction; looking along -z when eye and target coincide.
  glm::dvec3 forward() const {
    const glm::dvec3 d = target - eye;
    return glm::length(d) < 1e-9 ? glm::dvec3(0, 0, -1) : glm::normalize(d);
  }
};

// What describes one object, for creating it and for snapshots (undo of removal).
struct ObjectSpec {
  std::string name;
  MeshAssetPtr mesh;
  Transform transform;
  glm::vec3 color{0.8f, 0.8f, 0.8f};
  bool selected = false;
};

struct Scene {
  Registry registry;
  std::optional<CameraState> camera;  // none: the viewer frames the scene
  nlohmann::json settings = nlohmann::json::object();

  // Objects in creation order (entity ids increase).
  std::vector<Entity> objects() const;
};

// Creates the components of spec on entity e (which must be alive).
void assign_object(Registry& registry, Entity e, const ObjectSpec& spec);
ObjectSpec snapshot_object(const Registry& registry, Entity e);

// An object's model matrix (the identity without a Transform).
glm::dmat4 model_matrix(const Registry& registry, Entity e);

// Bounds of every object's mesh in world space (its transformed local box corners).
Bounds world_bounds(const Registry& registry, Entity e);
// The centre of an object's local bounding box, in world space (its translation when it has no box).
glm::dvec3 world_center(const Registry& registry, Entity e);
Bounds scene_bounds(const Scene& scene);

}  // namespace airclay
