// The window's document rules: what Save may write, where Save As proposes to go.
#include <gtest/gtest.h>

#include <fstream>

#include "app/document.hpp"
#include "unit/test_paths.hpp"

namespace airclay::app {
namespace {

namespace fs = std::filesystem;

TEST(Document, NothingShippedIsSavedOver) {
  const fs::path shipped = test::asset("default_scene.json");
  EXPECT_TRUE(is_shipped(shipped));
  EXPECT_NE(why_not_saveable(shipped).find("shipped"), std::string::npos);
  EXPECT_NE(why_not_saveable(test::asset("sessions/../default_scene.json")).find("shipped"), std::string::npos);
  const fs::path dir = test::output_dir("document");
  fs::create_symlink(test::asset(""), dir / "assets-link");
  EXPECT_TRUE(is_shipped(dir / "assets-link" / "default_scene.json")) << "a link into the assets is the assets";
  EXPECT_EQ(why_not_saveable(dir / "mine.json"), "");
  EXPECT_NE(why_not_saveable(dir / "mine.obj").find("not a scene"), std::string::npos);
  EXPECT_NE(why_not_saveable(dir / "missing" / "mine.json").find("does not exist"), std::string::npos);
  EXPECT_NE(why_not_saveable({}), "");
}

TEST(Document, SaveAsProposesBesideWhatWasOpened) {
  const fs::path dir = test::output_dir("document_suggest");
  const Document scene = document_for(dir / "work.json");
  EXPECT_EQ(scene.path, dir / "work.json");
  EXPECT_EQ(scene.name(), "work.json");
  EXPECT_EQ(scene.suggested_path(), dir / "work.json");
  // A mesh opened is a new scene, proposed beside the mesh.
  const Document mesh = document_for(dir / "cube.obj");
  EXPECT_TRUE(mesh.path.empty());
  EXPECT_EQ(mesh.name(), "cube.obj (not saved as a scene)");
  EXPECT_EQ(mesh.suggested_path(), dir / "cube.json");
  // The shipped scene: proposed in the current folder, under its own name.
  const Document shipped = document_for(test::asset("default_scene.json"));
  EXPECT_EQ(shipped.suggested_path(), fs::current_path() / "default_scene.json");
  EXPECT_EQ(Document{}.name(), "untitled");
}

}  // namespace
}  // namespace airclay::app
