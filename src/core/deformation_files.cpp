#include "core/deformation_files.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace airclay {
namespace {

// Every number of the file, in order, skipping # comments.
std::vector<double> numbers(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path, "a selection or transform file");
  std::vector<double> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string word;
    while (fields >> word) {
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(x))
        throw InputError(path.string() + ":" + std::to_string(n) + ": '" + word + "' is not a number");
      out.push_back(x);
    }
  }
  return out;
}

std::vector<int> integers(const std::filesystem::path& path) {
  std::vector<int> out;
  for (double x : numbers(path)) {
    if (x != std::floor(x) || x < 0 || x > 2e9) throw InputError(path.string() + ": " + std::to_string(x) + " is not an index");
    out.push_back(int(x));
  }
  return out;
}

}  // namespace

std::vector<int> read_vertex_labels(const std::filesystem::path& path) {
  std::vector<int> labels = integers(path);
  for (int l : labels)
    if (l > 2) throw InputError(path.string() + ": label " + std::to_string(l) + " (0 fixed, 1 free, 2 handle)");
  return labels;
}

glm::dmat4 read_handle_transform(const std::filesystem::path& path) {
  const std::vector<double> x = numbers(path);
  if (x.size() != 16) throw InputError(path.string() + ": " + std::to_string(x.size()) + " numbers, a 4 x 4 matrix has 16");
  glm::dmat4 m(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = x[std::size_t(r * 4 + c)];  // glm is column-major
  return m;
}

std::vector<int> read_vertex_indices(const std::filesystem::path& path) { return integers(path); }

}  // namespace airclay
