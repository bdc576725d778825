// The command line is the contract: exit statuses, one-line errors, JSON output.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <sys/wait.h>

#include "cli/cli_support.hpp"
#include "core/mesh_io.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
using test::lines;
using test::Result;
using test::run;
using test::slurp;
namespace {

TEST(Cli, InfoJsonHasTheContractKeys) {
  const Result r = run("info " + test::cgal("elephant-with-holes.off").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"vertices", "faces", "face_degrees", "boundary_loops", "manifold", "closed", "volume", "area",
                          "genus", "bbox"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["vertices"], 2798);
  EXPECT_EQ(j["faces"], 4463);
  EXPECT_EQ(j["closed"], false);
  EXPECT_GT(j["boundary_loops"].get<int>(), 0);
  EXPECT_EQ(j["face_degrees"]["3"], 4463);
}

TEST(Cli, BadInputIsOneLineAndExitStatusOne) {
  const auto dir = test::output_dir("cli_bad");
  std::ofstream(dir / "empty.off");
  { std::ofstream(dir / "nan.off") << "OFF\n3 1 0\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n"; }
  for (const std::string& file : {(dir / "missing.off").string(), (dir / "empty.off").string(), (dir / "nan.off").string()}) {
    const Result r = run("info " + file);
    EXPECT_EQ(r.status, 1) << file;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(Cli, BadUsageIsExitStatusTwo) {
  EXPECT_EQ(run("info").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("render " + test::cgal("cow.off").string() + " -o x.png --size 12by4").status, 2);
  EXPECT_EQ(run("render " + test::cgal("cow.off").string() + " -o x.png --camera eye:1").status, 2);
  EXPECT_EQ(run("--help").status, 0);
}

TEST(Cli, RenderWritesAPngAndReportsJson) {
  const auto dir = test::output_dir("cli_render");
  const auto png = dir / "cow.png";
  const Result r = run("render " + test::cgal("cow.off").string() + " -o " + png.string() + " --size 320x240 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"], 320);
  EXPECT_EQ(j["validation_messages"], 0);
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
}

TEST(Cli, FailedRenderLeavesNoPartialFile) {
  const auto dir = test::output_dir("cli_render_fail");
  const auto png = dir / "out.png";
  const Result r = run("render " + (dir / "missing.off").string() + " -o " + png.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(Cli, HeadlessRunWritesFrames) {
  const auto dir = test::output_dir("cli_headless");
  const Result r = run("run --headless --frames 3 --size 320x240 --out " + dir.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["frames"].size(), 3u);
  for (const auto& f : j["frames"]) EXPECT_TRUE(std::filesystem::exists(f.get<std::string>()));
}

TEST(Cli, RunWithoutDisplayFallsBackToHeadlessAndSaysWhere) {
  const auto dir = test::output_dir("cli_nodisplay");
  const Result r = run("run --frames 1 --size 320x240 --out " + dir.string(), "env -u DISPLAY -u WAYLAND_DISPLAY ");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find(std::filesystem::absolute(dir).string()), std::string::npos) << "says where: " << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "frame-0000.png"));
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

TEST(CliView, SceneSettingsThenCommandLineChooseTheView) {
  const auto dir = test::output_dir("cli_view");
  {
    std::ofstream(dir / "scene.json") << "{\"objects\": [{\"mesh\": \"" << test::asset("cube.obj").string()
                                      << "\"}], \"settings\": {\"view\": {\"stereo\": {\"mode\": \"interlaced\"}}}}";
  }
  const std::string base = "render " + (dir / "scene.json").string() + " -o " + (dir / "out.png").string() +
                           " --size 320x240 --json";
  Result r = run(base);
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["view"]["stereo"]["mode"], "interlaced") << "from the scene";
  EXPECT_TRUE(j.contains("stereo"));
  r = run(base + " --stereo anaglyph-dubois --layout single --two-pass --eye-separation 12 --no-parallax-budget");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["view"]["stereo"]["mode"], "anaglyph-dubois") << "the command line wins";
  EXPECT_EQ(j["stereo"]["multiview"], false);
  EXPECT_DOUBLE_EQ(j["stereo"]["eye_separation_mm"].get<double>(), 12.0);
}

TEST(CliView, BadViewOptionsAreUsageOrInputErrors) {
  const auto dir = test::output_dir("cli_view_bad");
  const std::string mesh = test::asset("cube.obj").string(), out = (dir / "x.png").string();
  Result r = run("render " + mesh + " -o " + out + " --stereo sideways");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("anaglyph-red-blue"), std::string::npos) << "lists the modes: " << r.err;
  EXPECT_EQ(run("render " + mesh + " -o " + out + " --layout quad").status, 2);
  { std::ofstream(dir / "bad.json") << "{\"objects\": [], \"settings\": {\"view\": {\"stereo\": {\"convergence_mm\": -5}}}}"; }
  r = run("render " + (dir / "bad.json").string() + " -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("convergence_mm"), std::string::npos) << r.err;
  r = run("render " + mesh + " -o " + out + " --hands " + (dir / "none.jsonl").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST(CliView, RecordedHandTouchesTheCubeAtTheEndOfTheReach) {
  const auto dir = test::output_dir("cli_hands");
  const std::string base = "render " + test::asset("default_scene.json").string() + " -o " + (dir / "c.png").string() +
                           " --size 480x360 --layout ortho-cues --hands " + test::asset("hands/reach_cube.jsonl").string() +
                           " --json --at ";
  Result r = run(base + "0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["hands"]["touched"].empty());
  r = run(base + "3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["hands"]["touched"], nlohmann::json::array({"cube"}));
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

TEST(CliReplay, WritesTheResultingSceneAndReportsTheEvents) {
  const auto dir = test::output_dir("cli_replay");
  const Result r = run("replay " + test::asset("sessions/grab_move_release.jsonl").string() + " --scene " +
                       test::asset("default_scene.json").string() + " -o " + (dir / "after.json").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["events"].size(), 2u);
  EXPECT_EQ(j["events"][0]["kind"], "capture");
  EXPECT_EQ(j["events"][0]["object"], "cube");
  std::ifstream in(dir / "after.json");
  const auto scene = nlohmann::json::parse(in);
  EXPECT_EQ(scene["objects"][0]["name"], "cube");
  EXPECT_NEAR(scene["objects"][0]["translation"][0].get<double>(), -70.0, 1e-6);
  EXPECT_NEAR(scene["objects"][0]["translation"][1].get<double>(), 20.0, 1e-6);
}

TEST(CliReplay, BadSessionsAreOneLineErrorsAndWriteNothing) {
  const auto dir = test::output_dir("cli_replay_bad");
  { std::ofstream(dir / "nan.jsonl") << "{\"t\": 0, \"hands\": [{\"palm\": {\"position\": [0, NaN, 0]}}]}\n"; }
  { std::ofstream(dir / "back.jsonl") << "{\"t\": 1}\n{\"t\": 0.5}\n"; }
  std::string truncated;
  {
    std::ifstream in(test::asset("sessions/grab_move_release.jsonl"));
    truncated.assign(std::istreambuf_iterator<char>(in), {});
    truncated.resize(truncated.size() / 2);
  }
  { std::ofstream(dir / "truncated.jsonl") << truncated; }
  for (const char* name : {"nan.jsonl", "back.jsonl", "truncated.jsonl"}) {
    const Result r = run("replay " + (dir / name).string() + " --scene " + test::asset("default_scene.json").string() +
                         " -o " + (dir / "out.json").string());
    EXPECT_EQ(r.status, 1) << name << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.json")) << name;
  }
}

// A local tool through the CLI: the sculpted ball is written beside the scene and reads back.
TEST(CliReplay, SculptSessionWritesTheEditedMeshBesideTheScene) {
  const auto dir = test::output_dir("cli_replay_sculpt");
  const Result r = run("replay " + test::asset("sessions/sculpt.jsonl").string() + " --scene " +
                       test::asset("local_scene.json").string() + " -o " + (dir / "after.json").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["tool"], "sculpt");
  EXPECT_EQ(j["commands"], 1);
  std::ifstream in(dir / "after.json");
  const auto scene = nlohmann::json::parse(in);
  const std::string ball = scene["objects"][0]["mesh"];
  EXPECT_NE(ball, "ball.obj") << "the edited mesh is a new file";
  const Result info = run("info " + (dir / ball).string() + " --json");
  ASSERT_EQ(info.status, 0) << info.err;
  const auto stats = nlohmann::json::parse(info.out);
  EXPECT_EQ(stats["faces"], 1536);
  EXPECT_TRUE(stats["closed"].get<bool>());
  EXPECT_LT(stats["volume"].get<double>(), 521115.0) << "the dent took volume away";
}

// Absurd values in a frame of an otherwise valid recording: warned about once, the hand counts as
// lost for that frame, the replay finishes.
TEST(CliReplay, AbsurdValuesInAFrameAreReportedAndSkipped) {
  const auto dir = test::output_dir("cli_replay_absurd");
  std::ifstream in(test::asset("sessions/grab_move_release.jsonl"));
  std::ofstream out(dir / "absurd.jsonl");
  std::string line;
  for (int n = 0; std::getline(in, line); ++n) {
    if (n == 70) {  // mid-move: one frame with the palm a thousand kilometres away
      auto j = nlohmann::json::parse(line);
      j["hands"][0]["palm"]["position"][0] = 1e9;
      line = j.dump();
    }
    out << line << '\n';
  }
  out.close();
  const Result r = run("replay " + (dir / "absurd.jsonl").string() + " --scene " +
                       test::asset("default_scene.json").string() + " -o " + (dir / "after.json").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("out-of-range"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["events"].size(), 2u);
  EXPECT_EQ(j["events"][1]["kind"], "lost");
  EXPECT_TRUE(std::filesystem::exists(dir / "after.json"));
}

// The Boolean verb: all four results into a folder in the input's format, JSON per result.
void write_cube(const std::filesystem::path& path, double x, double y, double z, double size = 1) {
  std::ofstream out(path);
  out << "OFF\n8 6 0\n";
  for (int i = 0; i < 8; ++i)
    out << x + size * (i >> 2 & 1) << ' ' << y + size * (i >> 1 & 1) << ' ' << z + size * (i & 1) << '\n';
  out << "4 0 1 3 2\n4 4 6 7 5\n4 0 4 5 1\n4 2 3 7 6\n4 0 2 6 4\n4 1 5 7 3\n";
}

TEST(CliBoolean, AllFourResultsWithTheirMeasures) {
  const auto dir = test::output_dir("cli_boolean");
  write_cube(dir / "a.off", 0, 0, 0);
  write_cube(dir / "b.off", 0.5, 0.5, 0.5);
  const Result r = run("boolean " + (dir / "a.off").string() + " " + (dir / "b.off").string() + " --op all -o " +
                       (dir / "out").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["results"]["union"]["vertices"], 20);
  EXPECT_EQ(j["results"]["union"]["faces"], 12);
  EXPECT_NEAR(j["results"]["intersection"]["volume"].get<double>(), 0.125, 1e-12);
  for (const char* name : {"union", "intersection", "a-minus-b", "b-minus-a"}) {
    EXPECT_TRUE(j["results"][name]["closed"].get<bool>()) << name;
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / (std::string(name) + ".off"))) << name;
  }
  const Result info = run("info " + (dir / "out" / "a-minus-b.off").string() + " --json");
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NEAR(nlohmann::json::parse(info.out)["volume"].get<double>(), 0.875, 1e-12);
}

TEST(CliBoolean, TouchingMeshesAndBadUsageAreOneLineErrors) {
  const auto dir = test::output_dir("cli_boolean_bad");
  write_cube(dir / "a.off", 0, 0, 0);
  write_cube(dir / "b.off", 1, 1, 0);  // sharing only an edge
  const Result touching =
      run("boolean " + (dir / "a.off").string() + " " + (dir / "b.off").string() + " -o " + (dir / "u.off").string());
  EXPECT_EQ(touching.status, 1);
  EXPECT_EQ(lines(touching.err), 1u) << touching.err;
  EXPECT_NE(touching.err.find("touch"), std::string::npos) << touching.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "u.off"));
  const Result op = run("boolean " + (dir / "a.off").string() + " " + (dir / "b.off").string() + " --op xor -o " +
                        (dir / "u.off").string());
  EXPECT_EQ(op.status, 2);
  EXPECT_NE(op.err.find("--op"), std::string::npos) << op.err;
  { std::ofstream(dir / "nan.off") << "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"; }
  const Result nan = run("boolean " + (dir / "nan.off").string() + " " + (dir / "b.off").string() + " -o " +
                         (dir / "u.off").string());
  EXPECT_EQ(nan.status, 1) << nan.err;
  EXPECT_EQ(lines(nan.err), 1u) << nan.err;
}

TEST(CliBoolean, AllWritesWhatCanBeMadeAndNamesWhatCannot) {
  // Sharing only an edge: the union would not be a manifold (CGAL refuses it too); the other three are
  // written, the union is named in one line and in the JSON, and the exit status says not all were made.
  const auto dir = test::output_dir("cli_boolean_partial");
  write_cube(dir / "a.off", 0, 0, 0);
  write_cube(dir / "b.off", 1, 1, 0);
  const Result r = run("boolean " + (dir / "a.off").string() + " " + (dir / "b.off").string() + " --op all -o " +
                       (dir / "out").string() + " --json");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("union"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NE(j["results"]["union"]["error"].get<std::string>().find("manifold"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "union.off"));
  EXPECT_NEAR(j["results"]["a-minus-b"]["volume"].get<double>(), 1.0, 1e-12);
  for (const char* name : {"intersection", "a-minus-b", "b-minus-a"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / (std::string(name) + ".off"))) << name;
}

TEST(CliBoolean, ConcaveFacesInACoplanarContact) {
  // CGAL's corner_poly.off (an L-prism, z from -1 to 1) and a copy standing on it, moved half a unit
  // across: the two L faces in the plane z = 1 overlap. The inputs' concave faces are not read as
  // crossing themselves (a fan of an L face leaves it), and all four results are made.
  const auto dir = test::output_dir("cli_boolean_concave");
  const std::string a = test::cgal("corner_poly.off").string();
  {
    std::ifstream in(a);
    std::ofstream out(dir / "moved.off");
    std::string header;
    int vertices = 0, faces = 0, edges = 0;
    in >> header >> vertices >> faces >> edges;
    out << "OFF\n" << vertices << ' ' << faces << " 0\n";
    for (int v = 0; v < vertices; ++v) {
      double x, y, z;
      in >> x >> y >> z;
      out << x + 0.5 << ' ' << y + 0.5 << ' ' << z + 2 << '\n';
    }
    for (std::string line; std::getline(in, line);) out << line << '\n';
  }
  const Result r = run("boolean " + a + " " + (dir / "moved.off").string() + " --op all -o " + (dir / "out").string() +
                       " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["results"]["union"]["volume"].get<double>(), 12.0, 1e-12);
  EXPECT_NEAR(j["results"]["intersection"]["volume"].get<double>(), 0.0, 1e-12);
  for (const char* name : {"union", "a-minus-b", "b-minus-a"}) {
    EXPECT_TRUE(j["results"][name]["closed"].get<bool>()) << name;
    EXPECT_EQ(j["results"][name]["face_degrees"].count("3"), 0u) << name << ": no triangle left of the cut";
  }
}

TEST(CliBoolean, ModelsTurnedByARotationMatrixMeetAsBuilt) {
  // CGAL's corner_poly.off against a copy turned a quarter turn by a rotation matrix and moved, as
  // another tool writes it: -0.99999999999999989 where it meant -1, 1.5000000000000002 for 1.5. Their
  // side faces meet a rounding off coplanar. Until 2026-12-17 the union and B \ A were refused ("crosses
  // the other mesh where the two touch in a plane"); now the Boolean is tried again with coordinates a
  // rounding apart made one, and all four are made with the volumes of the blocks as built.
  const auto dir = test::output_dir("cli_boolean_turned");
  {
    std::ofstream(dir / "turned.off") << "OFF\n12 8 0\n"
                                         "-0.5 -0.99999999999999989 1\n-0.49999999999999978 1 1\n1.5000000000000002 1 1\n"
                                         "-0.5 -0.99999999999999989 -1\n-0.49999999999999978 1 -1\n1.5000000000000002 1 -1\n"
                                         "0.50000000000000011 0 1\n0.50000000000000011 0 -1\n0.5 -0.99999999999999989 1\n"
                                         "0.5 -0.99999999999999989 -1\n1.5 0 1\n1.5 0 -1\n"
                                         "4 3 0 1 4\n6 8 6 10 2 1 0\n4 9 8 0 3\n6 9 3 4 5 11 7\n4 5 4 1 2\n4 9 7 6 8\n"
                                         "4 11 5 2 10\n4 11 10 6 7\n";
  }
  const Result r = run("boolean " + test::cgal("corner_poly.off").string() + " " + (dir / "turned.off").string() +
                       " --op all -o " + (dir / "out").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const std::pair<const char*, double> volumes[] = {{"union", 11.0}, {"intersection", 1.0}, {"a-minus-b", 5.0}, {"b-minus-a", 5.0}};
  for (const auto& [name, volume] : volumes) {
    EXPECT_NEAR(j["results"][name]["volume"].get<double>(), volume, 1e-12) << name;
    EXPECT_TRUE(j["results"][name]["closed"].get<bool>()) << name;
  }
}

TEST(CliBoolean, AnInputThatCrossesItselfIsRefusedUnlessAllowed) {
  const auto dir = test::output_dir("cli_boolean_self");
  {  // two overlapping cubes in one file
    std::ofstream out(dir / "twice.off");
    out << "OFF\n16 12 0\n";
    for (double o : {0.0, 0.5})
      for (int i = 0; i < 8; ++i) out << o + (i >> 2 & 1) << ' ' << o + (i >> 1 & 1) << ' ' << o + (i & 1) << '\n';
    for (int o : {0, 8})
      for (const char* q : {"0 1 3 2", "4 6 7 5", "0 4 5 1", "2 3 7 6", "0 2 6 4", "1 5 7 3"}) {
        std::istringstream in(q);
        out << 4;
        for (int k; in >> k;) out << ' ' << k + o;
        out << '\n';
      }
  }
  write_cube(dir / "b.off", 2, 0, 0);
  const Result refused = run("boolean " + (dir / "twice.off").string() + " " + (dir / "b.off").string() + " -o " +
                             (dir / "u.off").string());
  EXPECT_EQ(refused.status, 1);
  EXPECT_EQ(lines(refused.err), 1u) << refused.err;
  EXPECT_NE(refused.err.find("crosses itself"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "u.off"));
  const Result allowed = run("boolean " + (dir / "twice.off").string() + " " + (dir / "b.off").string() + " -o " +
                             (dir / "u.off").string() + " --allow-self-intersections");
  EXPECT_EQ(allowed.status, 0) << allowed.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "u.off")) << "B lies apart: the union is both, crossing carried along";
}

// CGAL's tetrahedron.off is closed but its faces look inwards (volume -1/6): refused by name, as A or
// as B, with nothing written.
TEST(CliBoolean, AnInputTurnedInsideOutIsRefusedByName) {
  const auto dir = test::output_dir("cli_boolean_inside_out");
  write_cube(dir / "cube.off", 0.2, 0.2, 0.2);
  const std::string tetrahedron = test::cgal("tetrahedron.off").string(), cube = (dir / "cube.off").string();
  for (const std::string& args : {tetrahedron + " " + cube, cube + " " + tetrahedron}) {
    const Result refused = run("boolean " + args + " --op all -o " + (dir / "out").string());
    EXPECT_EQ(refused.status, 1);
    EXPECT_EQ(lines(refused.err), 1u) << refused.err;
    EXPECT_NE(refused.err.find("tetrahedron.off is closed but turned inside out"), std::string::npos) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
}

// The deform verb on the survey's twisted bar, in its own file forms, and its refusals.
TEST(CliDeform, TheSurveysBarWithItsSelectionAndTransformFiles) {
  const auto dir = test::output_dir("cli_deform");
  const std::string survey = test::shared("deformation-survey").string();
  const Result r = run("deform " + survey + "/bar.off --fixed sel:" + survey + "/bar.sel:0 --handle sel:" + survey +
                       "/bar.sel:2 --transform def:" + survey + "/bar.def --energy bending --steps 2 -o " +
                       (dir / "bar.off").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["detail"].get<bool>()) << "detail-preserving by default";
  EXPECT_GT(j["mean_strain"].get<double>(), 0.0) << "the quality measures are reported";
  EXPECT_GT(j["arap_energy"].get<double>(), 0.0);
  EXPECT_GT(j["iterations"].get<int>(), 2);
  EXPECT_EQ(j["fixed"], 382);
  EXPECT_EQ(j["handle"], 580);
  EXPECT_EQ(j["fixed_residual"].get<double>(), 0.0);
  EXPECT_LT(j["handle_residual"].get<double>(), 1e-9);
  EXPECT_TRUE(std::filesystem::exists(dir / "bar.off"));
  const Result planes = run("deform " + survey + "/cylinder.off --fixed plane:0,0,-1,-1 --handle plane:0,0,1,11 "
                            "--transform translate:0,3,0 --energy membrane -o " + (dir / "cyl.off").string());
  EXPECT_EQ(planes.status, 0) << planes.err;
  const std::string base = "deform " + survey + "/bar.off --fixed sel:" + survey + "/bar.sel:0 --handle sel:" + survey +
                           "/bar.sel:2 -o " + (dir / "x.off").string();
  const Result total = run("deform " + survey + "/bar.off --fixed sel:" + survey + "/bar.sel:0 --handle sel:" + survey +
                           "/bar.sel:2 -o " + (dir / "total.off").string() + " --transform def:" + survey + "/bar.def --json");
  ASSERT_EQ(total.status, 0) << total.err;
  EXPECT_EQ(nlohmann::json::parse(total.out)["energy"], "total") << "the total-curvature energy by default";
  const Result energy = run(base + " --transform def:" + survey + "/bar.def --energy elastic");
  EXPECT_EQ(energy.status, 2);
  const Result bad = run(base + " --transform twist:3");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(lines(bad.err), 1u) << bad.err;
  const Result overlap = run("deform " + survey + "/bar.off --fixed sel:" + survey + "/bar.sel:2 --handle sel:" +
                             survey + "/bar.sel:2 --transform translate:1,0,0 -o " + (dir / "x.off").string());
  EXPECT_EQ(overlap.status, 1);
  EXPECT_NE(overlap.err.find("share"), std::string::npos) << overlap.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.off"));
}

// CGAL's elephant (2 775 vertices, 1 high): the lowest tenth fixed, the highest tenth lifted by a
// fifth of its height. The default keeps its volume as CGAL's ARAP does (x1.065 there; the thesis's
// rotations and scales gave x1.49), converges and says so; bad motions and weights are refused in one
// line and nothing is written; a vertex on no face stays where it is.
TEST(CliDeform, ALiftKeepsTheElephantsVolumeAndBadInputIsRefused) {
  const auto dir = test::output_dir("cli_deform_elephant");
  const std::string elephant = "deform " + test::cgal("elephant.off").string() + " --fixed plane:0,-1,0,0.4 --handle plane:0,1,0,0.4";
  const Result lift = run(elephant + " --transform translate:0,0.2,0 -o " + (dir / "lift.off").string() + " --json");
  ASSERT_EQ(lift.status, 0) << lift.err;
  const auto j = nlohmann::json::parse(lift.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_LT(j["last_change"].get<double>(), j["tolerance"].get<double>());
  EXPECT_LT(j["iterations"].get<int>(), 150);
  const double ratio = j["volume_after"].get<double>() / j["volume_before"].get<double>();
  EXPECT_NEAR(j["volume_ratio"].get<double>(), ratio, 1e-9);
  EXPECT_EQ(j["flipped_faces"].get<int>(), 0);
  EXPECT_GT(ratio, 0.97);
  EXPECT_LT(ratio, 1.10);
  EXPECT_FALSE(j["crosses_itself"].get<bool>());
  // Stopped short of converging: refused unless asked for.
  const Result short_run = run(elephant + " --transform translate:0,0.2,0 --max-iterations 3 -o " + (dir / "short.off").string());
  EXPECT_EQ(short_run.status, 1);
  EXPECT_EQ(lines(short_run.err), 1u) << short_run.err;
  EXPECT_NE(short_run.err.find("did not converge"), std::string::npos) << short_run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "short.off"));
  EXPECT_EQ(run(elephant + " --transform translate:0,0.2,0 --max-iterations 3 --allow-defects -o " + (dir / "short.off").string()).status, 0);
  for (const std::string& bad : {std::string(" --transform translate:0,1e155,0"), std::string(" --transform translate:0,0.2,0 --soft nan"),
                                 std::string(" --transform translate:0,0.2,0 --tolerance -1")}) {
    const Result r = run(elephant + bad + " -o " + (dir / "bad.off").string());
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_EQ(lines(r.err), 1u) << bad << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.off")) << bad;
  }
  // A mesh with a vertex on no face: the vertex stays, the rest deforms.
  {
    std::ofstream(dir / "lonely.off") << "OFF\n9 4 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n0 2 0\n1 2 0\n7 7 7\n"
                                         "4 0 1 4 3\n4 1 2 5 4\n3 3 4 7\n3 3 7 6\n";
  }
  const Result lonely = run("deform " + (dir / "lonely.off").string() + " --fixed plane:0,-1,0,-0.5 --handle plane:0,1,0,1.5 "
                            "--transform translate:0,0,0.5 -o " + (dir / "lonely_out.off").string());
  ASSERT_EQ(lonely.status, 0) << lonely.err;
  std::ifstream in(dir / "lonely_out.off");
  std::string line, last_vertex;
  for (int k = 0; k < 11 && std::getline(in, line); ++k) last_vertex = line;
  EXPECT_EQ(last_vertex.substr(0, 5), "7 7 7") << last_vertex;
}

// Several handles, each with its own motion: the survey's cylinder (radius 1, 12 long) held at its
// foot, its top moved 2 sideways and a patch of its side 1 the same way; both land exactly. A handle
// without its transform, or two handles sharing vertices, are refused in one line.
TEST(CliDeform, SeveralHandlesEachWithItsOwnMotion) {
  const auto dir = test::output_dir("cli_deform_handles");
  const std::string cylinder = "deform " + test::shared("deformation-survey/cylinder.off").string() + " --fixed plane:0,0,-1,-1";
  const std::string top = " --handle plane:0,0,1,11 --transform translate:2,0,0";
  const Result two = run(cylinder + top + " --handle sphere:1,0,6,0.6 --transform translate:1,0,0 -o " + (dir / "two.off").string() + " --json");
  ASSERT_EQ(two.status, 0) << two.err;
  const auto j = nlohmann::json::parse(two.out);
  EXPECT_EQ(j["handles"].get<int>(), 2);
  EXPECT_LT(j["handle_residual"].get<double>(), 1e-9);
  EXPECT_EQ(j["fixed_residual"].get<double>(), 0.0);
  EXPECT_TRUE(j["converged"].get<bool>());
  const Mesh out = read_mesh(dir / "two.off");
  const Mesh rest = read_mesh(test::shared("deformation-survey/cylinder.off"));
  double side = 0, top_shift = 0;
  for (auto v : rest.vertices()) {
    const Vec3 p = rest.point(v), q = out.point(v);
    if (p[2] > 11) top_shift = std::max(top_shift, std::abs(q[0] - p[0] - 2));
    if ((p - Vec3(1, 0, 6)).norm() < 0.6) side = std::max(side, std::abs(q[0] - p[0] - 1));
  }
  EXPECT_LT(top_shift, 1e-9);
  EXPECT_LT(side, 1e-9);
  for (const std::string& bad : {top + " --handle sphere:1,0,6,0.6", top + " --handle plane:0,0,1,10 --transform translate:1,0,0"}) {
    const Result r = run(cylinder + bad + " -o " + (dir / "bad.off").string());
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(lines(r.err), 1u) << bad << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.off"));
  }
}

TEST(CliDeform, SolverFixedTransformAndTurnsBeyondHalfATurn) {
  const auto dir = test::output_dir("cli_deform_more");
  const std::string survey = test::shared("deformation-survey").string();
  const std::string bar = "deform " + survey + "/bar.off --fixed sel:" + survey + "/bar.sel:0 --handle sel:" + survey + "/bar.sel:2";
  // Conjugate gradients to a relative residual of 1e-10, reported. The linear solve of the survey's
  // 135-degree twist crosses itself: refused, unless asked for.
  const std::string linear_cg = bar + " --transform def:" + survey + "/bar.def --energy bending --constraints linear --solver cg -o " +
                                (dir / "cg.off").string() + " --json";
  const Result refused = run(linear_cg);
  EXPECT_EQ(refused.status, 1);
  EXPECT_EQ(lines(refused.err), 1u) << refused.err;
  EXPECT_NE(refused.err.find("crosses itself"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "cg.off"));
  const Result cg = run(linear_cg + " --allow-defects");
  ASSERT_EQ(cg.status, 0) << cg.err;
  EXPECT_TRUE(nlohmann::json::parse(cg.out)["crosses_itself"].get<bool>());
  const auto j = nlohmann::json::parse(cg.out);
  EXPECT_EQ(j["solver"], "cg");
  EXPECT_GT(j["cg_iterations"].get<int>(), 0);
  EXPECT_LE(j["cg_residual"].get<double>(), 1e-10);
  EXPECT_GT(j["detail_residual"].get<double>(), 0.0);
  EXPECT_GT(j["rest_total_curvature"].get<double>(), 0.0);
  // F moved too: both regions land on their targets.
  const Result both = run(bar + " --transform translate:0,0,5 --fixed-transform translate:0,0,5 -o " + (dir / "both.off").string() +
                          " --json");
  ASSERT_EQ(both.status, 0) << both.err;
  const auto k = nlohmann::json::parse(both.out);
  EXPECT_LT(k["fixed_residual"].get<double>(), 1e-9);
  EXPECT_LT(k["handle_residual"].get<double>(), 1e-9);
  EXPECT_LT(k["max_strain"].get<double>(), 1e-3) << "a translation of both regions moves the bar rigidly";
  // 300 degrees in 5 steps: the handle ends where the turn puts it, and the bar is not torn.
  const Result twist = run(bar + " --transform rotate:0,0,1,300 --steps 5 -o " + (dir / "twist.off").string() + " --json");
  ASSERT_EQ(twist.status, 0) << twist.err;
  const auto t = nlohmann::json::parse(twist.out);
  EXPECT_LT(t["handle_residual"].get<double>(), 1e-9);
  EXPECT_LT(t["max_strain"].get<double>(), 0.5);
  const Result solver = run(bar + " --transform translate:1,0,0 --solver lu -o " + (dir / "x.off").string());
  EXPECT_EQ(solver.status, 2);
  EXPECT_EQ(lines(solver.err), 1u) << solver.err;
  const Result fixed = run(bar + " --transform translate:1,0,0 --fixed-transform rotate:0,0,0,10 -o " + (dir / "x.off").string());
  EXPECT_EQ(fixed.status, 2);
  EXPECT_NE(fixed.err.find("--fixed-transform"), std::string::npos) << fixed.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.off"));
}

TEST(CliTrack, TheSyntheticRigsRecordingGivesThePensSamples) {
  const auto dir = test::output_dir("cli_track");
  const std::string square = (dir / "square").string();
  const Result rig = run("pen-rig -o " + square + " --path square --depth 400 --seconds 2 --json");
  ASSERT_EQ(rig.status, 0) << rig.err;
  EXPECT_EQ(nlohmann::json::parse(rig.out)["frames"], 60);
  EXPECT_TRUE(std::filesystem::exists(dir / "square" / "cameras.json"));
  const Result track = run("track " + square + " -o " + (dir / "square.jsonl").string() + " --json");
  ASSERT_EQ(track.status, 0) << track.err;
  const auto j = nlohmann::json::parse(track.out);
  EXPECT_EQ(j["tracked"], 60);
  EXPECT_LT(j["rms_error_camera_mm"].get<double>(), 0.5) << "the cameras' tip against the rig's truth";
  std::ifstream samples(dir / "square.jsonl");
  std::string line;
  std::size_t n = 0, oriented = 0;
  while (std::getline(samples, line)) {
    const auto s = nlohmann::json::parse(line);
    EXPECT_EQ(s["quality"], "tracked");
    EXPECT_EQ(s["tip"].size(), 3u);
    // The fused orientation and the sensor unit's, once the orientation filter has started.
    if (s["orientation"].is_array() && s["orientation"].size() == 4 && s["sensor_orientation"].is_array() &&
        s["sensor_orientation"].size() == 4)
      ++oriented;
    ++n;
  }
  EXPECT_EQ(n, 60u);
  EXPECT_GT(oriented, 50u);

  // At the sensor unit's rate: three more samples between each two frames, measured against the truth
  // at their times too (this square is twice the report's speed, and the first half second's
  // orientation filter is settling: 0.63 mm RMS over all, 0.30 between frames after 0.5 s; the last
  // frame held would be millimetres behind).
  const Result rate = run("track " + square + " -o " + (dir / "rate.jsonl").string() + " --sensor-rate --json");
  ASSERT_EQ(rate.status, 0) << rate.err;
  const auto r = nlohmann::json::parse(rate.out);
  EXPECT_GE(r["between_frames"].get<int>(), 3 * 59 - 3);
  EXPECT_LT(r["rms_error_filtered_mm"].get<double>(), 1.0);
  EXPECT_EQ(r["rejected_camera_tips"], 0);

  // A lost frame file: warned about once, its sample predicted from the filter; the rest tracked.
  std::filesystem::remove(dir / "square" / "frames" / "000030_left.png");
  const Result gap = run("track " + square + " -o " + (dir / "gap.jsonl").string() + " --json");
  ASSERT_EQ(gap.status, 0) << gap.err;
  EXPECT_EQ(nlohmann::json::parse(gap.out)["unreadable"], 1);
  EXPECT_EQ(nlohmann::json::parse(gap.out)["predicted"], 1);
  EXPECT_EQ(lines(gap.err), 1u) << gap.err;
  // All LEDs hidden: nothing tracked, a failed run: one line, exit 1, nothing written (no RMS of 0).
  const Result hidden = run("pen-rig -o " + (dir / "hidden").string() + " --occlude 1,2,3,4 --seconds 0.2");
  ASSERT_EQ(hidden.status, 0) << hidden.err;
  const Result none = run("track " + (dir / "hidden").string() + " -o " + (dir / "hidden.jsonl").string() + " --json");
  EXPECT_EQ(none.status, 1);
  EXPECT_EQ(lines(none.err), 1u) << none.err;
  EXPECT_NE(none.err.find("not found in any"), std::string::npos) << none.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "hidden.jsonl"));

  // Bad input: one line naming the file, no output.
  std::ofstream(dir / "square" / "frames.jsonl", std::ios::app) << "{\"t\": 0.5, \"left\": \"a.png\"}\n";
  const Result bad = run("track " + square + " -o " + (dir / "bad.jsonl").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_EQ(lines(bad.err), 1u) << bad.err;
  EXPECT_NE(bad.err.find("frames.jsonl:61"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.jsonl"));
  EXPECT_EQ(run("track " + (dir / "nowhere").string() + " -o " + (dir / "x.jsonl").string()).status, 1);
  EXPECT_EQ(run("pen-rig -o " + (dir / "x").string() + " --occlude 5").status, 2);
  EXPECT_EQ(run("pen-rig -o " + (dir / "x").string() + " --path circle").status, 2);
}

TEST(CliTrack, BadCameraFilesAndFramePathsAreRefusedInOneLine) {
  // Each fault of a recording's cameras.json or frames.jsonl: exit 1, one line naming the file and the
  // fault, nothing written (before: OpenCV assertions, or a run that tracked nothing and said nothing).
  const auto dir = test::output_dir("cli_track_bad_cameras");
  const std::string rec = (dir / "rec").string();
  ASSERT_EQ(run("pen-rig -o " + rec + " --seconds 0.2").status, 0);
  std::ifstream in(dir / "rec" / "cameras.json");
  const nlohmann::json good = nlohmann::json::parse(in);
  EXPECT_EQ(good["version"], 2);
  auto refused = [&](const std::string& what, const std::function<void(nlohmann::json&)>& spoil, const std::string& says) {
    nlohmann::json j = good;
    spoil(j);
    std::ofstream(dir / "rec" / "cameras.json") << j.dump();
    const Result r = run("track " + rec + " -o " + (dir / "out.jsonl").string());
    EXPECT_EQ(r.status, 1) << what;
    EXPECT_EQ(lines(r.err), 1u) << what << ": " << r.err;
    EXPECT_NE(r.err.find("cameras.json"), std::string::npos) << what << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << what << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.jsonl")) << what;
  };
  refused("3 distortion coefficients", [](auto& j) { j["distortion"][0] = {0.1, 0.0, 0.0}; }, "3 coefficients");
  refused("20 distortion coefficients", [](auto& j) { j["distortion"][1] = std::vector<double>(20, 0.0); }, "20 coefficients");
  refused("a zero camera matrix", [](auto& j) { j["camera_matrix"][0] = std::vector<double>(9, 0.0); }, "camera matrix");
  refused("a zero pen spacing", [](auto& j) { j["pen"]["spacing"][2] = 0.0; }, "spacings");
  refused("cameras at one place", [](auto& j) { j["translation"] = {0.0, 0.0, 0.0}; }, "translation");
  refused("a version from the future", [](auto& j) { j["version"] = 3; }, "version 3");
  refused("a coefficient as text", [](auto& j) { j["distortion"][1][2] = "x"; }, "/distortion/1/2: type must be number");
  std::ofstream(dir / "rec" / "cameras.json") << good.dump();
  std::ofstream(dir / "rec" / "frames.jsonl", std::ios::app) << "{\"t_left\": 9, \"t_right\": 9, \"left\": \"../../x.png\", \"right\": \"frames/b.png\"}\n";
  const Result outside = run("track " + rec + " -o " + (dir / "out.jsonl").string());
  EXPECT_EQ(outside.status, 1);
  EXPECT_NE(outside.err.find("leaves the recording"), std::string::npos) << outside.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.jsonl"));
  EXPECT_EQ(run("calibrate " + rec + " --board 9x6 --square inf -o " + (dir / "c.json").string()).status, 2);
}

TEST(CliCalibrate, ChessboardPairsGiveTheCamerasARecordingThenTracksWith) {
  const auto dir = test::output_dir("cli_calibrate");
  const std::string rec = (dir / "rec").string();
  ASSERT_EQ(run("pen-rig -o " + rec + " --seconds 0.5 --chessboards 20").status, 0);
  const Result cal = run("calibrate " + rec + "/calibration -o " + rec + "/cameras.json --json");
  ASSERT_EQ(cal.status, 0) << cal.err;
  const auto j = nlohmann::json::parse(cal.out);
  EXPECT_EQ(j["pairs_used"], 20);
  EXPECT_LT(j["rms_stereo_px"].get<double>(), 0.5);
  EXPECT_NEAR(j["baseline_mm"].get<double>(), 120.0, 1.0);
  EXPECT_LT(j["rectified_row_rms_px"].get<double>(), 0.5) << "rectified, each corner on the same row in both views";
  // --config records it for the live cameras, keeping the rest of the config.
  std::ofstream(dir / "config.json") << R"({"pen": {"kalman": {"bias_sigma": 50}}})";
  ASSERT_EQ(run("calibrate " + rec + "/calibration -o " + (dir / "cams.json").string() + " --config " + (dir / "config.json").string()).status, 0);
  nlohmann::json config;
  std::ifstream(dir / "config.json") >> config;
  EXPECT_EQ(config["pen"]["cameras"]["calibration"], std::filesystem::absolute(dir / "cams.json").string());
  EXPECT_EQ(config["pen"]["kalman"]["bias_sigma"], 50);
  // The recording tracked with the calibrated cameras instead of the rig's own.
  const Result track = run("track " + rec + " -o " + (dir / "s.jsonl").string() + " --json");
  ASSERT_EQ(track.status, 0) << track.err;
  EXPECT_EQ(nlohmann::json::parse(track.out)["tracked"], 15);
  EXPECT_LT(nlohmann::json::parse(track.out)["rms_error_camera_mm"].get<double>(), 3.0);
  const Result none = run("calibrate " + rec + " -o " + (dir / "x.json").string());
  EXPECT_EQ(none.status, 1);
  EXPECT_EQ(lines(none.err), 1u) << none.err;
  EXPECT_EQ(run("calibrate " + rec + "/calibration -o " + (dir / "x.json").string() + " --board 9").status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
  // A right image of another size (a 960 x 720 picture among 640 x 480 pairs): named, nothing written.
  const auto mixed = dir / "mixed";
  std::filesystem::remove_all(mixed);
  std::filesystem::copy(rec + "/calibration", mixed);
  std::filesystem::path right;
  for (const auto& entry : std::filesystem::directory_iterator(mixed))
    if (entry.path().filename().string().rfind("right_", 0) == 0) right = entry.path();
  ASSERT_FALSE(right.empty());
  const auto other = std::filesystem::path(__FILE__).parent_path().parent_path() / "golden" / "ortho_cues_t0.png";
  std::filesystem::copy_file(other, right, std::filesystem::copy_options::overwrite_existing);
  const Result sizes = run("calibrate " + mixed.string() + " -o " + (dir / "x.json").string());
  EXPECT_EQ(sizes.status, 1);
  EXPECT_EQ(lines(sizes.err), 1u) << sizes.err;
  EXPECT_NE(sizes.err.find("960 x 720"), std::string::npos) << sizes.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
}

TEST(CliPenSetup, AlignTheCamerasAndCalibrateTheBentTipFromRecordings) {
  const auto dir = test::output_dir("cli_pen_setup");
  const std::string poses = (dir / "poses").string(), pivot = (dir / "pivot").string();
  ASSERT_EQ(run("pen-rig -o " + poses + " --path poses --depth 600 --seconds 6").status, 0);
  // The recording's cameras as if never aligned: world_to_camera the identity.
  nlohmann::json cameras;
  std::ifstream(dir / "poses" / "cameras.json") >> cameras;
  const auto truth = cameras["world_to_camera"];
  cameras["world_to_camera"] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::ofstream(dir / "poses" / "cameras.json") << cameras.dump();
  const Result align = run("pen-align " + poses + " -o " + (dir / "aligned.json").string() + " --json");
  ASSERT_EQ(align.status, 0) << align.err;
  EXPECT_LT(nlohmann::json::parse(align.out)["rms_deg"].get<double>(), 0.5);
  nlohmann::json aligned;
  std::ifstream(dir / "aligned.json") >> aligned;
  double dot = 0;  // the rotations' agreement: trace(A^T B) = 1 + 2 cos(angle)
  for (std::size_t i = 0; i < 9; ++i) dot += aligned["world_to_camera"][i].get<double>() * truth[i].get<double>();
  EXPECT_GT(dot, 1 + 2 * std::cos(0.5 * M_PI / 180)) << "within half a degree of the rig's";

  ASSERT_EQ(run("pen-rig -o " + pivot + " --path pivot --depth 550 --seconds 8").status, 0);
  const Result tip = run("pen-tip " + pivot + " -o " + (dir / "tip.json").string() + " --json");
  ASSERT_EQ(tip.status, 0) << tip.err;
  EXPECT_NEAR(nlohmann::json::parse(tip.out)["offset_mm"].get<double>(), 25.0, 1.0);
  // The calibrated cameras.json in place: airclay track now gives the bent tip, on the pivot point.
  std::filesystem::copy_file(dir / "tip.json", dir / "pivot" / "cameras.json", std::filesystem::copy_options::overwrite_existing);
  ASSERT_EQ(run("track " + pivot + " -o " + (dir / "pivot.jsonl").string()).status, 0);
  std::ifstream samples(dir / "pivot.jsonl");
  std::string line;
  double worst = 0;
  for (int n = 0; std::getline(samples, line); ++n) {
    const auto s = nlohmann::json::parse(line);
    if (n < 30 || s["quality"] != "tracked") continue;  // the first second: the filters settle
    worst = std::max(worst, std::hypot(s["tip"][0].get<double>() - 10, s["tip"][1].get<double>() - 60,
                                       s["tip"][2].get<double>() - 550));
  }
  EXPECT_LT(worst, 5.0) << "the bent tip stays on the point the pen pivots on";

  // The thesis's step: a level line drawn with the bent tip pointing along it, d_o given.
  const std::string drawn = (dir / "line").string();
  ASSERT_EQ(run("pen-rig -o " + drawn + " --path line --depth 550 --seconds 4 --rest 1").status, 0);
  const Result by_line = run("pen-tip " + drawn + " --line --offset 25 -o " + (dir / "line-tip.json").string() + " --json");
  ASSERT_EQ(by_line.status, 0) << by_line.err;
  const auto line_report = nlohmann::json::parse(by_line.out);
  EXPECT_EQ(line_report["method"], "line");
  EXPECT_NEAR(line_report["angle_deg"].get<double>(), 40.0, 2.0);
  EXPECT_NEAR(line_report["line_mm"].get<double>(), 80.0, 3.0);
  const Result no_offset = run("pen-tip " + drawn + " --line -o " + (dir / "x.json").string());
  EXPECT_EQ(no_offset.status, 2);
  EXPECT_EQ(lines(no_offset.err), 1u) << no_offset.err;
  const Result no_line = run("pen-tip " + poses + " --line --offset 25 -o " + (dir / "x.json").string());
  EXPECT_EQ(no_line.status, 1) << "the pen held still in five directions draws no line";
  EXPECT_EQ(lines(no_line.err), 1u) << no_line.err;

  // Without directions or without the sensor stream: one line, non-zero.
  const Result still = run("pen-rig -o " + (dir / "still").string() + " --seconds 1");
  ASSERT_EQ(still.status, 0);
  const Result one_direction = run("pen-align " + (dir / "still").string() + " -o " + (dir / "x.json").string());
  EXPECT_EQ(one_direction.status, 1);
  EXPECT_EQ(lines(one_direction.err), 1u) << one_direction.err;
  std::filesystem::remove(dir / "still" / "sensors.jsonl");
  EXPECT_EQ(run("pen-tip " + (dir / "still").string() + " -o " + (dir / "x.json").string()).status, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
}

TEST(CliPenTune, RecordingsTuneTheFilterIntoTheConfigKeepingTheRest) {
  const auto dir = test::output_dir("cli_pen_tune");
  const std::string still = (dir / "still").string(), square = (dir / "square").string();
  ASSERT_EQ(run("pen-rig -o " + still + " --depth 600 --seconds 2").status, 0);
  ASSERT_EQ(run("pen-rig -o " + square + " --path square --depth 600 --seconds 2").status, 0);
  const std::filesystem::path config = dir / "config.json";
  std::ofstream(config) << R"({"view": {"layout": "ortho-cues"}})";
  const Result tune = run("pen-tune --still " + still + " " + square + " -o " + config.string() + " --json");
  ASSERT_EQ(tune.status, 0) << tune.err;
  const auto j = nlohmann::json::parse(tune.out);
  // The still and the square, and the square again blind 0.3 s in every second.
  EXPECT_GT(j["camera_frames"].get<int>(), 2 * 60);
  EXPECT_LT(j["camera_frames"].get<int>(), 3 * 60);
  const auto r = j["kalman"]["measurement_sigma"];
  EXPECT_GT(r[2].get<double>(), r[0].get<double>()) << "stereo depth is the noisiest axis";
  EXPECT_LT(r[2].get<double>(), 0.2);
  EXPECT_NEAR(j["still"]["accel_noise"].get<double>(), 0.05, 0.01) << "the rig's accelerometer noise";
  EXPECT_LE(j["fused_cost"]["after"].get<double>(), j["fused_cost"]["before"].get<double>());
  std::ifstream in(config);
  const auto written = nlohmann::json::parse(in);
  EXPECT_EQ(written["view"]["layout"], "ortho-cues") << "the config's other sections are kept";
  EXPECT_EQ(written["pen"]["kalman"], j["kalman"]);
  // Bad input: one line each, non-zero, the config untouched.
  const Result no_still = run("pen-tune " + square + " -o " + config.string());
  EXPECT_EQ(no_still.status, 2);
  const Result dark_rig = run("pen-rig -o " + (dir / "dark").string() + " --occlude 1,2,3,4 --seconds 0.5");
  ASSERT_EQ(dark_rig.status, 0);
  const Result dark = run("pen-tune --still " + (dir / "dark").string() + " -o " + config.string());
  EXPECT_EQ(dark.status, 1);
  EXPECT_NE(dark.err.find("at least 10 tracked frames"), std::string::npos) << dark.err;
  std::ofstream(dir / "list.json") << "[1, 2]";
  EXPECT_EQ(run("pen-tune --still " + still + " -o " + (dir / "list.json").string()).status, 1);
  std::ifstream again(config);
  EXPECT_EQ(nlohmann::json::parse(again), written);
}

TEST(CliSubdivide, WritesTheSubdividedMeshAndRefusesBadLevels) {
  const auto dir = test::output_dir("cli_subdivide");
  write_cube(dir / "a.off", 0, 0, 0);
  const Result r = run("subdivide " + (dir / "a.off").string() + " --levels 2 -o " + (dir / "s.obj").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["faces"], 96);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_TRUE(std::filesystem::exists(dir / "s.obj"));
  const Result bad = run("subdivide " + (dir / "a.off").string() + " --levels 9 -o " + (dir / "t.obj").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(lines(bad.err), 1u) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "t.obj"));
}

TEST(CliSurface, SurfacesANetworkWritesItsMeshesAndReportsTheMeasures) {
  const auto dir = test::output_dir("cli_surface");
  const std::string net = test::asset("sketch/truncated-cube.json").string();
  const Result r = run("surface " + net + " -o " + (dir / "s.obj").string() + " --levels 2 --polyline-mesh " +
                       (dir / "p.obj").string() + " --base-mesh " + (dir / "b.obj").string() + " --save-network " +
                       (dir / "n.json").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_TRUE(j["manifold"].get<bool>());
  EXPECT_FALSE(j["self_intersecting"].get<bool>());
  EXPECT_EQ(j["network"]["faces"], 8);
  EXPECT_EQ(j["network"]["face_sides"], nlohmann::json::parse(R"({"3": 2, "4": 2, "5": 2, "6": 2})"));
  EXPECT_EQ(j["network"]["sharp_curves"], 18);
  EXPECT_LT(j["interpolation_error_mm"]["max"].get<double>(), 1e-6);
  EXPECT_NEAR(j["volume"].get<double>(), 991000, 1e-3);
  // The polyline mesh: one polygon a network face.
  const Result p = run("info " + (dir / "p.obj").string() + " --json");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(nlohmann::json::parse(p.out)["faces"], 8);
  EXPECT_TRUE(nlohmann::json::parse(p.out)["closed"].get<bool>());
  // The saved network surfaces the same.
  const Result again = run("surface " + (dir / "n.json").string() + " -o " + (dir / "t.obj").string() + " --levels 2 --json");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["vertices"], j["vertices"]);
  EXPECT_EQ(nlohmann::json::parse(again.out)["volume"], j["volume"]);
}

TEST(CliSurface, AnUnsoundSurfaceIsRefusedUnlessDefectsAreAllowed) {
  // Two boxes drawn into each other (their edges pass through each other's faces, nowhere near each
  // other's edges): two closed surfaces that cross each other.
  const auto dir = test::output_dir("cli_surface_defects");
  std::string strokes;
  const double boxes[2][2][3] = {{{0, 0, 0}, {100, 100, 100}}, {{50, 20, 20}, {150, 80, 80}}};
  for (const auto& box : boxes)
    for (int a = 0; a < 8; ++a)
      for (int axis = 0; axis < 3; ++axis) {
        if (a & (1 << axis)) continue;
        std::string points;
        for (int i = 0; i <= 40; ++i) {
          points += points.empty() ? "[" : ",[";
          for (int k = 0; k < 3; ++k) {
            const double at = (a >> k) & 1 ? box[1][k] : box[0][k];
            points += std::to_string(k == axis ? at + (box[1][k] - box[0][k]) * i / 40.0 : at) + (k < 2 ? "," : "]");
          }
        }
        strokes += std::string(strokes.empty() ? "" : ",") + R"({"sharp": true, "points": [)" + points + "]}";
      }
  const auto file = dir / "unsound.json";
  std::ofstream(file) << R"({"strokes": [)" << strokes << "]}";
  const Result refused = run("surface " + file.string() + " -o " + (dir / "out.off").string());
  EXPECT_EQ(refused.status, 1);
  EXPECT_EQ(lines(refused.err), 1u) << refused.err;
  EXPECT_NE(refused.err.find("crosses itself at ("), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--allow-defects"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.off"));
  const Result allowed = run("surface " + file.string() + " -o " + (dir / "out.off").string() + " --allow-defects --json");
  EXPECT_EQ(allowed.status, 0) << allowed.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out.off"));
  EXPECT_NE(allowed.err.find("warning"), std::string::npos);
  const auto j = nlohmann::json::parse(allowed.out);
  ASSERT_FALSE(j["defects"].empty());
  EXPECT_EQ(j["defects"][0]["what"], "surface crosses itself");
  EXPECT_TRUE(j["self_intersecting"].get<bool>());
  // Every network of the gallery is sound.
  for (const char* name : {"box-round", "box-sharp", "box-tremor", "l-block", "submarine", "truncated-cube", "vase-handle",
                           "vase-symmetry"}) {
    const Result r = run("surface " + test::asset(std::string("sketch/") + name + ".json").string() + " -o " +
                         (dir / (std::string(name) + ".off")).string() + " --json");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["defects"].empty()) << name << ": " << r.out;
  }
}

TEST(CliSurface, BadNetworksAndOptionsAreOneLineErrorsAndWriteNothing) {
  const auto dir = test::output_dir("cli_surface_bad");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string open_line = write("line.json", R"({"curves": [{"points": [[0,0,0],[100,0,0]]}]})");
  const std::string broken = write("broken.json", R"({"curves": [{"points": [[0,0,0],[1,0)");
  const std::string nan = write("nan.json", R"({"strokes": [{"points": [[0,0,0],[1,0,0],[0,0,"x"]]}]})");
  for (const std::string& f : {open_line, broken, nan, (dir / "missing.json").string()}) {
    const Result r = run("surface " + f + " -o " + (dir / "out.obj").string());
    EXPECT_EQ(r.status, 1) << f;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
  }
  const std::string net = test::asset("sketch/box-sharp.json").string();
  EXPECT_EQ(run("surface " + net + " -o " + (dir / "out.obj").string() + " --levels 9").status, 2);
  EXPECT_EQ(run("surface " + net + " -o " + (dir / "out.obj").string() + " --segments 3").status, 2);
  EXPECT_EQ(run("surface " + net + " -o " + (dir / "out.obj").string() + " --smoother magic").status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.obj"));
}

}  // namespace
}  // namespace airclay
