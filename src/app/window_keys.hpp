// Every key of the window in one table: the key, the modifiers it needs (matched exactly, so Ctrl+Y
// is redo and Y alone the curvature colours), the context in which it acts, what it does, and the
// action. A press goes to the first binding of the first active context that matches it; the help
// overlay (?) and `airclay --help` list the table by context; a test checks the README's key table
// against it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/modal_transform.hpp"

namespace airclay::app {

struct WindowState;

// Asked in this order: the narrower context first. While a move, turn or scale is under way
// (Transform) no other context takes keys.
enum class KeyContext { Transform, Boolean, Sketch, SimulatedHand, Hand, Window };
const char* describe(KeyContext context);  // "with a Boolean on screen", ...

struct KeyBinding {
  int key = 0;   // GLFW_KEY_*
  int mods = 0;  // GLFW_MOD_SHIFT, _CONTROL, _ALT that must be held, and no other
  KeyContext context = KeyContext::Window;
  std::string label;  // as the help and the README show it: "Ctrl+Y", "Shift+M", "?"
  std::string help;   // what it does
  std::function<void(WindowState&)> act;
  std::function<bool(const WindowState&)> applies;  // empty: whenever its context is active
  bool repeats = false;                             // acts again while the key is held
};

const std::vector<KeyBinding>& window_key_bindings();
bool context_active(const WindowState& s, KeyContext context);

// The binding a press takes (nullptr: none). `repeat`: the key is held (GLFW_REPEAT).
const KeyBinding* binding_for(const WindowState& s, int key, int mods, bool repeat);

// The window's camera as it maps the world to its pixels now.
ViewOnScreen view_on_screen(const WindowState& s);
// The transform under way ends: kept as one undoable step, or put back.
void confirm_transform(WindowState& s);
void cancel_transform(WindowState& s);
// Shows the transform under way as it is now (its objects' transforms set live).
void show_transform(WindowState& s);

// The table as text, by context: for `airclay --help`.
std::string key_help_text();
// The table as an ImGui window, by context (the ? overlay); `open` is cleared by its close button.
void draw_key_help(bool& open);

}  // namespace airclay::app
