// Building a mesh's faces from a list of polygons in one pass. OpenMesh's add_face searches each
// corner's fan for the edges it joins and relinks them, face by face; a mesh assembled from a
// million polygons (a Boolean's result, a sketch's surface) spends most of its time there. Here the
// edges are paired through a table of each vertex's outgoing corners instead, the faces, edges and
// boundaries are written once, and the normals computed on all cores.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/huge_page_allocator.hpp"
#include "core/mesh.hpp"

namespace airclay {

// Polygons as one flat list of vertex indices and where each polygon starts.
class PolygonFaces {
 public:
  void add(std::span<const int> corners) {
    corners_.insert(corners_.end(), corners.begin(), corners.end());
    start_.push_back(std::uint32_t(corners_.size()));
  }
  void reserve(std::size_t faces, std::size_t corners) {
    corners_.reserve(corners);
    start_.reserve(faces + 1);
  }
  std::size_t size() const { return start_.size() - 1; }
  std::size_t corner_count() const { return corners_.size(); }
  std::span<const int> operator[](std::size_t f) const {
    return {corners_.data() + start_[f], corners_.data() + start_[f + 1]};
  }
  const HugeVector<int>& corners() const { return corners_; }  // all polygons' corners, in order

 private:
  HugeVector<int> corners_;
  HugeVector<std::uint32_t> start_{0};
};

// OpenMesh reports rejected faces and unreadable files on its own streams; airclay reports them
// itself, in one line. Called before any reading or one-by-one adding of faces.
void silence_openmesh_messages();

// A mesh's faces as polygons (its vertex indices, in each face's order).
PolygonFaces polygon_faces_of(const Mesh& mesh);

// Reserves room for this many vertices and asks the kernel to back their large property arrays
// (points, normals, status flags) with huge pages, so that filling them faults once per 2 MiB, not
// once per 4 KiB (on a virtual machine a fault costs microseconds). The edges and faces are reserved
// so by add_polygon_faces, once it has paired the corners and freed its tables: a caller reserving
// them first would hold both at once (at a million faces, about 8 bytes a corner more at the peak).
void reserve_vertices_on_huge_pages(Mesh& mesh, std::size_t vertices);

enum class FacesAdded {
  InOnePass,  // a manifold: built in one pass
  OneByOne,   // not one (a vertex where fans meet, ...): add_face took every face
  SomeRefused,  // add_face refused some (an edge used twice the same way, a malformed polygon)
};

// Adds the polygons as out's faces over its vertices and updates the face and vertex normals. In one
// pass where out has no faces yet and the polygons make a manifold (every edge used at most once each
// way, every vertex's faces one fan); otherwise one by one with add_face, which may refuse some:
// then out holds the faces it took.
FacesAdded add_polygon_faces(Mesh& out, const PolygonFaces& faces);
// The same, the polygons handed over: freed as soon as the connectivity is written, before the
// normals (a Boolean builds four results side by side, each holding its list until then).
FacesAdded add_polygon_faces(Mesh& out, PolygonFaces&& faces);

}  // namespace airclay
