// Commands of the local tools: a new mesh for an object (a patch transform, a sculpt stroke, a cut),
// a new vertex selection, and a group that applies several commands as one undo step (a split: the
// object's mesh shrinks and the cut part becomes an object of its own).
#pragma once

#include <vector>

#include "scene/command.hpp"

namespace airclay {

// The object shows `to` instead of `from`. Tools edit a private copy live and commit it with this,
// so undo puts back the very mesh the edit began on.
class SetMeshCommand : public Command {
 public:
  SetMeshCommand(Entity e, MeshAssetPtr from, MeshAssetPtr to, std::string name)
      : entity_(e), from_(std::move(from)), to_(std::move(to)), name_(std::move(name)) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return name_; }

 private:
  Entity entity_;
  MeshAssetPtr from_, to_;
  std::string name_;
};

// Replaces an object's vertex selection (empty: none).
class SetVertexSelectionCommand : public Command {
 public:
  SetVertexSelectionCommand(Entity e, VertexSelection to) : entity_(e), to_(std::move(to)) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return to_.empty() ? "clear vertex selection" : "select vertices"; }
  bool changes_document() const override { return false; }  // a tool's state: scene files do not hold it

 private:
  Entity entity_;
  VertexSelection to_;
  SelectedVertices from_;
  bool had_ = false;
};

// Replaces an object's deformation regions (both empty: none).
class SetDeformationRegionsCommand : public Command {
 public:
  SetDeformationRegionsCommand(Entity e, DeformationRegions to) : entity_(e), to_(std::move(to)) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return "set deformation regions"; }
  bool changes_document() const override { return false; }  // a tool's state: scene files do not hold it

 private:
  Entity entity_;
  DeformationRegions to_, from_;
  bool had_ = false;
};

// Several commands as one step: applied in order, undone in reverse.
class CommandGroup : public Command {
 public:
  explicit CommandGroup(std::string name) : name_(std::move(name)) {}
  void add(std::unique_ptr<Command> command) { commands_.push_back(std::move(command)); }
  bool empty() const { return commands_.empty(); }
  void apply(Scene& scene) override;
  bool changes_document() const override {
    for (const auto& c : commands_)
      if (c->changes_document()) return true;
    return false;
  }
  void undo(Scene& scene) override;
  std::string name() const override { return name_; }

 private:
  std::string name_;
  std::vector<std::unique_ptr<Command>> commands_;
};

// The vertices selected on an object's current mesh (none when nothing is, or the indices do not fit).
const VertexSelection* selected_vertices(const Registry& registry, Entity e);

// An object's deformation regions on its current mesh (none when it has none or they do not fit).
const DeformationRegions* deformation_regions(const Registry& registry, Entity e);

// A copy of an object's mesh asset that the caller may edit, marked as made in this session.
MeshAssetPtr editable_copy(const MeshAsset& asset);

}  // namespace airclay
