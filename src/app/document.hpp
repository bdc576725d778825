// The file a window's scene belongs to: where Save writes, what the title calls it, where Save As
// proposes to go, and whether a save may write a given path at all (nothing airclay ships, nothing
// read-only, only scene files). No window code: the tests check the rules directly.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace airclay::app {

struct Document {
  // The scene file Save writes; empty while the scene is in no scene file yet (made from a mesh or a
  // glTF file, recovered from an autosave whose document was untitled).
  std::filesystem::path path;
  // What the scene was opened from (a scene, a mesh, a glTF file); empty for a new scene.
  std::filesystem::path opened;

  // The name in the title: the scene file's, else "<mesh file> (not saved as a scene)", else "untitled".
  std::string name() const;
  // Where Save As proposes to write: the scene file, else "<stem>.json" beside the file the scene
  // came from, else "untitled.json" in the current folder; moved to the current folder where that
  // place may not be written.
  std::filesystem::path suggested_path() const;
};

// A document for what `airclay run` opened: a scene file is its own document, anything else a new
// scene that has not been saved.
Document document_for(const std::filesystem::path& opened);

// The folders airclay ships files in (its assets and config, and $AIRCLAY_ASSETS when set).
std::vector<std::filesystem::path> shipped_folders();
bool is_shipped(const std::filesystem::path& path);

// Why a scene may not be saved to path, in a few words ("it is shipped with airclay", "the folder
// ... is read-only", ...); empty when it may.
std::string why_not_saveable(const std::filesystem::path& path);

// Recent files, most recent first, from the user config's "recent" section (at most 10, those that
// still exist); remember() puts one in front and writes the config.
std::vector<std::filesystem::path> recent_files();
void remember_recent_file(const std::filesystem::path& path);

}  // namespace airclay::app
