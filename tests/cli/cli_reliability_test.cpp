// Inputs nobody should make, at the command line (issue 33's reproducers): each gives one line that
// says what was wrong, an exit status of 1 and nothing written - never a crash, "internal error" or a
// terminal's escape sequence passed through.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"

namespace airclay {
namespace {

using test::lines;
using test::Result;
using test::run;
namespace fs = std::filesystem;

void expect_clean_failure(const Result& r, const std::string& says, const std::string& what) {
  EXPECT_EQ(r.status, 1) << what << ": " << r.err;
  EXPECT_EQ(lines(r.err), 1u) << what << ": " << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << what << ": " << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << what << ": " << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << what << ": a raw escape reached the terminal";
}

TEST(CliReliability, JsonNestedAMillionDeepIsRefusedByItsFile) {
  const auto dir = test::output_dir("cli_deep_json");
  std::ofstream(dir / "deep.json") << "{\"curves\": " << std::string(1'000'000, '[') << std::string(1'000'000, ']') << "}";
  const Result r = run("surface " + (dir / "deep.json").string() + " -o " + (dir / "out.obj").string());
  expect_clean_failure(r, "deep.json: nested deeper than 64 levels", "deep curves");
  EXPECT_FALSE(fs::exists(dir / "out.obj"));
  std::ofstream(dir / "huge.json") << "{\"curves\": [{\"points\": [[1e400, 0, 0], [1, 0, 0]]}]}";
  expect_clean_failure(run("surface " + (dir / "huge.json").string() + " -o " + (dir / "out.obj").string()), "huge.json:",
                       "1e400");
}

TEST(CliReliability, ValuesOfTheWrongKindNameTheFileAndTheField) {
  const auto dir = test::output_dir("cli_wrong_kinds");
  fs::copy_file(test::asset("cube.obj"), dir / "cube.obj", fs::copy_options::overwrite_existing);
  auto scene = [&](const std::string& name, const std::string& object, const std::string& rest = "") {
    std::ofstream(dir / name) << R"({"objects": [{"mesh": "cube.obj", )" << object << "}]" << rest << "}";
    return run("render " + (dir / name).string() + " -o " + (dir / "out.png").string());
  };
  expect_clean_failure(scene("rotation.json", R"("rotation": "a quarter turn")"), "rotation.json: objects[0].rotation", "rotation");
  expect_clean_failure(scene("name.json", R"("name": 5)"), "name.json: objects[0].name: expected a string", "name");
  expect_clean_failure(scene("settings.json", R"("name": "a")", R"(, "settings": [1])"), "settings.json: settings: expected an object",
                       "settings");
  EXPECT_FALSE(fs::exists(dir / "out.png"));
  std::ofstream(dir / "symmetry.json") << R"({"curves": [{"points": [[0, 0, 0], [9, 0, 0]]}], "symmetry": 5})";
  expect_clean_failure(run("surface " + (dir / "symmetry.json").string() + " -o " + (dir / "out.obj").string()),
                       "symmetry.json: \"symmetry\" must be an object", "symmetry");
  // A field no check expected a kind for (a hand's side) is named by its JSON path, in its line.
  std::ofstream(dir / "hands.jsonl") << R"({"t": 0, "hands": [{"id": 1, "side": 7, "palm": {"position": [0, 250, 0]}}]})" << "\n";
  expect_clean_failure(run("replay " + (dir / "hands.jsonl").string() + " --scene " + test::asset("cube.obj").string() + " -o " +
                           (dir / "out.json").string()),
                       "hands.jsonl:1: /hands/0/side: type must be string, but is number", "side");
  EXPECT_FALSE(fs::exists(dir / "out.json"));
}

// The curve-network fuzzer's first find: the L block with one point of one stroke 198 m up. It took
// 107 s and gigabytes (a dense fit of 198 000 samples, every pair of a stroke along one axis met).
TEST(CliReliability, AStrokeBeyondReachIsRefusedByItsIndexAtOnce) {
  const auto dir = test::output_dir("cli_stroke_beyond_reach");
  std::ifstream in(test::asset("sketch/l-block.json"));
  nlohmann::json network = nlohmann::json::parse(in);
  network["strokes"][11]["points"][14][2] = 197894.0;
  std::ofstream(dir / "spike.json") << network.dump();
  expect_clean_failure(run("surface " + (dir / "spike.json").string() + " -o " + (dir / "out.obj").string()),
                       "spike.json: strokes[11]: a stroke 396 m long", "spike");
  EXPECT_FALSE(fs::exists(dir / "out.obj"));
}

// A device or a link to one given where a text file belongs: before, each of these read /dev/zero
// until killed.
TEST(CliReliability, DevicesAreNotReadAsInputFiles) {
  const auto dir = test::output_dir("cli_device_inputs");
  fs::remove(dir / "scene.json");
  fs::create_symlink("/dev/zero", dir / "scene.json");
  const std::string cube = test::asset("cube.obj").string(), out = (dir / "out").string();
  const std::pair<std::string, std::string> runs[] = {
      {"surface /dev/zero -o " + out + ".obj", "/dev/zero: is not a regular file"},
      {"replay /dev/zero --scene " + cube + " -o " + out + ".json", "/dev/zero: is not a regular file"},
      {"deform " + cube + " --fixed indices:/dev/zero --handle sphere:0,0,0,1 --transform translate:1,0,0 -o " + out + ".obj",
       "/dev/zero: is not a regular file"},
      {"render " + (dir / "scene.json").string() + " -o " + out + ".png", "scene.json: is not a regular file"}};
  for (const auto& [command, says] : runs) expect_clean_failure(run(command), says, command);
  for (const char* ext : {".obj", ".json", ".png"}) EXPECT_FALSE(fs::exists(out + ext)) << ext;
}

TEST(CliReliability, AnOutputThatIsAFolderIsSaidSo) {
  const auto dir = test::output_dir("cli_output_folder");
  fs::create_directories(dir / "out.obj");
  const Result r = run("subdivide " + test::asset("cube.obj").string() + " --levels 1 -o " + (dir / "out.obj").string());
  expect_clean_failure(r, "is a folder", "-o a folder");
  EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
}

TEST(CliReliability, OutputsAreCheckedBeforeTheWorkAndBrokenResultsNeverWritten) {
  const auto dir = test::output_dir("cli_outputs_first");
  // An auxiliary output of a format surface cannot write: refused before the surface is made, and the
  // main output not written (it was, before).
  const std::string curves = test::asset("sketch/box.json").string();
  const Result aux = run("surface " + curves + " -o " + (dir / "s.obj").string() + " --base-mesh " + (dir / "b.xyz").string());
  expect_clean_failure(aux, "unknown mesh format", "--base-mesh .xyz");
  EXPECT_FALSE(fs::exists(dir / "s.obj"));
  expect_clean_failure(run("subdivide " + test::asset("cube.obj").string() + " -o " + (dir / "none" / "s.obj").string()),
                       "output folder", "a missing folder");
  // Six levels of the bunny (about 70 000 triangles) would make about 215 million faces: refused
  // from the estimate before any is made (the issue's 5-million-face mesh ran to bad_alloc).
  const Result many = run("subdivide " + test::cgal("bunny00.off").string() + " --levels 6 -o " + (dir / "b.off").string());
  expect_clean_failure(many, "million faces, more than the 50 million", "subdivide --levels 6 of the bunny");
  EXPECT_FALSE(fs::exists(dir / "b.off"));
}

TEST(CliReliability, EscapesInFileNamesAreShownEscaped) {
  const auto dir = test::output_dir("cli_escapes");
  const Result r = run("subdivide '" + (dir / "\x1b[2J.obj").string() + "' --levels 1 -o " + (dir / "out.obj").string());
  expect_clean_failure(r, "\\x1b[2J.obj", "an escape in a name");
}

}  // namespace
}  // namespace airclay
