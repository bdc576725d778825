#include "core/input_file.hpp"

#include <iterator>

#include "core/error.hpp"

namespace airclay {

std::ifstream open_input_file(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes,
                              std::ios::openmode mode) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // through links: what would be read
  auto fail = [&](const std::string& why) { throw InputError(path.string() + ": " + why); };
  if (!fs::exists(status)) fail("no such file");
  if (fs::is_directory(status)) fail("is a folder, not " + what);
  if (!fs::is_regular_file(status)) fail("is not a regular file (a device, pipe or socket): not read");
  if (const std::uintmax_t bytes = fs::file_size(path, ec); !ec && bytes > max_bytes)
    fail("is " + std::to_string(bytes >> 20) + " MiB, more than the " + std::to_string(max_bytes >> 20) + " MiB " + what +
         " may be");
  std::ifstream in(path, mode | std::ios::in);
  if (!in) fail("cannot open the file for reading");
  return in;
}

std::string read_input_file(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes,
                            std::ios::openmode mode) {
  std::ifstream in = open_input_file(path, what, max_bytes, mode);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace airclay
