// Autosave: what a window wrote before it was killed comes back whole, its changed meshes detached
// from the autosave's files; a folder of a running process is never offered.
#include <gtest/gtest.h>

#include <fstream>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "scene/autosave.hpp"
#include "scene/edit_commands.hpp"
#include "scene/scene_file.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

namespace fs = std::filesystem;

std::size_t mesh_files(const fs::path& folder) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(folder)) n += e.path().filename().string().rfind("mesh-", 0) == 0;
  return n;
}

// The folder as a crash leaves it: the same files under the name of a process that is gone.
fs::path as_left_by_a_crash(const fs::path& slot) {
  const fs::path dead = slot.parent_path() / "999999999-1";
  fs::copy(slot, dead, fs::copy_options::recursive);
  return dead;
}

TEST(Autosave, AKilledSessionsSceneComesBackWithItsChangedMeshes) {
  const fs::path root = test::output_dir("autosave");
  Scene scene = load_scene(test::asset("default_scene.json"));
  const Entity first = scene.objects()[0], second = scene.objects()[1];
  // The first object's mesh edited (as a tool commits it: a new asset), the second moved.
  MeshAssetPtr edited = editable_copy(*scene.registry.get<MeshComponent>(first)->asset);
  edited->mesh.set_point(Mesh::VertexHandle(0), Vec3(-77, 1, 2));
  scene.registry.emplace(first, MeshComponent{edited});
  scene.registry.get<Transform>(second)->translation = {11, 22, 33};

  AutosaveSlot slot(root);
  slot.write(scene, {"/somewhere/work.json", "/somewhere/work.json", ""});
  slot.wait();
  EXPECT_EQ(slot.take_error(), "");
  EXPECT_EQ(mesh_files(slot.folder()), 1u) << "only the changed mesh is written; the others are referenced";
  EXPECT_TRUE(find_recoverable(root).empty()) << "this process is alive: its folder is not offered";
  // Written again unchanged: no mesh is written again.
  slot.write(scene, {"/somewhere/work.json", "/somewhere/work.json", ""});
  slot.wait();
  EXPECT_EQ(mesh_files(slot.folder()), 1u);

  const fs::path crashed = as_left_by_a_crash(slot.folder());
  const std::vector<Recoverable> found = find_recoverable(root, slot.folder());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].folder, crashed);
  EXPECT_EQ(found[0].info.document, "/somewhere/work.json");
  EXPECT_FALSE(found[0].info.saved_at.empty());
  const Scene back = recover_scene(found[0]);
  remove_autosave_folder(crashed);
  ASSERT_EQ(back.objects().size(), scene.objects().size());
  const Entity b0 = back.objects()[0], b1 = back.objects()[1];
  const MeshAssetPtr& recovered = back.registry.get<MeshComponent>(b0)->asset;
  EXPECT_EQ(recovered->mesh.point(Mesh::VertexHandle(0)), Vec3(-77, 1, 2));
  EXPECT_FALSE(recovered->matches_source()) << "detached from the autosave's file, which is gone";
  EXPECT_EQ(back.registry.get<Transform>(b1)->translation, glm::dvec3(11, 22, 33));
  EXPECT_TRUE(back.registry.get<MeshComponent>(b1)->asset->matches_source()) << "an unchanged mesh is the user's file";
  // Saved where the user wants it, the recovered mesh is written there.
  const fs::path saved = test::output_dir("autosave_saved") / "work.json";
  save_scene(back, saved);
  EXPECT_EQ(read_mesh(saved.parent_path() / ("work-" + back.registry.get<Name>(b0)->value + ".off")).point(Mesh::VertexHandle(0)),
            Vec3(-77, 1, 2));

  slot.remove();
  EXPECT_FALSE(fs::exists(slot.folder()));
}

TEST(Autosave, WritesAskedForWhileOneRunsEndWithTheNewestScene) {
  const fs::path root = test::output_dir("autosave_queue");
  Scene scene = load_scene(test::asset("default_scene.json"));
  AutosaveSlot slot(root);
  for (int k = 0; k < 20; ++k) {
    const Entity e = scene.objects()[std::size_t(k) % scene.objects().size()];
    MeshAssetPtr edited = editable_copy(*scene.registry.get<MeshComponent>(e)->asset);
    edited->mesh.set_point(Mesh::VertexHandle(0), Vec3(k, k, k));
    scene.registry.emplace(e, MeshComponent{edited});
    slot.write(scene, {});
    slot.poll();
  }
  slot.wait();
  EXPECT_EQ(slot.take_error(), "");
  EXPECT_EQ(mesh_files(slot.folder()), scene.objects().size()) << "the files of replaced meshes are gone";
  const Scene back = recover_scene({as_left_by_a_crash(slot.folder()), {}});
  for (std::size_t k = 0; k < back.objects().size(); ++k) {
    const auto& a = scene.registry.get<MeshComponent>(scene.objects()[k])->asset->mesh;
    const auto& b = back.registry.get<MeshComponent>(back.objects()[k])->asset->mesh;
    EXPECT_EQ(a.point(Mesh::VertexHandle(0)), b.point(Mesh::VertexHandle(0)));
  }
}

TEST(Autosave, AFolderThatCannotBeWrittenIsReportedNotFatal) {
  const fs::path root = test::output_dir("autosave_blocked") / "file-not-folder";
  { std::ofstream(root) << "x"; }
  AutosaveSlot slot(root);
  slot.write(load_scene(test::asset("default_scene.json")), {});
  slot.wait();
  const std::string error = slot.take_error();
  EXPECT_NE(error.find("autosave"), std::string::npos) << error;
  EXPECT_EQ(slot.take_error(), "") << "said once";
}

}  // namespace
}  // namespace airclay
