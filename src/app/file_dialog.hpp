// A file dialog inside the window (Dear ImGui), so that Open, Save As, Import and Export need no
// program of the desktop's: the folder's subfolders and the files its filter shows (double click
// opens a folder or takes a file), a typed path (absolute, or relative to the folder shown; a
// folder typed and Enter goes there), the recent files, and for saving a question before a file
// is replaced. Keys: Enter takes what the path field says, Escape cancels, Backspace on an empty
// field goes up a folder.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace airclay::app {

class FileDialog {
 public:
  struct Request {
    std::string title;                    // "Open", "Save as", ...
    std::string action;                   // the button: "Open", "Save", "Import", "Export"
    bool saving = false;                  // a new file may be named; replacing one is asked first
    std::filesystem::path start;          // the file proposed (saving) or the folder shown first
    std::vector<std::string> extensions;  // lower case with the dot; the first is added to a name typed without one
    std::vector<std::filesystem::path> recent;
    // Why a chosen path may not be taken (empty: it may); the dialog shows it and stays open.
    std::function<std::string(const std::filesystem::path&)> refuse;
  };

  void open(Request request);
  bool is_open() const { return open_; }
  // Draws the dialog for this frame (between ImGui::NewFrame and ImGui::Render), given the GLFW keys
  // pressed since the last (ImGui 1.86 misses a key pressed and released within one frame; text comes
  // through its own queue). Returns the path the user chose, once; the dialog is then closed.
  // Cancelled: closed, nothing returned.
  std::optional<std::filesystem::path> draw(const std::vector<int>& keys);

 private:
  void list_folder();
  std::optional<std::filesystem::path> take(const std::filesystem::path& typed);
  bool shown(const std::filesystem::path& file) const;
  void set_typed(std::string text, bool focus = true);  // the path field's text, set here (not typed)

  Request request_;
  bool open_ = false, focus_ = false;
  std::filesystem::path folder_;
  std::string typed_;
  unsigned field_generation_ = 0;
  std::string message_;
  std::optional<std::filesystem::path> confirm_replace_;
  std::vector<std::filesystem::path> folders_, files_;
};

}  // namespace airclay::app
