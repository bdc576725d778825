// A strict first reading of a mesh file, before OpenMesh's lax readers see it (see
// ../shared/environment.md: they report success on garbage, truncated files and unexpected headers).
// The scan states what the file declares and rejects what is malformed with the file and line. OFF and
// OBJ files and binary STL it parses whole (points and faces), so OpenMesh's readers never see them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <filesystem>
#include <optional>
#include <array>
#include <vector>

#include "core/mesh_build.hpp"

namespace airclay {

enum class MeshFormat { Off, Obj, Ply, Stl };

struct DeclaredContent {
  MeshFormat format = MeshFormat::Off;
  std::optional<std::size_t> vertices;  // unknown for STL (its vertices are merged on reading)
  std::size_t faces = 0;
  // The vertex coordinates in full double precision, in file order, where the scan parsed them
  // (OFF, OBJ; OpenMesh's text readers would parse single-precision floats).
  std::vector<std::array<double, 3>> points;
  PolygonFaces polygons;  // the faces, where the scan parsed them (OFF, OBJ, binary STL)
  std::vector<std::string> notes;  // what the scan let pass but a user should hear (trailing bytes)
};

// The largest mesh file read (it is read whole into memory first): 4 GiB.
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(4) << 30;

// The format named by the path's extension (case-insensitive); throws InputError if it is none we read.
MeshFormat mesh_format_from_path(const std::filesystem::path& path);

// Reads the whole file and checks it: exists, not empty, right magic, counts consistent with the data,
// every coordinate finite, every face index inside the vertex list. Throws InputError naming the file
// and, where it applies, the line.
DeclaredContent scan_mesh_file(const std::filesystem::path& path);

}  // namespace airclay
