#include "app/file_dialog.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

namespace airclay::app {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string joined(const std::vector<std::string>& extensions) {
  std::string out;
  for (const std::string& e : extensions) out += (out.empty() ? "" : " ") + e;
  return out;
}

bool pressed(const std::vector<int>& keys, int glfw_key) { return std::count(keys.begin(), keys.end(), glfw_key) > 0; }

}  // namespace

void FileDialog::set_typed(std::string text, bool focus) {
  typed_ = std::move(text);
  ++field_generation_;
  focus_ = focus_ || focus;
}

void FileDialog::open(Request request) {
  request_ = std::move(request);
  open_ = focus_ = true;
  message_.clear();
  confirm_replace_.reset();
  std::error_code ec;
  const fs::path start = request_.start.empty() ? fs::current_path(ec) : fs::absolute(request_.start, ec);
  if (fs::is_directory(start, ec)) {
    folder_ = start;
    set_typed("");
  } else {
    folder_ = start.parent_path();
    set_typed(request_.saving ? start.filename().string() : "");
  }
  if (!fs::is_directory(folder_, ec)) folder_ = fs::current_path(ec);
  list_folder();
}

bool FileDialog::shown(const fs::path& file) const {
  return request_.extensions.empty() ||
         std::count(request_.extensions.begin(), request_.extensions.end(), lower(file.extension().string())) > 0;
}

void FileDialog::list_folder() {
  folders_.clear();
  files_.clear();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder_, fs::directory_options::skip_permission_denied, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (entry.is_directory(ec)) folders_.push_back(entry.path());
    else if (shown(entry.path())) files_.push_back(entry.path());
  }
  std::sort(folders_.begin(), folders_.end());
  std::sort(files_.begin(), files_.end());
}

std::optional<fs::path> FileDialog::take(const fs::path& typed) {
  message_.clear();
  focus_ = true;  // back to the path field, to type again
  if (typed.empty()) {
    message_ = "type a file name, or pick one above";
    return std::nullopt;
  }
  fs::path p = typed.is_absolute() ? typed : folder_ / typed;
  p = p.lexically_normal();
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    folder_ = p;
    set_typed("");
    list_folder();
    return std::nullopt;
  }
  if (request_.saving && p.extension().empty() && !request_.extensions.empty()) p += request_.extensions.front();
  if (!request_.saving && !fs::exists(p, ec)) {
    message_ = "no such file: " + p.string();
    return std::nullopt;
  }
  if (!shown(p)) {
    message_ = p.filename().string() + ": " + request_.action + " takes " + joined(request_.extensions);
    return std::nullopt;
  }
  if (request_.refuse)
    if (std::string why = request_.refuse(p); !why.empty()) {
      message_ = why;
      return std::nullopt;
    }
  if (request_.saving && fs::exists(p, ec)) {
    confirm_replace_ = p;
    return std::nullopt;
  }
  return p;
}

std::optional<fs::path> FileDialog::draw(const std::vector<int>& keys) {
  const bool enter = pressed(keys, GLFW_KEY_ENTER) || pressed(keys, GLFW_KEY_KP_ENTER);
  const bool escape = pressed(keys, GLFW_KEY_ESCAPE);
  if (!open_) return std::nullopt;
  const std::string name = request_.title + "###file dialog";
  if (!ImGui::IsPopupOpen(name.c_str())) ImGui::OpenPopup(name.c_str());
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(680.f, display.x - 20), std::min(480.f, display.y - 20)), ImGuiCond_Appearing);
  std::optional<fs::path> chosen;
  bool cancel = false;
  if (!ImGui::BeginPopupModal(name.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) return std::nullopt;
  if (confirm_replace_) {
    ImGui::Text("%s already exists.", confirm_replace_->string().c_str());
    ImGui::Text("Replace it?  (Y replaces, N or Escape keeps it)");
    if (ImGui::Button("Replace") || enter || pressed(keys, GLFW_KEY_Y)) chosen = confirm_replace_;
    ImGui::SameLine();
    if (ImGui::Button("Keep it") || escape || pressed(keys, GLFW_KEY_N)) {
      confirm_replace_.reset();
      focus_ = true;
    }
  } else {
    if (ImGui::Button("Up")) {
      folder_ = folder_.parent_path();
      list_folder();
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(folder_.string().c_str());
    ImGui::TextDisabled("shows %s", request_.extensions.empty() ? "every file" : joined(request_.extensions).c_str());
    const float below = ImGui::GetFrameHeightWithSpacing() * (request_.recent.empty() ? 3.5f : 4.5f);
    ImGui::BeginChild("listing", ImVec2(0, -below), true);
    for (const fs::path& f : folders_)
      if (ImGui::Selectable((f.filename().string() + "/").c_str(), false)) {
        folder_ = f;
        set_typed("");
        list_folder();
        break;
      }
    for (const fs::path& f : files_) {
      const std::string file = f.filename().string();
      // A click picks the file (the path field keeps no focus, so a second click can land); a double
      // click takes it.
      if (ImGui::Selectable(file.c_str(), typed_ == file, ImGuiSelectableFlags_AllowDoubleClick) && typed_ != file)
        set_typed(file, false);
      if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) chosen = take(f);
    }
    ImGui::EndChild();
    if (!request_.recent.empty()) {
      ImGui::SetNextItemWidth(-1);
      if (ImGui::BeginCombo("##recent", "recent files")) {
        for (const fs::path& r : request_.recent)
          if (ImGui::Selectable(r.string().c_str())) set_typed(r.string(), false);
        ImGui::EndCombo();
      }
    }
    if (focus_) {
      ImGui::SetKeyboardFocusHere();
      focus_ = false;
    }
    ImGui::SetNextItemWidth(-1);
    const bool was_empty = typed_.empty();
    // A new id whenever the path is set here: an active field keeps its own copy of the text.
    const std::string field = "##path" + std::to_string(field_generation_);
    const bool entered =
        ImGui::InputText(field.c_str(), &typed_, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    if (entered || enter) chosen = take(typed_);
    if (was_empty && pressed(keys, GLFW_KEY_BACKSPACE)) {
      folder_ = folder_.parent_path();
      list_folder();
    }
    if (ImGui::Button(request_.action.c_str())) chosen = take(typed_);
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape) cancel = true;
    if (!message_.empty()) ImGui::TextColored(ImVec4(1.f, 0.45f, 0.35f, 1.f), "%s", message_.c_str());
  }
  if (chosen || cancel) {
    open_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return chosen;
}

}  // namespace airclay::app
