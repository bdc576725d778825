// Autosave and recovery. A running window writes its scene into a folder of its own under
// $XDG_STATE_HOME/airclay/autosave/ (else ~/.local/state/airclay/autosave/), named by its process
// (id and start time): scene.json, the meshes that differ from their files (each written once per
// change), and session.json (the document the work belongs to, and when). Every file goes through a
// temporary and a rename, meshes before the scene that names them, so a crash mid-write leaves the
// write before it whole. A clean exit removes the folder; one whose process is gone is what a crash
// left, and the next start offers it back.
#pragma once

#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace airclay {

// Where the autosave folders live; empty when neither XDG_STATE_HOME nor HOME is set.
std::filesystem::path autosave_root();

struct AutosaveInfo {
  std::filesystem::path document;  // the scene file the work belongs to; empty: not saved as one yet
  std::filesystem::path opened;    // what it was opened from (a scene, a mesh, a glTF file)
  std::string saved_at;            // local time of the write, "YYYY-MM-DD HH:MM:SS"
};

class AutosaveSlot {
 public:
  explicit AutosaveSlot(std::filesystem::path root);  // this process's folder under root, made on the first write
  ~AutosaveSlot();  // lets a write under way finish
  AutosaveSlot(const AutosaveSlot&) = delete;
  AutosaveSlot& operator=(const AutosaveSlot&) = delete;

  // Writes the scene in the background, one write at a time: what is asked for while one runs is
  // written after it (the newest scene only). The meshes to write are copied here, on the calling
  // thread; the files are written on another.
  void write(const Scene& scene, AutosaveInfo info);
  void poll();  // starts a write that waits; call now and then (once a frame)
  void wait();  // until nothing is written or waits
  bool busy() const;
  // The last failed write's reason, once (an autosave that cannot write says so, it does not stop).
  std::string take_error();
  void remove();  // waits, then removes the folder (a clean exit; the work is saved or discarded)
  const std::filesystem::path& folder() const { return folder_; }

 private:
  struct Job;
  void start(std::shared_ptr<Job> job);
  void finished(const std::string& failed);

  std::filesystem::path folder_;
  // Each changed mesh's file in the folder, by mesh (kept while it is the same mesh at that revision).
  struct Written {
    std::weak_ptr<MeshAsset> mesh;
    std::uint64_t revision = 0;
    std::string file;
  };
  std::map<const MeshAsset*, Written> written_;
  std::uint64_t next_file_ = 0;
  std::future<std::string> running_;  // its error, empty on success
  std::shared_ptr<Job> waiting_;
  std::string error_;
};

struct Recoverable {
  std::filesystem::path folder;
  AutosaveInfo info;
};

// The folders left by airclay processes that are gone, newest first. `except` is a folder to leave out
// (this process's own).
std::vector<Recoverable> find_recoverable(const std::filesystem::path& root, const std::filesystem::path& except = {});

// The scene a folder holds, its meshes detached from the folder's files (so that removing the folder
// loses nothing: they are written anew wherever the scene is saved). Throws InputError.
Scene recover_scene(const Recoverable& recoverable);

void remove_autosave_folder(const std::filesystem::path& folder);

}  // namespace airclay
