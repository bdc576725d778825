// Files in and out at the command line: no verb writes over a file it reads (links resolved), image
// outputs take the format their extension names, glTF goes wherever a mesh or a scene does.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"

namespace airclay {
namespace {

using test::lines;
using test::Result;
using test::run;
using test::slurp;
namespace fs = std::filesystem;

// The file's bytes are what they were: the refusal wrote nothing.
void expect_refused(const Result& r, const fs::path& kept, const std::string& before) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("never writes over what it reads"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(kept), before) << kept;
}

TEST(CliFiles, NoVerbWritesOverItsInput) {
  const auto dir = test::output_dir("cli_no_overwrite");
  fs::copy_file(test::asset("cube.obj"), dir / "cube.obj");
  fs::copy_file(test::asset("ball.obj"), dir / "ball.obj");
  fs::create_symlink(dir / "cube.obj", dir / "link.obj");
  fs::create_hard_link(dir / "cube.obj", dir / "hard.obj");
  const std::string cube = (dir / "cube.obj").string(), ball = (dir / "ball.obj").string();
  const std::string before = slurp(dir / "cube.obj");
  for (const char* same : {"cube.obj", "link.obj", "hard.obj", "./cube.obj"}) {
    const std::string out = (dir / same).string();
    SCOPED_TRACE(out);
    expect_refused(run("subdivide " + cube + " --levels 1 -o " + out), dir / "cube.obj", before);
    expect_refused(run("boolean " + cube + " " + ball + " -o " + out), dir / "cube.obj", before);
    expect_refused(run("boolean " + ball + " " + cube + " --op intersection -o " + out), dir / "cube.obj", before);
    expect_refused(run("deform " + cube + " --fixed sphere:0,0,0,10 --handle sphere:0,40,0,10 --transform translate:0,5,0 -o " + out),
                   dir / "cube.obj", before);
  }
  // --op all writes four files into a folder: one of them named as an input is refused too.
  fs::create_directories(dir / "all");
  fs::copy_file(test::asset("cube.obj"), dir / "all" / "union.obj");
  const std::string in_folder = slurp(dir / "all" / "union.obj");
  expect_refused(run("boolean " + (dir / "all" / "union.obj").string() + " " + ball + " --op all -o " + (dir / "all").string()),
                 dir / "all" / "union.obj", in_folder);
  // A scene's mesh files are inputs too; a replay's snapshot may not be its scene either.
  { std::ofstream(dir / "scene.json") << R"({"objects": [{"name": "cube", "mesh": "cube.obj"}]})"; }
  const std::string scene = slurp(dir / "scene.json");
  const std::string session = test::asset("sessions/grab_move_release.jsonl").string();
  expect_refused(run("replay " + session + " --scene " + (dir / "scene.json").string() + " -o " + (dir / "scene.json").string()),
                 dir / "scene.json", scene);
  expect_refused(run("replay " + session + " --scene " + (dir / "scene.json").string() + " -o " + (dir / "link.obj").string()),
                 dir / "cube.obj", before);
  // A curve network's outputs: not the network, and not one another.
  const fs::path curves = dir / "box.json";
  fs::copy_file(test::asset("sketch/box-round.json"), curves);
  const std::string network = slurp(curves);
  expect_refused(run("surface " + curves.string() + " -o " + curves.string()), curves, network);
  expect_refused(run("surface " + curves.string() + " -o " + (dir / "s.off").string() + " --save-network " + curves.string()),
                 curves, network);
  const Result twice = run("surface " + curves.string() + " -o " + (dir / "s.off").string() + " --base-mesh " +
                           (dir / "s.off").string());
  EXPECT_EQ(twice.status, 2) << twice.err;
  EXPECT_FALSE(fs::exists(dir / "s.off"));
  // A pen recording is a folder: no output may replace a file in it.
  const fs::path rec = dir / "rec";
  ASSERT_EQ(run("pen-rig -o " + rec.string() + " --seconds 0.2").status, 0);
  const std::string frames = slurp(rec / "frames.jsonl");
  expect_refused(run("track " + rec.string() + " -o " + (rec / "frames.jsonl").string()), rec / "frames.jsonl", frames);
  const std::string cameras = slurp(rec / "cameras.json");
  expect_refused(run("pen-tip " + rec.string() + " -o " + (rec / "cameras.json").string()), rec / "cameras.json", cameras);
  // A new file beside the inputs is fine.
  EXPECT_EQ(run("subdivide " + cube + " --levels 1 -o " + (dir / "cube-sub.obj").string()).status, 0);
}

TEST(CliFiles, RenderWritesTheFormatItsExtensionNames) {
  const auto dir = test::output_dir("cli_render_formats");
  const std::string cube = test::asset("cube.obj").string();
  for (const char* name : {"a.png", "b.PNG", "c.jpg", "d.jpeg"}) {
    const Result r = run("render " + cube + " --size 64x48 -o " + (dir / name).string());
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
  }
  auto magic = [&](const char* name) { return slurp(dir / name).substr(0, 4); };
  EXPECT_EQ(magic("a.png"), "\x89PNG");
  EXPECT_EQ(magic("b.PNG"), "\x89PNG");
  EXPECT_EQ(magic("c.jpg").substr(0, 3), "\xFF\xD8\xFF");
  EXPECT_EQ(magic("d.jpeg").substr(0, 3), "\xFF\xD8\xFF");
  for (const char* name : {"e.bmp", "f", "g.obj"}) {
    const Result r = run("render " + cube + " --size 64x48 -o " + (dir / name).string());
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("unknown image format"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / name));
  }
  const Result snapshot = run("replay " + test::asset("sessions/grab_move_release.jsonl").string() + " --scene " + cube +
                              " -o " + (dir / "s.json").string() + " --snapshot " + (dir / "s.tiff").string());
  EXPECT_EQ(snapshot.status, 2) << snapshot.err;
  EXPECT_FALSE(fs::exists(dir / "s.json")) << "refused before the replay ran";
}

TEST(CliFiles, GltfGoesWhereverAMeshOrASceneDoes) {
  const auto dir = test::output_dir("cli_gltf");
  const std::string a = (dir / "a.glb").string(), b = (dir / "b.gltf").string();
  ASSERT_EQ(run("subdivide " + test::asset("cube.obj").string() + " --levels 1 -o " + a).status, 0);
  ASSERT_EQ(run("subdivide " + test::asset("ball.obj").string() + " --levels 1 -o " + b).status, 0);
  const Result info = run("info " + a + " --json");
  ASSERT_EQ(info.status, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_EQ(j["face_degrees"].size(), 1u) << "subdivided quads come back as quads: " << j["face_degrees"];
  const Result boolean = run("boolean " + a + " " + b + " --op union -o " + (dir / "u.glb").string() + " --json");
  ASSERT_EQ(boolean.status, 0) << boolean.err;
  EXPECT_TRUE(nlohmann::json::parse(boolean.out)["results"]["union"]["closed"].get<bool>());
  // A scene written as glTF renders as the scene did.
  const Result replay = run("replay " + test::asset("sessions/grab_move_release.jsonl").string() + " --scene " +
                            test::asset("default_scene.json").string() + " -o " + (dir / "scene.glb").string());
  ASSERT_EQ(replay.status, 0) << replay.err;
  const Result render = run("render " + (dir / "scene.glb").string() + " --size 160x120 -o " + (dir / "scene.png").string() +
                            " --json");
  ASSERT_EQ(render.status, 0) << render.err;
  EXPECT_EQ(nlohmann::json::parse(render.out)["objects"], 4);
  const Result broken = run("info " + test::test_data("blender/scene.obj").string() + "x.glb");
  EXPECT_EQ(broken.status, 1);
  EXPECT_EQ(lines(broken.err), 1u) << broken.err;
}

}  // namespace
}  // namespace airclay
