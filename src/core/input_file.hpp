// Opening a file a reader reads: a regular file of a bounded size, or one line saying why not. A
// device, pipe or socket (a symbolic link to /dev/zero too) is never read: it has no end to wait for.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace airclay {

constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t(1) << 30;  // JSON, recordings, selections

// The file open for reading, or InputError naming the path: missing, a folder ("is a folder, not
// <what>"), not a regular file, more than `max_bytes`, or not readable.
std::ifstream open_input_file(const std::filesystem::path& path, const std::string& what,
                              std::uintmax_t max_bytes = kMaxTextFileBytes, std::ios::openmode mode = std::ios::in);

// The whole file, through open_input_file.
std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            std::uintmax_t max_bytes = kMaxTextFileBytes, std::ios::openmode mode = std::ios::in);

}  // namespace airclay
