// Booleans on polygon meshes (thesis section 4.4, table 4.2): A ∪ B, A ∩ B, A \ B and B \ A from one
// computation. The crossing curve (modelling/mesh_intersection.hpp) is inserted into the faces it
// crosses, which are split along it into polygons — untouched faces come out unchanged, nothing is
// triangulated; each patch between curves is classified inside or outside the other mesh by its
// generalised winding number (so open meshes work too); the results are assembled from the patches,
// sharing the curve's points.
//
// Coplanar contacts are imprinted (modelling/coplanar_contact.hpp) and their polygons kept or dropped
// by orientation: the pure union of the thesis (figure 4.12). A result that cannot be a manifold (two
// boxes sharing only an edge) is refused, as CGAL does: boolean() throws DegenerateContact,
// boolean_all() names it in `errors` and makes the others. So is a result of two closed inputs that
// came out open (nearly coplanar faces whose points a rounding apart could not be placed): a guard.
#pragma once

#include <array>
#include <atomic>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "modelling/mesh_intersection.hpp"

namespace airclay {

enum class BooleanOp { Union, Intersection, AMinusB, BMinusA };
inline constexpr BooleanOp kBooleanOps[] = {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::AMinusB,
                                            BooleanOp::BMinusA};
const char* to_string(BooleanOp op);

struct BooleanResults {
  Mesh union_of, intersection, a_minus_b, b_minus_a;
  std::array<std::string, 4> errors;  // by BooleanOp: why that result could not be made, or empty
  const Mesh& get(BooleanOp op) const;
  Mesh& get(BooleanOp op) { return const_cast<Mesh&>(std::as_const(*this).get(op)); }
  bool made(BooleanOp op) const { return errors[int(op)].empty(); }
};

// Progress of a Boolean running on another thread: the fraction done, and a request to stop (the work
// then ends at its next check by throwing BooleanCancelled).
struct BooleanProgress {
  std::atomic<double> fraction{0.0};
  std::atomic<bool> cancel{false};
};

class BooleanCancelled : public std::runtime_error {
 public:
  BooleanCancelled() : std::runtime_error("the Boolean was cancelled") {}
};

// An input that is closed but turned inside out (its faces look inwards: its volume is negative)
// bounds no solid: inside it the winding number is -1, and every result would be wrong or refused as
// not a manifold. Refused before any work; `mesh` is 0 for A, 1 for B.
class InsideOutInput : public InputError {
 public:
  InsideOutInput(int mesh, double volume);
  // "closed but turned inside out (...)": after a name ("A is ...", "cube.off is ...").
  std::string detail;
  int mesh;

 private:
  InsideOutInput(int mesh, std::string detail);
};

// Throws DegenerateContact where no result can be made (the meshes' contact is not handled), and
// InsideOutInput before anything for an input turned inside out.
BooleanResults boolean_all(const Mesh& a, const Mesh& b, BooleanProgress* progress = nullptr);
// One result: the same curve, splitting and classification, one assembly.
Mesh boolean(const Mesh& a, const Mesh& b, BooleanOp op, BooleanProgress* progress = nullptr);

// The generalised winding number of the mesh's surface around p (1 inside a closed, outward mesh).
double winding_number(const Mesh& mesh, const Vec3& p);

}  // namespace airclay
