// Reading and writing meshes (OFF, OBJ, PLY, STL) through OpenMesh's I/O, with a strict scan first
// (mesh_file_scan.hpp) and a check afterwards that OpenMesh read everything the file declares; glTF
// (.gltf, .glb) through core/gltf_io, its objects merged into one mesh in the file's world frame.
#pragma once

#include <filesystem>

#include "core/mesh.hpp"

namespace airclay {

// Reads a mesh, keeping its polygon faces. Throws InputError with one line naming the file and what is
// wrong: missing, empty, truncated or garbage file, non-finite coordinates, face indices past the
// vertex count, faces OpenMesh rejects (complex / non-manifold edges), with how many were dropped.
Mesh read_mesh(const std::filesystem::path& path);
// The same, into an existing mesh (cleared first): OpenMesh meshes have no move assignment, so this
// saves a copy of a large mesh where it is stored in place (a scene's mesh asset).
void read_mesh(const std::filesystem::path& path, Mesh& out);

// Writes a mesh in the format of the path's extension, through a temporary file that is renamed onto
// path, so a failed write never leaves a partial file. Face normals are updated. Throws InputError, also
// for a mesh with a non-finite point (nothing written).
void write_mesh(const Mesh& mesh, const std::filesystem::path& path);
// Throws InputError when write_mesh could not write `path`'s format: for a verb to call before its work.
void check_mesh_output(const std::filesystem::path& path);

}  // namespace airclay
