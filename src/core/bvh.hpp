// A bounding volume hierarchy over the faces of a mesh: ray casts (picking), closest points
// (snapping, selection) and box queries (Boolean candidate pairs). Polygons are indexed through a fan
// of triangles from their first vertex; every answer names the original face.
//
// The BVH copies the points it needs, so it stays valid while the mesh lives on or changes (rebuild it
// after a change). Build: object-median splits on the longest axis, O(n log n).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/huge_page_allocator.hpp"
#include "core/mesh.hpp"
#include "core/mesh_checks.hpp"

namespace airclay {

struct Ray {
  Vec3 origin{0, 0, 0};
  Vec3 direction{0, 0, -1};  // need not be unit length; t is measured in units of direction
  double t_min = 0;
  double t_max = std::numeric_limits<double>::infinity();
};

struct RayHit {
  Mesh::FaceHandle face;
  double t = 0;
  Vec3 point{0, 0, 0};
};

struct ClosestPoint {
  Mesh::FaceHandle face;
  Vec3 point{0, 0, 0};
  double distance = 0;
};

class FaceBvh {
 public:
  explicit FaceBvh(const Mesh& mesh);

  // Nearest hit along the ray within [t_min, t_max], or none.
  std::optional<RayHit> ray_cast(const Ray& ray) const;
  // Nearest point of the surface to p, or none for a mesh without faces.
  std::optional<ClosestPoint> closest_point(const Vec3& p) const;
  // Faces whose triangles' bounding boxes overlap the box (each face once, ascending index).
  std::vector<Mesh::FaceHandle> faces_in_box(const Bounds& box) const;

  std::size_t triangle_count() const { return triangles_.size(); }
  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Triangle {
    std::uint32_t a, b, c, face;
  };
  // Boxes in single precision, rounded outwards, so a node is 32 bytes; triangle tests stay in double.
  struct Node {
    float min[3], max[3];
    std::uint32_t first = 0;  // leaf: first triangle; inner: left child (right is left + 1)
    std::uint32_t count = 0;  // triangles in a leaf, 0 for inner nodes
  };

  void build();

  template <class T>
  using Array = std::vector<T, HugePageAllocator<T>>;
  Array<Vec3> points_;
  Array<Triangle> triangles_;
  Array<Node> nodes_;
};

}  // namespace airclay
