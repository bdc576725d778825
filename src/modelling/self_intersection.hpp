// Whether a mesh crosses itself (two faces meeting other than at the edges and corners they share):
// the Booleans' inputs must not, or their results carry the crossings along. Faces are tested as
// the triangles of a fan from their first corner, with CGAL's exact self-intersection test.
#pragma once

#include <future>
#include <optional>
#include <utility>

#include "core/mesh.hpp"

namespace airclay {

// Two faces that cross each other, or none.
std::optional<std::pair<int, int>> find_self_intersection(const Mesh& mesh);

// Both inputs of a Boolean checked beside it (the CLI and the window do this): each mesh on a thread
// of its own, started at construction; the meshes must outlive the check.
class SelfCrossingCheck {
 public:
  struct Crossing {
    int mesh;                  // 0: the first mesh, 1: the second
    std::pair<int, int> faces;
  };
  SelfCrossingCheck(const Mesh& a, const Mesh& b);
  // Waits for both; the first mesh's crossing where both cross themselves. Once only.
  std::optional<Crossing> get();

 private:
  std::future<std::optional<std::pair<int, int>>> checks_[2];
};

}  // namespace airclay
