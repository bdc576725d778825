// glTF 2.0 files (.gltf with its buffers embedded or beside it, .glb) in and out, through tinygltf.
// glTF holds triangles only: polygons are written as their surface triangles (core/polygon's rule),
// laid out by the FB_ngon_encoding convention (each polygon a fan from one corner, consecutive fans
// from different corners), so that airclay and other readers that know the convention get the
// polygons back and every other reader gets the same surface. glTF's unit is the metre, airclay's the
// millimetre: positions are read times 1000 and written divided by 1000.
#pragma once

#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/mesh.hpp"

namespace airclay {

struct GltfObject {
  std::string name;
  std::size_t mesh = 0;       // into GltfScene::meshes
  glm::dmat4 transform{1.0};  // object to world, millimetres
  glm::vec3 color{0.8f};      // linear RGB: the material's base colour factor
};

struct GltfScene {
  std::deque<Mesh> meshes;  // a deque: OpenMesh meshes have no move, a vector would copy them as it grows
  std::vector<GltfObject> objects;
  // What was read but left out, one line each (lines and points, cycles of nodes, ...).
  std::vector<std::string> notes;
};

bool is_gltf_path(const std::filesystem::path& path);  // .gltf or .glb, any case

// Reads the default scene (or, without one, every root node): an object for each node with a mesh,
// its primitives' triangles (strips and fans too) in one polygon mesh per glTF mesh, vertices at the
// same position welded (glTF splits them at every seam of normals and texture coordinates, which
// would leave a box six loose squares). Throws InputError with one line naming the file and what is
// wrong: not glTF, a buffer missing, an accessor past its buffer, an index past the vertices, a
// non-finite position, Draco or meshopt compression, no triangles at all.
GltfScene read_gltf(const std::filesystem::path& path);

// Writes the scene atomically: .glb as one binary file, .gltf as one text file with its buffer
// embedded. Objects that share a mesh and a colour share the glTF mesh. Throws InputError.
void write_gltf(const GltfScene& scene, const std::filesystem::path& path);

// All objects' meshes in world coordinates as one mesh (a glTF file read where one mesh is wanted).
Mesh merged_mesh(const GltfScene& scene);

}  // namespace airclay
