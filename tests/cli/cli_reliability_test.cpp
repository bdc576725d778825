// Inputs nobody should make, at the command line (issue 33's reproducers): each gives one line that
// says what was wrong, an exit status of 1 and nothing written - never a crash, "internal error" or a
// terminal's escape sequence passed through.
#include <gtest/gtest.h>

#include <fstream>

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
