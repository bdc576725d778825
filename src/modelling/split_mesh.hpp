// The Booleans' split meshes (internal to modelling/): each mesh's faces cut along the curve into
// polygons over nodes (input vertices and curve points), with each polygon's place with respect to the
// other mesh. Shared by boolean.cpp and contact_triangulation.cpp.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/huge_page_allocator.hpp"
#include "modelling/mesh_intersection.hpp"

namespace airclay::split {

// A vertex of the results: an input vertex of A (side 0) or B (side 1), or a crossing point (side 2).
struct Node {
  int side, index;
  bool operator<(const Node& o) const { return side != o.side ? side < o.side : index < o.index; }
  bool operator==(const Node& o) const = default;
};

// A polygon of the split meshes: its corners (in the input face's orientation) and that face.
struct Polygon {
  std::span<const Node> nodes;
  int face = -1;
};

// Polygons stored flat: one allocation for all their corners, not one per polygon (a large mesh has a
// million faces, each a polygon here).
class PolygonList {
 public:
  void add(const std::vector<Node>& nodes, int face) {
    nodes_.insert(nodes_.end(), nodes.begin(), nodes.end());
    start_.push_back(std::uint32_t(nodes_.size()));
    face_.push_back(face);
  }
  void reserve(std::size_t polygons, std::size_t corners) {
    nodes_.reserve(corners);
    start_.reserve(polygons + 1);
    face_.reserve(polygons);
  }
  std::size_t size() const { return face_.size(); }
  Polygon operator[](std::size_t p) const {
    return {std::span<const Node>(nodes_.data() + start_[p], start_[p + 1] - start_[p]), face_[p]};
  }

 private:
  HugeVector<Node> nodes_;
  HugeVector<std::uint32_t> start_{0};
  HugeVector<int> face_;
};

// Where a polygon of one mesh is with respect to the other mesh.
enum Place : char {
  Outside,
  Inside,
  ContactSame,      // in a coplanar contact whose faces point the same way
  ContactOpposite,  // in a coplanar contact whose faces point opposite ways
};

// One mesh's faces, cut along the curve: the polygons and, for the classification, their patches.
struct SplitMesh {
  PolygonList polygons;
  HugeVector<int> whole;    // per input face: its polygon where it came through unchanged, else -1
  HugeVector<int> patch;    // per polygon
  HugeVector<Place> place;  // per polygon
  // Contact mode: curve inside a face that separates nothing (the other surface touches the face
  // along it without crossing): (segment, face).
  std::vector<std::pair<int, int>> dropped;
};

// The node a curve point is in one mesh's polygons: that mesh's vertex where it is one (coplanar
// contacts), else the point itself.
inline Node node_of(const MeshIntersection& x, int point, int side) {
  const int v = x.points[point].vertex[side];
  return v >= 0 ? Node{side, v} : Node{2, point};
}

// Nodes numbered densely (A's vertices, B's vertices, the crossing points), so an edge is one 64-bit key.
struct NodeIds {
  std::size_t a = 0, b = 0;
  std::uint64_t operator()(const Node& n) const {
    return n.side == 0 ? std::uint64_t(n.index) : n.side == 1 ? a + std::uint64_t(n.index) : a + b + std::uint64_t(n.index);
  }
  std::uint64_t edge(const Node& u, const Node& v) const {
    const std::uint64_t p = (*this)(u), q = (*this)(v);
    return p < q ? p << 32 | q : q << 32 | p;
  }
};

}  // namespace airclay::split
