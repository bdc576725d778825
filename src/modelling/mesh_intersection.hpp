// The first phase of the Booleans (thesis section 4.4, "intersection detection" and "profile
// reconstruction"): where two polygon meshes cross, as points and the segments between them, chained
// into loops. Every decision is an exact orientation sign (modelling/exact_predicates.hpp), so no two
// tests can disagree; only the points' coordinates are computed in floating point, once per
// edge-face pair and shared by every face that meets there.
//
// Faces stay polygons: an exactly planar face is tested whole (concave ones through a triangulation
// whose diagonals do not count as edges); a non-planar face is split into virtual triangles for this
// phase only, and their diagonals are edges like the real ones. Contacts that are not transversal —
// a vertex on a face, two edges meeting — are decided by a symbolic perturbation (B moved by an
// infinitesimal generic vector). Coplanar faces touching cannot be: a perturbation would leave slivers
// where the pure union has no face. They throw CoplanarContact, and the Booleans then run the
// intersection again in contact mode (IntersectionMode::Contacts) next to modelling/coplanar_contact.hpp.
#pragma once

#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace airclay {

struct IntersectionPoint {
  Vec3 position{0, 0, 0};
  int edge_mesh = 0;  // 0: an edge of A crosses a face of B; 1: an edge of B crosses a face of A
  int edge = -1;      // that mesh's edge index, or n_edges + k for the k-th virtual edge; -1: none
  int face = -1;      // the face of the other mesh it crosses
  // Coplanar contacts only: the edge of the other mesh (1 - edge_mesh) the point also lies inside,
  // and the input vertices of A and B the point is.
  int other_edge = -1;
  std::array<int, 2> vertex{-1, -1};
  // The edge of mesh `side` (0: A, 1: B) the point lies inside, or -1.
  int edge_of(int side) const { return edge_mesh == side ? edge : other_edge; }
};

struct IntersectionSegment {
  int face_a = -1, face_b = -1;  // the faces whose crossing it is; -1 where it is an edge of that mesh
  int from = -1, to = -1;        // point indices
};

// Contact mode: a face of A and a face of B in one plane, overlapping with positive area.
struct CoplanarOverlap {
  int face_a = -1, face_b = -1;
  bool same_orientation = false;  // the faces' normals agree (both solids on one side of the plane)
  std::vector<Vec3> outline;      // the overlap, a convex polygon in the plane
  int axis_i = 0, axis_j = 1;     // the faces' plane seen along its dominant axis (not the outline's:
                                  // a sliver's own normal is rounding noise)
};

// A diagonal of a non-planar face's virtual triangles: edge id n_edges + k of its mesh is the k-th.
struct VirtualEdge {
  int face = -1, from = -1, to = -1;
};

struct MeshIntersection {
  std::vector<IntersectionPoint> points;
  std::vector<IntersectionSegment> segments;
  // Perturbed mode only (contact mode leaves them empty: there the curve may branch at contacts).
  std::vector<std::vector<int>> loops;   // closed chains of point indices (first not repeated)
  std::vector<std::vector<int>> chains;  // open chains: they end where a boundary edge crosses
  std::vector<CoplanarOverlap> overlaps;  // contact mode only
  std::array<std::vector<VirtualEdge>, 2> virtual_edges;  // per mesh: the diagonals points may lie on
};

class DegenerateContact : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Faces of A and B lie in one plane and touch.
class CoplanarContact : public DegenerateContact {
 public:
  using DegenerateContact::DegenerateContact;
};

enum class IntersectionMode {
  Perturbed,  // the default: touching contacts decided by the perturbation, coplanar ones thrown
  // For meshes with coplanar contacts (modelling/coplanar_contact.hpp): the coplanar overlaps are
  // imprinted, and every other contact — a vertex on a face, edges meeting, an edge lying in a face —
  // is a point of the curve named by the input elements it is (no perturbation).
  Contacts,
};

// Called now and then with the fraction of the work done (0 to 1); it may throw to stop the work.
using ProgressTick = std::function<void(double)>;

// A and B in the same space (apply the objects' transforms first). Throws DegenerateContact.
MeshIntersection intersect_meshes(const Mesh& a, const Mesh& b, IntersectionMode mode = IntersectionMode::Perturbed,
                                  const ProgressTick& tick = {});

}  // namespace airclay
