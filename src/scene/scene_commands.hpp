// The scene's basic commands. Each stores what it needs to undo itself; entity ids survive undo and
// redo (removed entities come back under the same id).
#pragma once

#include <set>

#include "scene/command.hpp"

namespace airclay {

class AddObjectCommand : public Command {
 public:
  explicit AddObjectCommand(ObjectSpec spec) : spec_(std::move(spec)) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return "add " + spec_.name; }
  Entity entity() const { return entity_; }

 private:
  ObjectSpec spec_;
  Entity entity_ = kNoEntity;
};

class RemoveObjectCommand : public Command {
 public:
  explicit RemoveObjectCommand(Entity e) : entity_(e) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return "remove " + spec_.name; }

 private:
  Entity entity_;
  ObjectSpec spec_;
};

class SetTransformCommand : public Command {
 public:
  // Sets the transform; undo restores the one it had when applied.
  SetTransformCommand(Entity e, Transform to) : entity_(e), to_(to) {}
  // For a change already shown live (a hand drag): undo restores `from`, where the change began.
  SetTransformCommand(Entity e, Transform from, Transform to, std::string name)
      : entity_(e), to_(to), from_(from), known_from_(true), name_(std::move(name)) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return name_; }

 private:
  Entity entity_;
  Transform to_, from_;
  bool known_from_ = false;
  std::string name_ = "move";
};

class SetColorCommand : public Command {
 public:
  SetColorCommand(Entity e, glm::vec3 to) : entity_(e), to_(to) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return "colour"; }

 private:
  Entity entity_;
  glm::vec3 to_, from_{0.f};
};

// Replaces the selection with the given set of entities.
class SelectCommand : public Command {
 public:
  explicit SelectCommand(std::set<Entity> to) : to_(std::move(to)) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return "select"; }
  bool changes_document() const override { return false; }

 private:
  std::set<Entity> to_, from_;
};

// Sets the scene's camera (a hand navigation, committed when it ends); undo restores the one before.
class SetCameraCommand : public Command {
 public:
  SetCameraCommand(std::optional<CameraState> from, CameraState to) : from_(from), to_(to) {}
  void apply(Scene& scene) override { scene.camera = to_; }
  void undo(Scene& scene) override { scene.camera = from_; }
  std::string name() const override { return "navigate"; }
  bool changes_document() const override { return false; }

 private:
  std::optional<CameraState> from_;
  CameraState to_;
};

std::set<Entity> selected_entities(const Scene& scene);

}  // namespace airclay
