// Outputs never replace inputs: every verb checks the paths it will write against the files it reads
// before doing any work, so `airclay render cube.obj -o cube.obj` is refused instead of turning the
// mesh into PNG bytes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace airclay {

// True when a and b name one file: the same inode where both exist (symbolic and hard links
// included), else the same path once made absolute, normalised and resolved as far as it exists.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws UsageError, one line naming the option, when output is one of the inputs, or an existing file
// inside an input that is a folder (a recording: its frames and logs are inputs too); InputError when
// output is a folder or its folder does not exist - before any work, not after it.
void refuse_output_over_inputs(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs,
                               const std::string& option = "-o");

}  // namespace airclay
