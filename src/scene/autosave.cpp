#include "scene/autosave.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/json_text.hpp"
#include "core/error.hpp"
#include "core/mesh_io.hpp"
#include "scene/scene_file.hpp"

namespace airclay {
namespace {

namespace fs = std::filesystem;
constexpr const char* kScene = "scene.json";
constexpr const char* kSession = "session.json";

// A process's start time (clock ticks after boot, /proc/PID/stat's 22nd field): with the id it names
// one process, not a later one that was given the same id. Empty where /proc does not tell.
std::string start_time_of(const std::string& pid) {
  std::ifstream in("/proc/" + pid + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), {});
  const std::size_t name_end = stat.rfind(')');
  if (name_end == std::string::npos) return "";
  std::istringstream fields(stat.substr(name_end + 2));
  std::string field;
  for (int k = 3; k <= 22 && fields >> field; ++k)
    if (k == 22) return field;
  return "";
}

std::string this_process() {
  const std::string pid = std::to_string(::getpid());
  return pid + "-" + start_time_of(pid);
}

bool process_alive(const std::string& slot_name) {
  const std::size_t dash = slot_name.find('-');
  if (dash == std::string::npos) return false;
  const std::string pid = slot_name.substr(0, dash);
  const std::string started = start_time_of(pid);
  return !started.empty() && started == slot_name.substr(dash + 1);
}

std::string local_time_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
  return text;
}

nlohmann::json to_json(const AutosaveInfo& info) {
  return {{"document", info.document.string()}, {"opened", info.opened.string()}, {"saved_at", info.saved_at}};
}

}  // namespace

fs::path autosave_root() {
  if (const char* state = std::getenv("XDG_STATE_HOME"); state && *state) return fs::path(state) / "airclay" / "autosave";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".local" / "state" / "airclay" / "autosave";
  return {};
}

// One write: the scene as it was (its meshes shared), copies of the meshes to write and their files.
struct AutosaveSlot::Job {
  Scene scene;
  AutosaveInfo info;
  std::map<const MeshAsset*, std::pair<Mesh, std::string>> meshes;  // to write: a copy, its file
  std::map<const MeshAsset*, std::string> file_of;  // every changed mesh of the scene: its file
  std::set<std::string> files;                     // those files
};

AutosaveSlot::AutosaveSlot(fs::path root) : folder_(root.empty() ? fs::path() : root / this_process()) {}

AutosaveSlot::~AutosaveSlot() {
  if (running_.valid()) running_.wait();
}

void AutosaveSlot::write(const Scene& scene, AutosaveInfo info) {
  if (folder_.empty()) return;
  auto job = std::make_shared<Job>();
  job->scene = scene;
  info.saved_at = local_time_now();
  job->info = std::move(info);
  for (Entity e : scene.objects()) {
    const auto* m = scene.registry.get<MeshComponent>(e);
    if (!m || !m->asset || m->asset->matches_source()) continue;
    Written& w = written_[m->asset.get()];
    if (w.mesh.lock() != m->asset || w.revision != m->asset->revision || w.file.empty()) {
      w = {m->asset, m->asset->revision, "mesh-" + std::to_string(next_file_++) + ".off"};
      job->meshes.try_emplace(m->asset.get(), m->asset->mesh, w.file);
    }
    job->file_of[m->asset.get()] = w.file;
    job->files.insert(w.file);
  }
  // Files of meshes no longer in the scene are forgotten (their files go after the next write).
  std::erase_if(written_, [](const auto& entry) { return entry.second.mesh.expired(); });
  // An older scene still waiting is replaced by this one; the meshes it was to write that this one
  // still names go with it.
  if (waiting_) {
    for (auto& [asset, mesh] : waiting_->meshes)
      if (job->files.count(mesh.second)) job->meshes.try_emplace(asset, std::move(mesh));
    waiting_.reset();
  }
  if (running_.valid() && running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    waiting_ = job;
    return;
  }
  start(job);
}

void AutosaveSlot::finished(const std::string& failed) {
  if (failed.empty()) return;
  error_ = failed;
  written_.clear();  // what that write was to leave may be missing: the next one writes every mesh
}

void AutosaveSlot::start(std::shared_ptr<Job> job) {
  if (running_.valid()) finished(running_.get());
  running_ = std::async(std::launch::async, [folder = folder_, job]() -> std::string {
    try {
      fs::create_directories(folder);
      for (const auto& [asset, mesh] : job->meshes) write_mesh(mesh.first, folder / mesh.second);
      save_scene(job->scene, folder / kScene, [&](const MeshAssetPtr& mesh, const std::string&) {
        const auto it = job->file_of.find(mesh.get());
        if (it == job->file_of.end()) throw std::logic_error("autosave: a changed mesh without its file");
        return it->second;
      });
      write_text_atomically(folder / kSession, to_json(job->info).dump(2) + "\n");
      // The mesh files this scene does not name are left from earlier writes.
      for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("mesh-", 0) == 0 && !job->files.count(name)) fs::remove(entry.path());
      }
      return "";
    } catch (const std::exception& e) {
      return std::string("autosave into ") + folder.string() + " failed: " + e.what();
    }
  });
}

void AutosaveSlot::poll() {
  if (!running_.valid() || running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  finished(running_.get());
  if (waiting_) start(std::exchange(waiting_, nullptr));
}

void AutosaveSlot::wait() {
  while (busy()) {
    if (running_.valid()) running_.wait();
    poll();
  }
}

bool AutosaveSlot::busy() const {
  return waiting_ || (running_.valid() && running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready);
}

std::string AutosaveSlot::take_error() {
  poll();
  return std::exchange(error_, "");
}

void AutosaveSlot::remove() {
  waiting_.reset();
  if (running_.valid()) running_.get();
  written_.clear();
  if (!folder_.empty()) remove_autosave_folder(folder_);
}

std::vector<Recoverable> find_recoverable(const fs::path& root, const fs::path& except) {
  std::vector<Recoverable> out;
  std::error_code ec;
  if (root.empty() || !fs::is_directory(root, ec)) return out;
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    const fs::path folder = entry.path();
    if (!entry.is_directory(ec) || folder == except || process_alive(folder.filename().string())) continue;
    if (!fs::exists(folder / kScene, ec)) continue;  // it crashed before its first write was whole
    Recoverable r{folder, {}};
    try {
      std::ifstream in(folder / kSession);
      const nlohmann::json j = parse_json(in, (folder / kSession).string());
      r.info.document = j.value("document", "");
      r.info.opened = j.value("opened", "");
      r.info.saved_at = j.value("saved_at", "");
    } catch (const std::exception&) {
      r.info.saved_at = "an unknown time";
    }
    out.push_back(r);
  }
  std::sort(out.begin(), out.end(), [](const Recoverable& a, const Recoverable& b) { return a.info.saved_at > b.info.saved_at; });
  return out;
}

Scene recover_scene(const Recoverable& recoverable) {
  Scene scene = load_scene(recoverable.folder / kScene);
  const fs::path folder = fs::weakly_canonical(recoverable.folder);
  for (Entity e : scene.objects())
    if (auto* m = scene.registry.get<MeshComponent>(e); m && m->asset && fs::weakly_canonical(m->asset->source).parent_path() == folder)
      m->asset->source.clear();  // it is the autosave's copy, not a file of the user's
  return scene;
}

void remove_autosave_folder(const fs::path& folder) {
  std::error_code ec;
  fs::remove_all(folder, ec);
}

}  // namespace airclay
