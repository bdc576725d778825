// The window's keys come from one table: modifiers are matched exactly (Ctrl+Y redoes, Y alone is the
// curvature colours), the narrower context wins, and the README's key table lists exactly its keys.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <fstream>
#include <regex>
#include <set>

#include "app/window_keys.hpp"
#include "app/window_state.hpp"
#include "unit/test_paths.hpp"

namespace airclay::app {
namespace {

const KeyBinding* press(const WindowState& s, int key, int mods = 0) { return binding_for(s, key, mods, false); }

TEST(WindowKeys, ModifiersAreMatchedExactly) {
  WindowState s;
  ASSERT_NE(press(s, GLFW_KEY_Y, GLFW_MOD_CONTROL), nullptr);
  EXPECT_EQ(press(s, GLFW_KEY_Y, GLFW_MOD_CONTROL)->help, "redo");
  EXPECT_EQ(press(s, GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT)->help, "redo");
  EXPECT_EQ(press(s, GLFW_KEY_Z, GLFW_MOD_CONTROL)->help, "undo");
  EXPECT_NE(press(s, GLFW_KEY_Y)->help.find("curvature"), std::string::npos);
  EXPECT_EQ(press(s, GLFW_KEY_Y, GLFW_MOD_SHIFT), nullptr) << "Shift+Y is nothing, not Y";
  EXPECT_EQ(press(s, GLFW_KEY_S, GLFW_MOD_CONTROL | GLFW_MOD_ALT)->label, "Ctrl+Alt+S");
  EXPECT_EQ(press(s, GLFW_KEY_S, GLFW_MOD_CONTROL)->label, "Ctrl+S");
  EXPECT_EQ(press(s, GLFW_KEY_Y, GLFW_MOD_CONTROL | GLFW_MOD_CAPS_LOCK)->help, "redo") << "Caps Lock changes nothing";
  EXPECT_EQ(binding_for(s, GLFW_KEY_S, GLFW_MOD_CONTROL, true), nullptr) << "a held Ctrl+S saves once";
  EXPECT_NE(binding_for(s, GLFW_KEY_Z, GLFW_MOD_CONTROL, true), nullptr) << "a held Ctrl+Z goes on undoing";
}

TEST(WindowKeys, TheNarrowerContextWins) {
  WindowState s;
  EXPECT_EQ(press(s, GLFW_KEY_ESCAPE)->context, KeyContext::Window);
  EXPECT_EQ(press(s, GLFW_KEY_1), nullptr) << "poses only with the simulated hand";
  s.simulated_hand = true;
  EXPECT_EQ(press(s, GLFW_KEY_1)->context, KeyContext::SimulatedHand);
  EXPECT_EQ(press(s, GLFW_KEY_D)->context, KeyContext::Hand);
  EXPECT_EQ(press(s, GLFW_KEY_ENTER), nullptr) << "Enter selects only with a selection tool";
  EXPECT_EQ(press(s, GLFW_KEY_R)->help.find("turn"), 0u) << "R turns the selection unless the tool is F10";
  s.hand_tool = Tool::SelectSphere;
  EXPECT_EQ(press(s, GLFW_KEY_ENTER)->context, KeyContext::Hand);
  s.hand_tool = Tool::Deform;
  EXPECT_EQ(press(s, GLFW_KEY_R)->context, KeyContext::Hand);
  s.sketching = true;
  EXPECT_EQ(press(s, GLFW_KEY_ESCAPE)->context, KeyContext::Window) << "no stroke under way: Esc quits";
  EXPECT_EQ(press(s, GLFW_KEY_DELETE)->context, KeyContext::Window) << "no curve picked: Delete removes objects";
  // A move under way takes every key: X constrains it, H does nothing, Esc cancels it.
  s.transform.emplace(TransformKind::Move, ModalTransform::Objects{}, glm::dvec3(0.0), glm::dvec2(0.0), ViewOnScreen{}, 20.0);
  EXPECT_EQ(press(s, GLFW_KEY_X)->context, KeyContext::Transform);
  EXPECT_EQ(press(s, GLFW_KEY_H), nullptr);
  EXPECT_EQ(press(s, GLFW_KEY_1)->label, "0-9");
  EXPECT_NE(press(s, GLFW_KEY_ESCAPE)->help.find("cancel"), std::string::npos);
}

// The backticked keys of the first column of the README's "In the window" table.
std::set<std::string> readme_keys() {
  std::ifstream in(test::asset("../README.md"));
  std::string line;
  bool table = false;
  std::set<std::string> keys;
  const std::regex backticked("`([^`]+)`");
  while (std::getline(in, line)) {
    if (line.rfind("## In the window", 0) == 0) table = true;
    else if (line.rfind("## ", 0) == 0) table = false;
    if (!table || line.rfind("| ", 0) != 0) continue;
    const std::string first = line.substr(2, line.find(" | ") - 2);
    for (std::sregex_iterator it(first.begin(), first.end(), backticked), end; it != end; ++it) keys.insert((*it)[1]);
  }
  return keys;
}

TEST(WindowKeys, TheReadmeListsEveryKeyAndNoOther) {
  const std::set<std::string> readme = readme_keys();
  ASSERT_FALSE(readme.empty());
  std::set<std::string> table;
  for (const KeyBinding& b : window_key_bindings()) table.insert(b.label);
  for (const std::string& k : table) EXPECT_TRUE(readme.count(k)) << k << " is a key of the window the README does not list";
  for (const std::string& k : readme) EXPECT_TRUE(table.count(k)) << k << " is in the README but is no key of the window";
}

TEST(WindowKeys, EveryBindingSaysWhatItDoes) {
  for (const KeyBinding& b : window_key_bindings()) {
    EXPECT_FALSE(b.label.empty());
    EXPECT_FALSE(b.help.empty()) << b.label;
    EXPECT_TRUE(b.act) << b.label;
  }
  const std::string text = key_help_text();
  EXPECT_NE(text.find("Ctrl+Y"), std::string::npos);
  EXPECT_NE(text.find(describe(KeyContext::SimulatedHand)), std::string::npos);
}

}  // namespace
}  // namespace airclay::app
