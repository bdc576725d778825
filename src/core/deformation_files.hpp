// The deformation survey's files (../shared/data/deformation-survey/, Botsch & Sorkine's benchmark):
// `.sel` gives one label per vertex (0 fixed, 1 free, 2 handle; lines starting with # are comments)
// and `.def` the handle's 4 x 4 transformation, row by row. Also plain vertex index lists. Each reader
// throws InputError with the file and line for anything it cannot read.
#pragma once

#include <filesystem>
#include <vector>

#include "core/math.hpp"

namespace airclay {

std::vector<int> read_vertex_labels(const std::filesystem::path& path);
glm::dmat4 read_handle_transform(const std::filesystem::path& path);
std::vector<int> read_vertex_indices(const std::filesystem::path& path);

}  // namespace airclay
