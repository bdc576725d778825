// The components a scene object carries. Meshes are shared (several objects may show one mesh) and
// carry a revision counter so the renderer re-uploads only meshes that changed.
#pragma once

#include <algorithm>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "core/math.hpp"
#include "core/mesh.hpp"
#include "core/mesh_checks.hpp"
#include "modelling/vertex_selection.hpp"

namespace airclay {

struct MeshAsset {
  Mesh mesh;
  std::uint64_t revision = 0;          // bump after every change to mesh
  std::filesystem::path source;        // file it was read from, empty if made in the session
  std::uint64_t source_revision = 0;   // revision that matches the source file
  bool matches_source() const { return !source.empty() && revision == source_revision; }
};
using MeshAssetPtr = std::shared_ptr<MeshAsset>;

struct Transform {
  glm::dvec3 translation{0.0};                // mm
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};    // unit quaternion (w, x, y, z)
  glm::dvec3 scale{1.0};
  glm::dmat4 matrix() const;
  bool operator==(const Transform&) const = default;
};

struct MeshComponent {
  MeshAssetPtr asset;
};

struct Material {
  glm::vec3 color{0.8f, 0.8f, 0.8f};  // linear RGB in [0, 1]
};

// Bounds of the mesh in object space, kept current by the bounds system.
struct LocalBounds {
  Bounds box;
  std::uint64_t revision = ~0ull;  // mesh revision the box was computed for
};

struct Name {
  std::string value;
};

// Tag: the object is selected.
struct Selected {};

// Vertices of the object's mesh picked by a local selection tool (drawn highlighted). Edits that keep
// the connectivity (patch transforms, sculpting) keep the indices valid; a command that changes it (a
// cut) clears the selection in the same undo step.
struct SelectedVertices {
  VertexSelection vertices;
};

// The regions of the elastic deformation (thesis section 4.3): F stays put (drawn red), the handle H
// is moved by the hand (drawn blue); the vertices between follow. Indices of the object's mesh, like
// SelectedVertices; both sorted, disjoint. The vertex count of the mesh they were made on tells them
// apart from a mesh whose connectivity changed since (a cut), where the indices mean other vertices.
// Several handles, each dragged on its own: handle_group[k] numbers the handle of handle[k] (0, 1, ...);
// empty: one handle.
struct DeformationRegions {
  VertexSelection fixed, handle;
  std::size_t vertex_count = 0;
  std::vector<int> handle_group;
  int handle_count() const { return handle_group.empty() ? (handle.empty() ? 0 : 1) : *std::max_element(handle_group.begin(), handle_group.end()) + 1; }
  bool operator==(const DeformationRegions&) const = default;
};

}  // namespace airclay
