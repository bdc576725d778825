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
  SetTransformCommand(Entity e, Transform to) : entity_(e), to_(to) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return "move"; }

 private:
  Entity entity_;
  Transform to_, from_;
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

 private:
  std::set<Entity> to_, from_;
};

std::set<Entity> selected_entities(const Scene& scene);

}  // namespace airclay
