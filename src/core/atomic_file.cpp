#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <system_error>

#include "core/error.hpp"

namespace airclay {
namespace {

namespace fs = std::filesystem;

// The temporaries being written, for the signal handler to remove: fixed slots of fixed size, claimed
// and released atomically, read by the handler without locks or allocation.
constexpr std::size_t kSlots = 32, kPathBytes = 4096;
struct Slot {
  std::atomic<bool> used{false};   // claimed by a write
  std::atomic<bool> ready{false};  // its path is complete
  char path[kPathBytes] = {};
};
std::array<Slot, kSlots> slots;
constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_temporaries_and_reraise(int number) {
  for (Slot& s : slots)
    if (s.ready.load()) ::unlink(s.path);
  ::signal(number, SIG_DFL);
  ::raise(number);
}

// Our handler where a signal still has the default one (a program's own handler is left alone).
void install_cleanup_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int number : kSignals) {
      struct sigaction old {};
      if (::sigaction(number, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction now {};
      now.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&now.sa_mask);
      ::sigaction(number, &now, nullptr);
    }
  });
}

// A temporary's registration for the signal handler, released when the write is over.
class Registered {
 public:
  explicit Registered(const fs::path& path) {
    const std::string text = path.string();
    if (text.size() >= kPathBytes) return;
    for (Slot& s : slots) {
      bool expected = false;
      if (!s.used.load() && s.used.compare_exchange_strong(expected, true)) {
        // Claimed, filled, then shown to the handler.
        std::memcpy(s.path, text.c_str(), text.size() + 1);
        s.ready.store(true);
        slot_ = &s;
        return;
      }
    }
  }
  ~Registered() {
    if (!slot_) return;
    slot_->ready.store(false);
    slot_->used.store(false);
  }
  Registered(const Registered&) = delete;
  Registered& operator=(const Registered&) = delete;

 private:
  Slot* slot_ = nullptr;
};

// ".<stem>.airclay-<pid>-": what our temporaries for `target` start with (then random hex, the extension).
std::string temporary_prefix(const fs::path& target) {
  std::string prefix(".");
  prefix += target.stem().string();
  prefix += ".airclay-";
  return prefix;
}

// Temporaries for `target` left by runs that were killed (their process is gone).
void remove_stale_temporaries(const fs::path& dir, const fs::path& target) {
  const std::string prefix = temporary_prefix(target), extension = target.extension().string();
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0 || name.size() < prefix.size() + extension.size() ||
        name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
      continue;
    char* end_of_pid = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end_of_pid, 10);
    if (pid <= 0 || *end_of_pid != '-') continue;
    if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

// A new, empty temporary beside `target`, made with O_EXCL and O_NOFOLLOW under a random name: a file
// or link planted in the folder is never opened, and a name cannot be guessed ahead.
fs::path make_temporary(const fs::path& dir, const fs::path& target) {
  static std::mt19937_64 rng(std::random_device{}());
  static std::mutex rng_mutex;
  for (int attempt = 0; attempt < 16; ++attempt) {
    std::uint64_t random = 0;
    {
      const std::lock_guard lock(rng_mutex);
      random = rng();
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(random));
    const fs::path tmp = dir / (temporary_prefix(target) + std::to_string(::getpid()) + "-" + hex + target.extension().string());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return tmp;
    }
    if (errno != EEXIST)
      throw InputError(target.string() + ": cannot write in '" + dir.string() + "' (" + std::strerror(errno) + ")");
  }
  throw InputError(target.string() + ": no temporary file could be made in '" + dir.string() + "'");
}

}  // namespace

void write_atomically(const std::filesystem::path& target,
                      const std::function<bool(const std::filesystem::path& tmp)>& write) {
  std::error_code ec;
  // A symlink is written through: the file it names is replaced, the link kept.
  fs::path final = target;
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    final = fs::weakly_canonical(target, ec);
    if (ec) throw InputError(target.string() + ": the link cannot be followed (" + ec.message() + ")");
  }
  const fs::file_status status = fs::status(final, ec);
  if (fs::is_directory(status)) throw InputError(target.string() + ": is a folder, not a file to write");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    // A device or a pipe (/dev/null, /dev/stdout) is written into, never replaced by a file.
    if (!write(final)) throw InputError(target.string() + ": could not write into it");
    return;
  }
  const fs::path dir = final.has_parent_path() ? final.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw InputError(target.string() + ": output folder '" + dir.string() + "' does not exist");
  install_cleanup_once();
  remove_stale_temporaries(dir, final);
  const fs::path tmp = make_temporary(dir, final);
  const Registered registered(tmp);
  bool ok = false;
  try {
    ok = write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  if (!ok) {
    fs::remove(tmp, ec);
    throw InputError(target.string() + ": could not write the file");
  }
  // A file replaced keeps its permissions; a new one has the umask's.
  if (fs::is_regular_file(status)) fs::permissions(tmp, status.permissions(), ec);
  fs::rename(tmp, final, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw InputError(target.string() + ": could not move the written file into place (" + why + ")");
  }
}

void write_text_atomically(const std::filesystem::path& target, const std::string& text) {
  write_atomically(target, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp);
    out << text;
    out.close();
    return !out.fail();
  });
}

}  // namespace airclay
