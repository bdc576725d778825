// Outputs written safely: the temporary made exclusively under a name nobody can plant ahead, removed
// when the run is killed (and left-overs of killed runs cleaned up), a symlink written through, a
// device written into and never replaced, a folder refused; messages that carry file text escaped and
// cut; JSON nested too deep refused by its file.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_text.hpp"
#include "core/message_text.hpp"
#include "test_paths.hpp"

namespace airclay {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t temporaries_in(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().find(".airclay-") != std::string::npos;
  return n;
}

fs::path fresh(const std::string& name) {
  const fs::path dir = test::output_dir(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SafeWrite, ASymlinkIsWrittenThroughAndKept) {
  const fs::path dir = fresh("safe_write_symlink");
  std::ofstream(dir / "real.txt") << "old";
  fs::create_symlink(dir / "real.txt", dir / "link.txt");
  write_text_atomically(dir / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(read(dir / "real.txt"), "new");
  EXPECT_EQ(temporaries_in(dir), 0u);
}

TEST(SafeWrite, AFolderIsRefusedAndADeviceIsWrittenIntoNotReplaced) {
  const fs::path dir = fresh("safe_write_folder");
  fs::create_directories(dir / "out.off");
  try {
    write_text_atomically(dir / "out.off", "x");
    FAIL() << "a folder was written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(dir / "out.off"));
  write_text_atomically("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // A link to a device: written into the device, the link kept.
  fs::create_symlink("/dev/null", dir / "null.txt");
  write_text_atomically(dir / "null.txt", "discarded");
  EXPECT_TRUE(fs::is_symlink(dir / "null.txt"));
}

TEST(SafeWrite, APlantedFileAtEveryOldNameIsNeverTouched) {
  // The old temporary names were predictable (".<stem>.tmp<pid>-<n><ext>"): links planted there made a
  // write overwrite their targets. The new names are random and made with O_EXCL | O_NOFOLLOW.
  const fs::path dir = fresh("safe_write_planted");
  std::ofstream(dir / "victim.txt") << "precious";
  for (int n = 0; n < 8; ++n)
    fs::create_symlink(dir / "victim.txt", dir / (".out.tmp" + std::to_string(::getpid()) + "-" + std::to_string(n) + ".txt"));
  for (int i = 0; i < 8; ++i) write_text_atomically(dir / "out.txt", "result " + std::to_string(i));
  EXPECT_EQ(read(dir / "victim.txt"), "precious");
  EXPECT_EQ(read(dir / "out.txt"), "result 7");
}

TEST(SafeWrite, AKilledWriteLeavesNoTemporaryAndStaleOnesAreRemoved) {
  const fs::path dir = fresh("safe_write_killed");
  std::ofstream(dir / "out.txt") << "before";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    write_atomically(dir / "out.txt", [](const fs::path& tmp) {
      std::ofstream(tmp) << "half";
      ::raise(SIGTERM);  // killed mid-write
      return true;
    });
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_EQ(temporaries_in(dir), 0u) << "the handler removed the temporary";
  EXPECT_EQ(read(dir / "out.txt"), "before");

  // A left-over of a run killed with SIGKILL (no handler runs): removed by the next write of that file;
  // one of a run still going (this process) is left alone.
  const fs::path stale = dir / (".out.airclay-" + std::to_string(child) + "-00ff00ff00ff00ff.txt");
  const fs::path live = dir / (".out.airclay-" + std::to_string(::getpid()) + "-0123456789abcdef.txt");
  std::ofstream(stale) << "stale";
  std::ofstream(live) << "live";
  write_text_atomically(dir / "out.txt", "after");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_EQ(read(dir / "out.txt"), "after");
}

TEST(SafeWrite, AReplacedFileKeepsItsPermissions) {
  const fs::path dir = fresh("safe_write_permissions");
  std::ofstream(dir / "out.txt") << "x";
  fs::permissions(dir / "out.txt", fs::perms::owner_read | fs::perms::owner_write);
  write_text_atomically(dir / "out.txt", "y");
  EXPECT_EQ(fs::status(dir / "out.txt").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
}

TEST(Messages, ControlCharactersAreEscapedAndLongTextCut) {
  EXPECT_EQ(printable("a\x1b[31mred\nb\t\x7f"), "a\\x1b[31mred\\nb\\t\\x7f");
  EXPECT_EQ(printable("naïve"), "naïve") << "UTF-8 kept";
  const std::string cut = printable(std::string(2'000'000, 'x'), 400);
  EXPECT_EQ(cut.size(), 400u + std::string(" ... (1999600 more bytes)").size());
}

TEST(JsonText, NestedTooDeepIsAnErrorNamingTheFileNotACrash) {
  const std::string deep = std::string(1'000'000, '[') + std::string(1'000'000, ']');
  try {
    parse_json(deep, "curves.json");
    FAIL() << "a million levels were parsed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "curves.json: nested deeper than 64 levels");
  }
  const std::string ok = std::string(60, '[') + std::string(60, ']');
  EXPECT_TRUE(parse_json(ok, "ok.json").is_array());
  for (const char* bad : {"{\"a\": 1e400}", "{\"a\": ", "nul"}) {
    try {
      parse_json(std::string(bad), "scene.json");
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("scene.json: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace airclay
