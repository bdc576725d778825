// The config files are read and written with one strictness for every section: a missing file is
// an empty object, a broken one is an error naming it, and an edit keeps the other sections and
// never replaces a file it cannot read.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/config_file.hpp"
#include "core/error.hpp"
#include "unit/test_paths.hpp"

namespace airclay::app {
namespace {

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_error(const std::function<void()>& fn, const std::string& fragment) {
  try {
    fn();
    ADD_FAILURE() << "no error; expected one containing '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(ConfigFile, AMissingFileIsAnEmptyObjectABrokenOneAnError) {
  const auto dir = test::output_dir("config");
  EXPECT_EQ(read_config_object(dir / "absent.json"), nlohmann::json::object());
  std::ofstream(dir / "broken.json") << "{\"view\": ";
  expect_error([&] { read_config_object(dir / "broken.json"); }, "broken.json: not valid JSON");
  std::ofstream(dir / "list.json") << "[1, 2]";
  expect_error([&] { read_config_object(dir / "list.json"); }, "list.json: not a JSON object");
}

TEST(ConfigFile, AnEditKeepsTheOtherSectionsAndMakesTheFolder) {
  const auto dir = test::output_dir("config");
  const auto file = dir / "new" / "config.json";
  edit_config_section(file, "view", [](nlohmann::json& v) { v["layout"] = "single"; });
  edit_config_section(file, "pen", [](nlohmann::json& p) { p["kalman"] = {{"bias_sigma", 50}}; });
  edit_config_section(file, "view", [](nlohmann::json& v) { v["stereo"] = "anaglyph"; });
  const nlohmann::json j = read_config_object(file);
  EXPECT_EQ(j["view"]["layout"], "single");
  EXPECT_EQ(j["view"]["stereo"], "anaglyph");
  EXPECT_EQ(j["pen"]["kalman"]["bias_sigma"], 50);
}

TEST(ConfigFile, AFileThatCannotBeReadIsNeverReplaced) {
  const auto dir = test::output_dir("config");
  const std::string broken = "{\"pen\": {\"kalman\": {\"bias_sigma\": 50}}, oops";
  std::ofstream(dir / "config.json") << broken;
  expect_error([&] { edit_config_section(dir / "config.json", "view", [](nlohmann::json& v) { v["layout"] = "single"; }); },
               "not valid JSON");
  EXPECT_EQ(contents(dir / "config.json"), broken);
}

}  // namespace
}  // namespace airclay::app
