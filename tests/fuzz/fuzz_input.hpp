// What the harnesses share: each writes the bytes libFuzzer gives it to the file a reader opens, in a
// folder of its own process, and takes InputError (the CLI's one-line message) as the only good way for
// a bad file to end. Any other exception, a crash, a sanitizer report or a hang past libFuzzer's
// timeout is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace airclay::fuzz {

inline const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    const auto f = std::filesystem::temp_directory_path() / ("airclay_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(f);
    return f;
  }();
  return folder;
}

inline std::filesystem::path write_input(const std::string& name, std::string_view bytes) {
  const std::filesystem::path file = scratch_folder() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  return file;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `read`: a bad file may end it with InputError, anything else it throws is left to libFuzzer as
// a finding.
template <class Read>
void read_or_refuse(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

// One input holding several files (a recording's), cut at each line "--": the parts in order, as many
// as `parts` (the last keeps any further cuts), missing ones empty.
inline std::vector<std::string_view> split_files(std::string_view bytes, std::size_t parts) {
  std::vector<std::string_view> out;
  while (out.size() + 1 < parts) {
    const auto cut = bytes.find("\n--\n");
    if (cut == std::string_view::npos) break;
    out.push_back(bytes.substr(0, cut + 1));
    bytes.remove_prefix(cut + 4);
  }
  out.push_back(bytes);
  out.resize(parts);
  return out;
}

}  // namespace airclay::fuzz
