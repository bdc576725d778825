// The GPU triangulation covers each polygon exactly once, and the outlines are the true edges.
#include <gtest/gtest.h>

#include "core/mesh_io.hpp"
#include "render/mesh_geometry.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

double triangle_area_sum(const std::vector<Vec3>& p, const std::vector<uint32_t>& tris) {
  double a = 0;
  for (size_t i = 0; i < tris.size(); i += 3) a += 0.5 * OpenMesh::cross(p[tris[i + 1]] - p[tris[i]], p[tris[i + 2]] - p[tris[i]]).norm();
  return a;
}

TEST(Triangulate, ConcaveLShapeIsCoveredExactly) {
  // An L of area 3 whose fan from corner 0 would spill outside.
  const std::vector<Vec3> l = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  const auto tris = triangulate_polygon(l);
  EXPECT_EQ(tris.size(), 3u * 4u);
  EXPECT_NEAR(triangle_area_sum(l, tris), 3.0, 1e-12);
  for (size_t i = 0; i < tris.size(); i += 3) {
    const Vec3 n = OpenMesh::cross(l[tris[i + 1]] - l[tris[i]], l[tris[i + 2]] - l[tris[i]]);
    EXPECT_GT(n[2], 0) << "every triangle keeps the polygon's orientation";
  }
}

TEST(Triangulate, StarPolygon) {
  std::vector<Vec3> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 0.4 : 1.0, a = M_PI * i / 5;
    star.emplace_back(r * std::cos(a), r * std::sin(a), 0);
  }
  const auto tris = triangulate_polygon(star);
  EXPECT_EQ(tris.size(), 3u * 8u);
  double area = 0;
  for (size_t i = 0; i < star.size(); ++i) area += 0.5 * OpenMesh::cross(star[i], star[(i + 1) % star.size()])[2];
  EXPECT_NEAR(triangle_area_sum(star, tris), area, 1e-12);
}

TEST(MeshGeometry, CountsFollowThePolygons) {
  for (const char* name : {"cube_poly.off", "mpi.off", "cow.off"}) {
    const Mesh mesh = read_mesh(test::cgal(name));
    const MeshGeometry g = build_mesh_geometry(mesh);
    size_t triangles = 0;
    for (auto f : mesh.faces()) triangles += mesh.valence(f) - 2;
    EXPECT_EQ(g.triangle_vertices(), 3 * triangles) << name;
    EXPECT_EQ(g.edge_vertices(), 2 * mesh.n_edges()) << name << ": outlines are the mesh's edges, no diagonals";
    EXPECT_EQ(g.point_count(), mesh.n_vertices());
  }
}

}  // namespace
}  // namespace airclay
