#include "modelling/face_frame.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/polygon.hpp"
#include "modelling/tolerance_grid.hpp"

namespace airclay {

std::optional<FaceFrame> largest_faces_frame(const Mesh& m) {
  // Newell normals: twice the face's area, along its normal.
  Vec3 first(0, 0, 0);
  for (auto f : m.faces())
    if (const Vec3 n = newell_normal(m, f); n.sqrnorm() > first.sqrnorm()) first = n;
  if (!(first.sqrnorm() > 0) || !std::isfinite(first.sqrnorm())) return std::nullopt;
  first.normalize();
  Vec3 second(0, 0, 0);
  for (auto f : m.faces()) {
    const Vec3 n = newell_normal(m, f);
    const double length = n.norm();
    if (length > second.norm() && std::abs(OpenMesh::dot(n, first)) < 1e-6 * length) second = n;
  }
  if (second.sqrnorm() == 0) {  // no face at right angles: any perpendicular
    const int k = dominant_axis(first);
    Vec3 e(0, 0, 0);
    e[(k + 1) % 3] = 1;
    second = OpenMesh::cross(first, e);
  }
  second -= first * OpenMesh::dot(second, first);
  second.normalize();
  FaceFrame frame{{first, second, OpenMesh::cross(first, second)}};
  // Already the coordinate axes (in some order and sign): nothing to turn.
  bool axes = true;
  for (const Vec3& a : frame.axis) axes = axes && std::abs(a.max_abs() - 1.0) < 1e-12;
  if (axes) return std::nullopt;
  return frame;
}

Mesh into_frame(const Mesh& m, const FaceFrame& frame) {
  Mesh out = m;
  for (auto v : out.vertices()) out.set_point(v, frame.into(m.point(v)));
  out.update_normals();
  return out;
}

void out_of_frame(Mesh& result, const FaceFrame& frame, const Mesh& a, const Mesh& b, double tolerance) {
  if (!(tolerance > 0)) {  // nothing was snapped: every point is turned back
    for (auto v : result.vertices()) result.set_point(v, frame.out_of(result.point(v)));
    result.update_normals();
    return;
  }
  // An input vertex within the tolerance of a result vertex is in a neighbouring cell.
  struct Input {
    Vec3 in_frame, original;
    int mesh;
  };
  std::unordered_map<GridCell, std::vector<Input>, GridCellHash> cells;
  cells.reserve(a.n_vertices() + b.n_vertices());
  for (int side = 0; side < 2; ++side) {
    const Mesh& m = side == 0 ? a : b;
    for (auto v : m.vertices()) {
      const Vec3 q = frame.into(m.point(v));
      cells[grid_cell(q, tolerance)].push_back({q, m.point(v), side});
    }
  }
  for (auto v : result.vertices()) {
    const Vec3 q = result.point(v);
    const Input* found = nullptr;  // A's where both meshes have a vertex there
    for_each_neighbour_cell(grid_cell(q, tolerance), [&](const GridCell& n) {
      auto it = cells.find(n);
      if (it == cells.end()) return;
      for (const Input& in : it->second)
        if ((in.in_frame - q).max_abs() <= tolerance && (!found || in.mesh < found->mesh)) found = &in;
    });
    result.set_point(v, found ? found->original : frame.out_of(q));
  }
  result.update_normals();
}

}  // namespace airclay
