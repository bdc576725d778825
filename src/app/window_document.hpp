// The window's document: Save, Save As, Open, Import and Export through the in-window file dialog;
// unsaved changes asked about before anything could lose them (quit, close, open); an autosave after
// every change; and at the start, the offer to recover what a crash left. Every window drawn here is
// an ImGui modal that also answers keys, so the window tests (and people) can drive it by keyboard.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/document.hpp"
#include "app/file_dialog.hpp"
#include "scene/autosave.hpp"

namespace airclay::app {

struct WindowState;

enum class AfterSave { Nothing, Quit, Open };  // what follows a save the user was asked for

struct WindowDocument {
  Document file;
  std::unique_ptr<AutosaveSlot> autosave;  // none where there is no state folder
  FileDialog dialog;
  enum class Asking { Nothing, Open, SaveAs, Import, Export } asking = Asking::Nothing;  // the dialog's purpose
  AfterSave after = AfterSave::Nothing;  // once the save asked for is written
  bool unsaved_prompt = false;           // "Save the changes to ...?" is on screen
  std::optional<Recoverable> offered;    // what a crash left, offered at the start
  // Recovered from this folder: it is removed once this window's own autosave holds the work.
  std::optional<std::filesystem::path> adopted;
  bool recovered = false;  // shown in the title until saved
  std::string error;       // a file action's failure, on screen until dismissed
  bool quit = false;       // the window closes after this frame
  std::vector<int> keys;   // GLFW keys pressed while a modal is on screen, for it to answer

  // What the autosave last wrote: the history's revision and the objects' signature.
  std::uint64_t autosaved_revision = ~0ull;
  std::size_t autosaved_signature = 0;
  double autosaved_at = -1e9;
  bool autosave_written = false;

  bool modal() const { return dialog.is_open() || unsaved_prompt || offered || !error.empty(); }
};

void request_quit(WindowState& s);  // asks first where there are unsaved changes
void request_save(WindowState& s, AfterSave after = AfterSave::Nothing);  // Save As where Save may not write
void request_save_as(WindowState& s, AfterSave after = AfterSave::Nothing);
void request_open(WindowState& s);
void request_import(WindowState& s);
void request_export(WindowState& s);  // the selected objects, or all

// The scene's sketch (settings.sketch: the curve network as its file holds it) into the sketch tool,
// its surface shown in the scene's "sketch" object; called whenever a scene is opened. A network that
// cannot be read is said once and left in the settings.
void adopt_saved_sketch(WindowState& s);

// The recovered scene of a crash's autosave as the window's document (unsaved changes).
void adopt_recovered(WindowState& s, const Recoverable& r);

// The modals and the dialog, for this frame (between ImGui::NewFrame and ImGui::Render).
void draw_document_windows(WindowState& s);

// Writes the autosave when the scene changed since the last (at most four writes a second); removes
// it when nothing is unsaved.
void autosave_if_changed(WindowState& s, double now_seconds);

// The window's title: the document's name, "*" with unsaved changes, the view, the next undo.
std::string document_title(const WindowState& s);

// The window closes: its autosave goes (what was unsaved was saved, discarded, or the run was
// scripted to end).
void end_document(WindowState& s);

}  // namespace airclay::app
