#include "app/window_document.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <functional>

#include "app/window_state.hpp"
#include "core/gltf_io.hpp"
#include "core/log.hpp"
#include "core/mesh_io.hpp"
#include "core/output_paths.hpp"
#include "modelling/sketch/network_file.hpp"
#include "scene/edit_commands.hpp"
#include "scene/scene_commands.hpp"
#include "scene/scene_file.hpp"

namespace airclay::app {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kSceneFiles{".json"};
const std::vector<std::string> kReadable{".json", ".gltf", ".glb", ".off", ".obj", ".ply", ".stl"};
const std::vector<std::string> kExportable{".glb", ".gltf", ".off", ".obj", ".ply", ".stl"};

// The keys the window passed on since the last frame (ImGui 1.86 misses a key pressed and released
// within one frame: xdotool's, a quick typist's).
std::vector<int> frame_keys;
bool key(int glfw_key) { return std::count(frame_keys.begin(), frame_keys.end(), glfw_key) > 0; }

void open_dialog(WindowState& s, WindowDocument::Asking asking, FileDialog::Request request) {
  request.recent = recent_files();
  s.document.asking = asking;
  s.document.dialog.open(std::move(request));
}

void remember(const fs::path& path) {
  try {
    remember_recent_file(path);
  } catch (const std::exception& e) {
    log::warn(std::string("recent files: ") + e.what());
  }
}

// Removes the autosave: the work it holds is saved, discarded, or replaced.
void drop_autosave(WindowState& s) {
  if (s.document.autosave) s.document.autosave->remove();
  s.document.autosave_written = false;
  s.document.autosaved_revision = ~0ull;
}

void fail(WindowState& s, const std::string& what) {
  log::warn(what);
  s.document.error = what;
}

// The sketch tool's network goes with the scene into its file (settings.sketch), so that saving,
// autosave and recovery keep the curves, not only their surface.
void keep_sketch_in_settings(WindowState& s) {
  if (s.sketch.network().curves().empty()) s.scene.settings.erase("sketch");
  else s.scene.settings["sketch"] = nlohmann::json::parse(curve_network_json(s.sketch.network()));
}

void replace_scene(WindowState& s, Scene scene, Document file) {
  if (s.before_scene_replaced) s.before_scene_replaced();
  s.scene = std::move(scene);
  adopt_saved_sketch(s);
  s.commands.clear();
  s.commands.mark_saved();
  s.document.file = std::move(file);
  s.document.recovered = false;
  s.camera.set_state(s.scene.camera ? *s.scene.camera : default_camera(s.scene, double(s.width) / s.height));
  drop_autosave(s);
}

void do_after(WindowState& s, AfterSave after);

// Writes the scene, its camera and view into path; on success it is the document's file.
bool write_document(WindowState& s, const fs::path& path) {
  try {
    s.scene.camera = s.camera.state();
    s.scene.settings["view"] = to_json(s.view);
    keep_sketch_in_settings(s);
    save_scene(s.scene, path);
  } catch (const std::exception& e) {
    fail(s, "could not save " + path.string() + ": " + e.what());
    return false;
  }
  s.document.file.path = fs::absolute(path).lexically_normal();
  s.document.recovered = false;
  s.commands.mark_saved();
  drop_autosave(s);
  remember(path);
  log::info("saved " + path.string());
  return true;
}

void open_path(WindowState& s, const fs::path& path) {
  try {
    Scene scene = load_scene(path);
    replace_scene(s, std::move(scene), document_for(path));
  } catch (const std::exception& e) {
    fail(s, std::string("could not open: ") + e.what());  // the scene on screen stays as it was
    return;
  }
  remember(path);
  log::info("opened " + path.string());
}

void import_path(WindowState& s, const fs::path& path) {
  Scene imported;
  try {
    imported = load_scene(path);
  } catch (const std::exception& e) {
    fail(s, std::string("could not import: ") + e.what());
    return;
  }
  auto group = std::make_unique<CommandGroup>("import " + path.filename().string());
  std::vector<AddObjectCommand*> added;
  for (Entity e : imported.objects()) {
    ObjectSpec spec = snapshot_object(imported.registry, e);
    spec.selected = false;
    auto add = std::make_unique<AddObjectCommand>(spec);
    added.push_back(add.get());
    group->add(std::move(add));
  }
  s.commands.execute(std::move(group), s.scene);
  remember(path);
  log::info("imported " + std::to_string(added.size()) + " object(s) from " + path.string() + "; Ctrl+Z takes them out");
}

// The objects an export takes: the selection, or every object.
std::vector<Entity> exported_objects(const Scene& scene) {
  const std::set<Entity> selected = selected_entities(scene);
  if (selected.empty()) return scene.objects();
  return {selected.begin(), selected.end()};
}

void export_path(WindowState& s, const fs::path& path) {
  const std::vector<Entity> objects = exported_objects(s.scene);
  try {
    if (is_gltf_path(path)) {
      Scene part;  // the objects with their transforms and colours
      for (Entity e : objects) assign_object(part.registry, part.registry.create(), snapshot_object(s.scene.registry, e));
      save_scene(part, path);
    } else {  // one mesh: the objects where the scene puts them
      GltfScene merged;
      for (Entity e : objects) {
        const auto* m = s.scene.registry.get<MeshComponent>(e);
        if (!m || !m->asset) continue;
        merged.meshes.push_back(m->asset->mesh);
        merged.objects.push_back({"", merged.meshes.size() - 1, model_matrix(s.scene.registry, e), glm::vec3(0.8f)});
      }
      write_mesh(merged_mesh(merged), path);
    }
  } catch (const std::exception& e) {
    fail(s, "could not export: " + std::string(e.what()));
    return;
  }
  remember(path);
  log::info("exported " + std::to_string(objects.size()) + " object(s) to " + path.string());
}

std::string refuse_scene_file(const fs::path& path) { return why_not_saveable(path); }

// An export never replaces a file the scene reads, nor anything airclay ships.
std::function<std::string(const fs::path&)> refuse_sources(const Scene& scene) {
  std::vector<fs::path> sources = mesh_sources(scene);
  return [sources](const fs::path& path) -> std::string {
    if (is_shipped(path)) return path.string() + " is shipped with airclay";
    for (const fs::path& source : sources)
      if (same_file(path, source)) return path.string() + " is the file of an object in the scene: export elsewhere";
    return "";
  };
}

void take_dialog_result(WindowState& s, const fs::path& path) {
  const WindowDocument::Asking asking = std::exchange(s.document.asking, WindowDocument::Asking::Nothing);
  switch (asking) {
    case WindowDocument::Asking::Open: open_path(s, path); break;
    case WindowDocument::Asking::SaveAs:
      if (write_document(s, path)) do_after(s, std::exchange(s.document.after, AfterSave::Nothing));
      break;
    case WindowDocument::Asking::Import: import_path(s, path); break;
    case WindowDocument::Asking::Export: export_path(s, path); break;
    case WindowDocument::Asking::Nothing: break;
  }
}

void show_open_dialog(WindowState& s) {
  const fs::path where = s.document.file.opened.empty() ? fs::path() : s.document.file.opened.parent_path();
  open_dialog(s, WindowDocument::Asking::Open, {"Open a scene or a mesh", "Open", false, where, kReadable, {}, {}});
}

void do_after(WindowState& s, AfterSave after) {
  if (after == AfterSave::Quit) s.document.quit = true;
  if (after == AfterSave::Open) show_open_dialog(s);
}

void centre_next_window() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
}

void draw_unsaved_prompt(WindowState& s) {
  WindowDocument& d = s.document;
  const char* name = "Unsaved changes###unsaved";
  if (!ImGui::IsPopupOpen(name)) ImGui::OpenPopup(name);
  centre_next_window();
  if (!ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) return;
  const std::string doing = d.after == AfterSave::Quit ? "quitting" : "opening another file";
  ImGui::Text("Save the changes to %s before %s?", d.file.name().c_str(), doing.c_str());
  ImGui::TextDisabled("S or Enter saves, D discards them, C or Escape goes back to the scene");
  const bool save = ImGui::Button("Save") || key(GLFW_KEY_S) || key(GLFW_KEY_ENTER) || key(GLFW_KEY_KP_ENTER);
  ImGui::SameLine();
  const bool discard = ImGui::Button("Discard") || key(GLFW_KEY_D);
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || key(GLFW_KEY_C) || key(GLFW_KEY_ESCAPE);
  if (save || discard || cancel) {
    d.unsaved_prompt = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  const AfterSave after = std::exchange(d.after, AfterSave::Nothing);
  if (save) request_save(s, after);
  else if (discard) {
    log::info("discarded the changes to " + d.file.name());
    if (after == AfterSave::Quit) drop_autosave(s);
    do_after(s, after);
  } else if (!cancel) {
    d.after = after;  // still asking
  }
}

void draw_recovery_offer(WindowState& s) {
  WindowDocument& d = s.document;
  const char* name = "Recover unsaved work###recover";
  if (!ImGui::IsPopupOpen(name)) ImGui::OpenPopup(name);
  centre_next_window();
  if (!ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) return;
  const Recoverable& r = *d.offered;
  Document was;
  was.path = r.info.document;
  was.opened = r.info.opened;
  ImGui::Text("airclay did not close properly: the work on %s was autosaved at %s.", was.name().c_str(), r.info.saved_at.c_str());
  ImGui::Text("Recover it?  (R recovers, D discards it, Escape leaves it for the next start)");
  const bool recover = ImGui::Button("Recover") || key(GLFW_KEY_R) || key(GLFW_KEY_ENTER);
  ImGui::SameLine();
  const bool discard = ImGui::Button("Discard") || key(GLFW_KEY_D);
  ImGui::SameLine();
  const bool later = ImGui::Button("Not now") || key(GLFW_KEY_ESCAPE);
  if (recover || discard || later) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  if (recover) adopt_recovered(s, r);
  if (discard) {
    remove_autosave_folder(r.folder);
    log::info("discarded the autosave of " + was.name());
  }
  if (recover || discard || later) d.offered.reset();
}

void draw_error(WindowState& s) {
  const char* name = "airclay###error";
  if (!ImGui::IsPopupOpen(name)) ImGui::OpenPopup(name);
  centre_next_window();
  if (!ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) return;
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40);
  ImGui::TextUnformatted(s.document.error.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::Button("OK") || key(GLFW_KEY_ENTER) || key(GLFW_KEY_ESCAPE)) {
    s.document.error.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// What the scene's objects are now: a change of it (a sketch's surface arriving, a hand's drag) is a
// change to autosave even where no command was committed.
std::size_t signature(const Scene& scene) {
  std::size_t h = scene.objects().size();
  auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
  for (Entity e : scene.objects()) {
    mix(e);
    if (const auto* m = scene.registry.get<MeshComponent>(e); m && m->asset) {
      mix(std::hash<const void*>()(m->asset.get()));
      mix(m->asset->revision);
    }
    if (const auto* t = scene.registry.get<Transform>(e))
      for (double v : {t->translation.x, t->translation.y, t->translation.z, t->rotation.w, t->rotation.x, t->rotation.y,
                       t->rotation.z, t->scale.x, t->scale.y, t->scale.z})
        mix(std::hash<double>()(v));
    if (const auto* c = scene.registry.get<Material>(e)) mix(std::hash<float>()(c->color.r + 3 * c->color.g + 7 * c->color.b));
  }
  return h;
}

}  // namespace

void request_quit(WindowState& s) {
  if (s.document.modal()) return;
  if (!s.commands.dirty()) {
    s.document.quit = true;
    return;
  }
  s.document.after = AfterSave::Quit;
  s.document.unsaved_prompt = true;
}

void request_save(WindowState& s, AfterSave after) {
  const std::string why = why_not_saveable(s.document.file.path);
  if (!why.empty()) {
    log::info("save: " + why + "; choose where (Save As)");
    request_save_as(s, after);
    return;
  }
  if (write_document(s, s.document.file.path)) do_after(s, after);
}

void request_save_as(WindowState& s, AfterSave after) {
  s.document.after = after;
  open_dialog(s, WindowDocument::Asking::SaveAs,
              {"Save the scene as", "Save", true, s.document.file.suggested_path(), kSceneFiles, {}, refuse_scene_file});
}

void request_open(WindowState& s) {
  if (s.document.modal()) return;
  if (s.commands.dirty()) {
    s.document.after = AfterSave::Open;
    s.document.unsaved_prompt = true;
    return;
  }
  show_open_dialog(s);
}

void request_import(WindowState& s) {
  if (s.document.modal()) return;
  const fs::path where = s.document.file.opened.empty() ? fs::path() : s.document.file.opened.parent_path();
  open_dialog(s, WindowDocument::Asking::Import, {"Import into the scene", "Import", false, where, kReadable, {}, {}});
}

void request_export(WindowState& s) {
  if (s.document.modal()) return;
  const std::size_t n = exported_objects(s.scene).size();
  const bool selection = !selected_entities(s.scene).empty();
  fs::path suggested = s.document.file.suggested_path().replace_extension(".glb");
  open_dialog(s, WindowDocument::Asking::Export,
              {std::string("Export ") + (selection ? "the selection (" : "the scene (") + std::to_string(n) + " objects)",
               "Export", true, suggested, kExportable, {}, refuse_sources(s.scene)});
}

void adopt_saved_sketch(WindowState& s) {
  if (!s.scene.settings.contains("sketch")) return;
  try {
    const CurveNetwork network = parse_curve_network(s.scene.settings["sketch"].dump(), "the scene's sketch");
    Entity shown_in = kNoEntity;
    for (Entity e : s.scene.objects())
      if (const auto* n = s.scene.registry.get<Name>(e); n && n->value == "sketch") shown_in = e;
    s.sketch.adopt(network, shown_in);
    log::info("sketch: the scene's " + std::to_string(network.curves().size()) + " curves (I sketches on)");
  } catch (const std::exception& e) {
    log::warn(std::string("the scene's sketch is not read: ") + e.what());
  }
}

void adopt_recovered(WindowState& s, const Recoverable& r) {
  Scene scene;
  try {
    scene = recover_scene(r);
  } catch (const std::exception& e) {
    fail(s, std::string("could not recover: ") + e.what());
    return;
  }
  Document file;
  file.path = r.info.document;
  file.opened = r.info.opened;
  replace_scene(s, std::move(scene), file);
  s.commands.mark_unsaved();  // it is in no file of the user's
  s.document.recovered = true;
  s.document.adopted = r.folder;
  log::info("recovered the work on " + file.name() + " autosaved at " + r.info.saved_at + "; Ctrl+S saves it");
}

void draw_document_windows(WindowState& s) {
  WindowDocument& d = s.document;
  frame_keys = std::exchange(d.keys, {});
  if (d.offered) draw_recovery_offer(s);
  else if (d.unsaved_prompt) draw_unsaved_prompt(s);
  else if (!d.error.empty()) draw_error(s);
  else if (d.dialog.is_open()) {
    if (const auto chosen = d.dialog.draw(frame_keys)) take_dialog_result(s, *chosen);
    else if (!d.dialog.is_open()) {  // cancelled: whatever waited on it is off
      d.asking = WindowDocument::Asking::Nothing;
      d.after = AfterSave::Nothing;
    }
  }
}

void autosave_if_changed(WindowState& s, double now) {
  WindowDocument& d = s.document;
  if (!d.autosave) return;
  d.autosave->poll();
  if (const std::string error = d.autosave->take_error(); !error.empty()) log::warn(error);
  if (!s.commands.dirty()) {
    if (d.autosave_written && !d.autosave->busy()) drop_autosave(s);  // nothing unsaved is left to keep
    return;
  }
  const std::size_t now_signature = signature(s.scene);
  if (s.commands.revision() == d.autosaved_revision && now_signature == d.autosaved_signature) return;
  if (now - d.autosaved_at < 0.25) return;
  keep_sketch_in_settings(s);
  d.autosave->write(s.scene, {d.file.path, d.file.opened, ""});
  d.autosaved_revision = s.commands.revision();
  d.autosaved_signature = now_signature;
  d.autosaved_at = now;
  d.autosave_written = true;
  if (d.adopted) {  // the recovered work is in this window's autosave once that write is done
    d.autosave->wait();
    if (d.autosave->take_error().empty()) remove_autosave_folder(*std::exchange(d.adopted, std::nullopt));
  }
}

std::string document_title(const WindowState& s) {
  std::string t = "airclay — " + s.document.file.name() + (s.commands.dirty() ? "*" : "");
  if (s.document.recovered) t += " (recovered)";
  t += "   [" + to_string(s.view.stereo.mode) + ", " + to_string(s.view.layout) + "]";
  if (s.commands.can_undo()) t += "   (undo: " + s.commands.undo_name() + ")";
  return t;
}

void end_document(WindowState& s) {
  if (s.document.autosave) s.document.autosave->remove();
}

}  // namespace airclay::app
