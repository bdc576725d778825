#include "core/output_paths.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace airclay {
namespace fs = std::filesystem;

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec), cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca.lexically_normal() == cb.lexically_normal();
}

namespace {

// An existing file under folder (the output would replace something the folder holds).
bool inside_folder(const fs::path& output, const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec) || !fs::exists(output, ec) || fs::is_directory(output, ec)) return false;
  const fs::path root = fs::weakly_canonical(folder, ec);
  const fs::path file = fs::weakly_canonical(output, ec);
  const auto [end, _] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  return end == root.end();
}

}  // namespace

void refuse_output_over_inputs(const fs::path& output, const std::vector<fs::path>& inputs, const std::string& option) {
  if (output.empty()) return;
  std::error_code ec;
  if (fs::is_directory(output, ec)) throw InputError(option + " " + output.string() + ": is a folder, not a file to write");
  const fs::path folder = output.has_parent_path() ? output.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec))
    throw InputError(option + " " + output.string() + ": output folder '" + folder.string() + "' does not exist");
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    if (same_file(output, input))
      throw UsageError(option + " " + output.string() + ": is the input " + input.string() +
                       "; airclay never writes over what it reads (choose another output)");
    if (inside_folder(output, input))
      throw UsageError(option + " " + output.string() + ": is a file of the input folder " + input.string() +
                       "; airclay never writes over what it reads (choose another output)");
  }
}

}  // namespace airclay
