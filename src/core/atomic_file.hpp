// Writes that never leave a partial output: write to a temporary file beside the target, then rename.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace airclay {

// Calls write(tmp) with a temporary path in the target's folder that keeps the target's extension (so
// extension-driven writers pick the right format), then renames it onto target. If write throws or
// returns false the temporary is removed and the target is untouched. Throws InputError on failure.
// The temporary is made with O_EXCL | O_NOFOLLOW under a random name (".<stem>.airclay-<pid>-<hex><ext>"),
// removed on SIGINT, SIGTERM and SIGHUP (where the program has not handled them itself), and ones left
// by killed runs are removed. A symlink at target is written through (the file it names replaced, the
// link kept); a device or pipe is written into, never replaced; a folder is refused.
void write_atomically(const std::filesystem::path& target,
                      const std::function<bool(const std::filesystem::path& tmp)>& write);

// The same for a text: written, flushed and closed before the rename, each step checked.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace airclay
