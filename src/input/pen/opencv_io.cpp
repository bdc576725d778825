#include "input/pen/opencv_io.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <vector>

namespace airclay::opencv_io {
namespace {

constexpr const char* kModule = "libairclay_opencv_io.so";

// Beside the running binary first (an installed or built airclay), then the build's own folder (the
// test binaries live elsewhere in the build tree). Loaded once and never unloaded: its cameras'
// code lives there.
const Table* load() {
  std::vector<std::filesystem::path> places;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back(exe.parent_path() / kModule);
  places.push_back(std::filesystem::path(AIRCLAY_MODULE_DIR) / kModule);
  std::string why;
  for (const std::filesystem::path& p : places) {
    void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      why += std::string(why.empty() ? "" : "; ") + dlerror();
      continue;
    }
    using Get = const Table* (*)();
    if (auto get = reinterpret_cast<Get>(dlsym(handle, "airclay_opencv_io_table"))) return get();
    why += (why.empty() ? "" : "; ") + p.string() + " has no table";
  }
  throw ModuleMissing("OpenCV's image files and cameras could not be loaded (" + why + ")");
}

const Table& table() {
  static std::mutex mutex;
  static const Table* loaded = nullptr;
  const std::lock_guard lock(mutex);
  if (!loaded) {
    // OpenCV reads its bound on an image's pixels when imgcodecs loads: 64 Mpx (8192 x 8192, far above
    // any camera's), not its default of a gigapixel - two small PNGs declaring 30000 x 30000 decoded
    // for two minutes to an out-of-memory. A bound the user set is kept.
    ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "67108864", 0);
    loaded = load();  // a failure throws and is tried again on the next call
  }
  return *loaded;
}

}  // namespace

cv::Mat read_image(const std::filesystem::path& file, int flags) { return table().read_image(file.string(), flags); }

bool write_image(const std::filesystem::path& file, const cv::Mat& image) { return table().write_image(file.string(), image); }

std::unique_ptr<Camera> open_camera(const std::string& name) { return std::unique_ptr<Camera>(table().open_camera(name)); }

}  // namespace airclay::opencv_io
