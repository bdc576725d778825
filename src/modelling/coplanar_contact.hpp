// Coplanar contacts for the Booleans (thesis figure 4.12, the "pure union"): where a face of A and a
// face of B lie in one plane and overlap, the overlap is imprinted into both — its outline becomes
// curve, split into the faces like the crossing curve — and the overlap's polygons are contact
// polygons, which the Booleans keep or drop by the two faces' orientations instead of by a winding
// number (which is ½ there).
//
// Decisions are exact orientation signs on input points (modelling/exact_predicates.hpp); only the
// points where an edge of A crosses an edge of B in the plane are computed, for the output. Handled:
// planar convex faces overlapping in any way (identical, one inside the other, partly), and identical
// faces of any shape. A coplanar overlap of a concave or non-planar face that is not identical to the
// other throws DegenerateContact (the Booleans cut concave planar faces into triangles before contact
// mode: modelling/contact_triangulation.hpp).
#pragma once

#include <vector>

#include "modelling/mesh_intersection.hpp"

namespace airclay {

// The overlaps' outlines as curve: points (with the input vertices and edges they are, or lie on)
// and segments, each to be split into one mesh's face (the other side's face is -1: there the
// segment runs along an edge already), and the overlaps. Outline pieces shared by two overlaps in one
// face are not curve: they are inside the contact.
MeshIntersection find_coplanar_contacts(const Mesh& a, const Mesh& b);

// The whole intersection in contact mode: the coplanar imprint, then every other pair of faces near
// each other cut exactly, each point named by the input elements it is (intersect_meshes with
// IntersectionMode::Contacts).
MeshIntersection intersect_with_contacts(const Mesh& a, const Mesh& b, const ProgressTick& tick = {});

// Whether p (a point of the overlap's plane) lies inside the outline or on it: for telling which of a
// split face's polygons are contact polygons, from a point well inside the polygon (floating point).
// A point on the outline counts: the outline's sides that are curve bound polygons, so a polygon's
// inside meets only those sides the contact has inside it (two overlaps side by side).
bool inside_outline(const CoplanarOverlap& overlap, const Vec3& p);

}  // namespace airclay
