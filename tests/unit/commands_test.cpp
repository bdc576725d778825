// Every scene change goes through a command, and every command undoes and redoes.
#include <gtest/gtest.h>

#include "core/mesh_io.hpp"
#include "scene/scene_commands.hpp"
#include "scene/systems.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

MeshAssetPtr cube() {
  auto a = std::make_shared<MeshAsset>();
  a->mesh = read_mesh(test::cgal("cube_quad.off"));
  return a;
}

ObjectSpec spec(const std::string& name) { return ObjectSpec{name, cube(), Transform{}, {1, 0, 0}, false}; }

TEST(Commands, AddUndoRedoKeepsTheEntityId) {
  Scene scene;
  CommandStack stack;
  auto add = std::make_unique<AddObjectCommand>(spec("a"));
  auto* raw = add.get();
  stack.execute(std::move(add), scene);
  const Entity e = raw->entity();
  EXPECT_EQ(scene.objects(), std::vector<Entity>{e});
  EXPECT_TRUE(stack.undo(scene));
  EXPECT_TRUE(scene.objects().empty());
  EXPECT_TRUE(stack.redo(scene));
  EXPECT_EQ(scene.objects(), std::vector<Entity>{e});
  EXPECT_EQ(scene.registry.get<Name>(e)->value, "a");
}

TEST(Commands, RemoveRestoresEveryComponentOnUndo) {
  Scene scene;
  CommandStack stack;
  stack.execute(std::make_unique<AddObjectCommand>(spec("a")), scene);
  const Entity e = scene.objects()[0];
  Transform t;
  t.translation = {10, 20, 30};
  stack.execute(std::make_unique<SetTransformCommand>(e, t), scene);
  stack.execute(std::make_unique<SetColorCommand>(e, glm::vec3(0, 1, 0)), scene);
  stack.execute(std::make_unique<SelectCommand>(std::set<Entity>{e}), scene);
  stack.execute(std::make_unique<RemoveObjectCommand>(e), scene);
  EXPECT_TRUE(scene.objects().empty());
  stack.undo(scene);
  ASSERT_EQ(scene.objects(), std::vector<Entity>{e});
  EXPECT_EQ(scene.registry.get<Transform>(e)->translation, glm::dvec3(10, 20, 30));
  EXPECT_EQ(scene.registry.get<Material>(e)->color, glm::vec3(0, 1, 0));
  EXPECT_TRUE(scene.registry.has<Selected>(e));
}

TEST(Commands, UndoAllThenRedoAllReproducesTheScene) {
  Scene scene;
  CommandStack stack;
  stack.execute(std::make_unique<AddObjectCommand>(spec("a")), scene);
  stack.execute(std::make_unique<AddObjectCommand>(spec("b")), scene);
  const auto objects = scene.objects();
  Transform t;
  t.rotation = glm::angleAxis(0.5, glm::dvec3(0, 1, 0));
  stack.execute(std::make_unique<SetTransformCommand>(objects[1], t), scene);
  stack.execute(std::make_unique<SelectCommand>(std::set<Entity>{objects[0]}), scene);
  while (stack.undo(scene)) {
  }
  EXPECT_TRUE(scene.objects().empty());
  while (stack.redo(scene)) {
  }
  EXPECT_EQ(scene.objects(), objects);
  EXPECT_EQ(*scene.registry.get<Transform>(objects[1]), t);
  EXPECT_EQ(selected_entities(scene), std::set<Entity>{objects[0]});
}

TEST(Commands, NewCommandAfterUndoDropsTheRedoBranch) {
  Scene scene;
  CommandStack stack;
  stack.execute(std::make_unique<AddObjectCommand>(spec("a")), scene);
  stack.execute(std::make_unique<AddObjectCommand>(spec("b")), scene);
  stack.undo(scene);
  EXPECT_TRUE(stack.can_redo());
  stack.execute(std::make_unique<AddObjectCommand>(spec("c")), scene);
  EXPECT_FALSE(stack.can_redo());
  EXPECT_EQ(stack.size(), 2u);
  EXPECT_EQ(stack.undo_name(), "add c");
}

TEST(Commands, UndoOnEmptyStackIsRefused) {
  Scene scene;
  CommandStack stack;
  EXPECT_FALSE(stack.undo(scene));
  EXPECT_FALSE(stack.redo(scene));
}

TEST(BoundsSystem, FollowsMeshRevisions) {
  Scene scene;
  CommandStack stack;
  auto s = spec("a");
  stack.execute(std::make_unique<AddObjectCommand>(s), scene);
  const Entity e = scene.objects()[0];
  EXPECT_DOUBLE_EQ(scene.registry.get<LocalBounds>(e)->box.max[0], 1.0);
  for (auto v : s.mesh->mesh.vertices()) s.mesh->mesh.set_point(v, s.mesh->mesh.point(v) * 2.0);
  ++s.mesh->revision;
  update_bounds_system(scene, 0);
  EXPECT_DOUBLE_EQ(scene.registry.get<LocalBounds>(e)->box.max[0], 2.0);
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

TEST(UnsavedChanges, TheStackKnowsWhetherTheSceneDiffersFromWhatWasSaved) {
  Scene scene;
  CommandStack stack;
  EXPECT_FALSE(stack.dirty()) << "as loaded";
  stack.execute(std::make_unique<AddObjectCommand>(spec("a")), scene);
  EXPECT_TRUE(stack.dirty());
  stack.mark_saved();
  EXPECT_FALSE(stack.dirty());
  const Entity e = scene.objects()[0];
  // Selecting, or a hand's flight, changes no content.
  stack.execute(std::make_unique<SelectCommand>(std::set<Entity>{e}), scene);
  stack.execute(std::make_unique<SetCameraCommand>(std::nullopt, CameraState{}), scene);
  EXPECT_FALSE(stack.dirty());
  Transform moved;
  moved.translation = {5, 0, 0};
  stack.execute(std::make_unique<SetTransformCommand>(e, moved), scene);
  EXPECT_TRUE(stack.dirty());
  stack.undo(scene);
  EXPECT_FALSE(stack.dirty()) << "back where it was saved";
  stack.undo(scene);
  stack.undo(scene);
  stack.undo(scene);
  EXPECT_TRUE(stack.dirty()) << "undone past the save: the object is gone";
  stack.redo(scene);
  EXPECT_FALSE(stack.dirty());
  // A new command after undoing past the save drops the saved state with the redo branch.
  stack.undo(scene);
  stack.execute(std::make_unique<AddObjectCommand>(spec("b")), scene);
  stack.undo(scene);
  EXPECT_TRUE(stack.dirty()) << "the saved state cannot come back";
  const std::uint64_t revision = stack.revision();
  stack.redo(scene);
  EXPECT_GT(stack.revision(), revision) << "every execute, undo and redo counts";
  stack.mark_unsaved();
  stack.undo(scene);
  EXPECT_TRUE(stack.dirty());
}

}  // namespace
}  // namespace airclay
