// A mesh's own frame, read off its flat faces: for a Boolean its files leave undecided.
//
// Two models placed flush and turned together by a general rotation (boxes side by side, a part on a
// base) arrive with their shared faces a rounding off coplanar: no coordinate snap finds them, since
// the rounding is along a normal that is no axis. Turned back into a frame whose axes are the normals of
// A's largest faces, those faces are axis planes again to a rounding, the snap makes both meshes' faces
// there exactly coplanar, and the exact machinery decides the contact. What is decided there is
// carried back: every result vertex that is an input vertex gets its input coordinates to the bit, the
// new ones (crossing points) are turned back.
#pragma once

#include <array>
#include <optional>

#include "core/mesh.hpp"

namespace airclay {

struct FaceFrame {
  std::array<Vec3, 3> axis;  // orthonormal, right-handed
  Vec3 into(const Vec3& p) const { return {OpenMesh::dot(axis[0], p), OpenMesh::dot(axis[1], p), OpenMesh::dot(axis[2], p)}; }
  Vec3 out_of(const Vec3& q) const { return axis[0] * q[0] + axis[1] * q[1] + axis[2] * q[2]; }
};

// The normal of the mesh's largest face, then of its largest face at right angles to that (within
// 1e-6; any perpendicular where there is none), and their cross product. Nothing where the mesh has no
// face with an area, or where that frame is the coordinate axes already (a turn would gain nothing).
std::optional<FaceFrame> largest_faces_frame(const Mesh& m);

// The mesh with every point taken into the frame.
Mesh into_frame(const Mesh& m, const FaceFrame& frame);

// A result made in the frame, carried back: a vertex within `tolerance` (in every coordinate) of an
// input vertex taken into the frame gets that input vertex's own coordinates (A's first where both
// meshes have one there), any other is turned back.
void out_of_frame(Mesh& result, const FaceFrame& frame, const Mesh& a, const Mesh& b, double tolerance);

}  // namespace airclay
