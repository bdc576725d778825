// Booleans on polygon meshes (thesis section 4.4, table 4.2): A ∪ B, A ∩ B, A \ B and B \ A from one
// computation. The crossing curve (modelling/mesh_intersection.hpp) is inserted into the faces it
// crosses, which are split along it into polygons — untouched faces come out unchanged, nothing is
// triangulated; each patch between curves is classified inside or outside the other mesh by its
// generalised winding number (so open meshes work too); the results are assembled from the patches,
// sharing the curve's points.
//
// Coplanar contacts are imprinted (modelling/coplanar_contact.hpp) and their polygons kept or dropped
// by orientation: the pure union of the thesis (figure 4.12). Refused (DegenerateContact): tangent
// contacts, results that would not be manifold (two boxes sharing only an edge).
#pragma once

#include <utility>

#include "modelling/mesh_intersection.hpp"

namespace airclay {

enum class BooleanOp { Union, Intersection, AMinusB, BMinusA };
const char* to_string(BooleanOp op);

struct BooleanResults {
  Mesh union_of, intersection, a_minus_b, b_minus_a;
  const Mesh& get(BooleanOp op) const;
  Mesh& get(BooleanOp op) { return const_cast<Mesh&>(std::as_const(*this).get(op)); }
};

BooleanResults boolean_all(const Mesh& a, const Mesh& b);
// One result: the same curve, splitting and classification, one assembly.
Mesh boolean(const Mesh& a, const Mesh& b, BooleanOp op);

// The generalised winding number of the mesh's surface around p (1 inside a closed, outward mesh).
double winding_number(const Mesh& mesh, const Vec3& p);

}  // namespace airclay
