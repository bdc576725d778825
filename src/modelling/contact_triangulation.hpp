// Concave and non-planar faces in the Booleans' contact mode (internal to modelling/). The coplanar
// imprint and the contact intersection decide convex planar faces only; a concave planar face or a
// non-planar one near the other mesh is cut into triangles for the contact computation and its pieces
// joined back afterwards, so the results
// keep polygon faces and gain nothing from the cut: the diagonals vanish where the pieces on both
// sides of them end up in the same place, and so do the points where the curve crossed a diagonal
// in a straight line.
#pragma once

#include <map>
#include <set>
#include <vector>

#include "core/mesh.hpp"
#include "core/mesh_checks.hpp"
#include "modelling/mesh_intersection.hpp"
#include "modelling/split_mesh.hpp"

namespace airclay {

// A mesh with some concave or non-planar faces cut into triangles: the same vertices, in the same order; face f of
// the input is face f here (its first triangle, where it was cut), the other triangles come after.
struct TriangulatedCopy {
  Mesh mesh;
  std::vector<int> origin;         // per face of `mesh`: the input face it is (part of)
  std::vector<char> diagonal;      // per edge of `mesh`: lies inside one input face
  std::map<int, int> first_corner;  // per input face that was cut: its first corner
  std::set<int> non_planar;         // the cut input faces that are visibly non-planar
  int cut_faces = 0;               // how many input faces were cut
};

// Cuts every exactly planar, non-convex face of `mesh` whose bounding box meets `near` into triangles
// (ear clipping decided by exact orientations), and every visibly non-planar one (corners off its
// plane by more than 1e-10 of its size) into the fan from its first corner: its virtual triangles,
// which may lie in another face's plane (2026-12-17; such a contact was refused before). A face that
// cannot be cut (it touches itself, or its fan folds) stays whole. cut_faces is 0 where nothing
// needed cutting; then `mesh` is left empty.
TriangulatedCopy triangulate_for_contact_mode(const Mesh& mesh, const Bounds& near);

// Joins the polygons of one split mesh (`side`: 0 for A, 1 for B) that are pieces of one cut input
// face, in the same place, and meet along a diagonal, as long as each join is one simple polygon (a
// join that would make a polygon with a hole keeps that diagonal as its bridge). A polygon that is a
// whole input face again gets the face's corners in the face's order. A non-planar face's pieces are
// joined only where the curve cut none of its triangles: else each stays inside its triangle, planar,
// as the perturbed path cuts such a face along its diagonals.
void join_diagonal_pieces(split::SplitMesh& m, int side, const TriangulatedCopy& copy, const MeshIntersection& x);

// Per curve point: it lies inside a diagonal of a copy (and is no input vertex), so a result where it
// has only two neighbours, in line, does not need it.
std::vector<char> points_on_diagonals(const MeshIntersection& x, const TriangulatedCopy* copies[2]);

// Takes out of the result's faces (vertex indices into `mesh`) each vertex flagged removable that has
// two neighbours in line with it, where every face it leaves keeps three corners.
void remove_straight_vertices(std::vector<std::vector<int>>& faces, const std::vector<char>& removable, const Mesh& mesh);

}  // namespace airclay
