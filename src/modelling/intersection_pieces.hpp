// The faces of a mesh as the Booleans' intersection sees them (internal to modelling/): planar
// pieces — a whole face when it is exactly planar, else its virtual triangles, whose diagonals are
// edges of their own — cut lazily, only for faces near the other mesh.
#pragma once

#include <array>
#include <map>
#include <utility>
#include <vector>

#include "core/huge_page_allocator.hpp"
#include "core/mesh.hpp"
#include "core/mesh_checks.hpp"
#include "modelling/mesh_intersection.hpp"

namespace airclay::intersection {

// A planar part of a face: the whole face when it is exactly planar, else one virtual triangle.
struct Piece {
  int face = -1;
  std::vector<int> corners;              // vertex indices in order
  std::vector<int> side_edges;           // side k (corners[k] -> corners[k+1]): its edge id
  std::vector<std::array<int, 3>> triangles;  // for the inside test, indices into corners
  std::array<int, 3> base{0, 1, 2};      // three non-collinear corners spanning the plane
  Bounds box;
  bool whole_face = true;  // false: a virtual triangle of a non-planar face
  bool convex = true;
  bool is_side(int u, int v) const {
    const int n = int(corners.size());
    return (u + 1) % n == v || (v + 1) % n == u;
  }
};

// A mesh as the intersection sees it. Faces are cut into pieces only when a face of the other mesh
// comes near them: most of a large mesh is never looked at.
struct Prepared {
  HugeVector<Vec3> points;
  std::vector<Piece> pieces;
  HugeVector<std::vector<int>> face_pieces;
  HugeVector<char> face_ready;
  HugeVector<std::array<int, 2>> edges;  // every edge id's two vertices (real, then virtual)
  std::map<std::pair<int, int>, int> virtual_edges;
  std::vector<int> virtual_faces;  // per virtual edge, in id order: the face it is a diagonal of
};

// The virtual edges, for the intersection's output (MeshIntersection::virtual_edges).
std::vector<VirtualEdge> virtual_edges_of(const Prepared& m, int real_edges);

Prepared prepare(const Mesh& mesh);
// Cuts face f into its pieces (once).
void prepare_face(Prepared& m, const Mesh& mesh, int face);
// A piece's plane normal, from its spanning corners (floating point: used for directions only).
Vec3 piece_normal(const Prepared& m, const Piece& p);
// The coordinate plane a piece is projected on for 2D tests: the one its normal is most along.
std::pair<int, int> projection_axes(const Prepared& m, const Piece& p);
// Where the line p q crosses the plane through b0, b1, b2, computed in long double.
Vec3 plane_crossing(const Vec3& b0, const Vec3& b1, const Vec3& b2, const Vec3& p, const Vec3& q);

}  // namespace airclay::intersection
