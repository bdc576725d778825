// Figure 4.14 against the peer: the union of two quad cylinders out of phase, subdivided five times
// by Catmull-Clark, made once by airclay's Boolean (faces kept as polygons) and once by CGAL's
// corefinement (which triangulates). Triangles around the junction become extraordinary vertices, and
// the subdivided surface ripples there: its total absolute Gaussian curvature near the junction is
// higher. With AIRCLAY_FIGURE_DIR set, the four meshes are written there for rendering (docs/).
#include <gtest/gtest.h>

#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/boolean.hpp"
#include "modelling/curvature.hpp"
#include "modelling/subdivision.hpp"
#include "peer/cgal_mesh.hpp"

namespace airclay {
namespace {

// A quad cylinder of radius 1 about the axis `along` (0: x, 2: z), from -length/2 to length/2, with
// `around` quads round and `rings` along, closed by two `around`-gons; turned by `phase` about its axis.
Mesh quad_cylinder(int along, int around, int rings, double length, double phase) {
  Mesh m;
  const int u = (along + 1) % 3, w = (along + 2) % 3;
  std::vector<std::vector<Mesh::VertexHandle>> ring(rings + 1);
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k < around; ++k) {
      const double a = phase + 2 * M_PI * k / around;
      Vec3 p(0, 0, 0);
      p[along] = -length / 2 + length * r / rings;
      p[u] = std::cos(a);
      p[w] = std::sin(a);
      ring[r].push_back(m.add_vertex(p));
    }
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < around; ++k) {
      const int k1 = (k + 1) % around;
      m.add_face(ring[r][k], ring[r][k1], ring[r + 1][k1], ring[r + 1][k]);
    }
  std::vector<Mesh::VertexHandle> cap(ring[rings].begin(), ring[rings].end());
  m.add_face(cap);
  cap.assign(ring[0].rbegin(), ring[0].rend());
  m.add_face(cap);
  m.update_normals();
  return m;
}

struct Junction {
  double absolute_curvature = 0;  // sum of |angle defect| of the vertices near the junction
  std::size_t vertices = 0;
};

// Near the junction: close to both cylinders' surfaces (radius 1 about the z axis and about the x axis).
Junction junction(const Mesh& m) {
  const std::vector<double> d = angle_defects(m);
  Junction j;
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    const double rz = std::hypot(p[0], p[1]), rx = std::hypot(p[1], p[2]);
    if (std::abs(rz - 1) < 0.25 && std::abs(rx - 1) < 0.25) {
      j.absolute_curvature += std::abs(d[v.idx()]);
      ++j.vertices;
    }
  }
  return j;
}

std::size_t extraordinary_vertices(const Mesh& m) {
  std::size_t n = 0;
  for (auto v : m.vertices()) n += m.valence(v) != 4;
  return n;
}

TEST(Figure414, ThePolygonUnionSubdividesSmootherThanTheTriangulatedOne) {
  const int around = 24;
  const Mesh a = quad_cylinder(2, around, 8, 4.0, 0.0);
  const Mesh b = quad_cylinder(0, around, 8, 4.0, M_PI / around);  // out of phase by half a quad
  const Mesh ours = boolean(a, b, BooleanOp::Union);
  peer::CgalMesh ca = peer::to_cgal(a, true), cb = peer::to_cgal(b, true), cu;
  ASSERT_TRUE(CGAL::Polygon_mesh_processing::corefine_and_compute_union(ca, cb, cu));
  const Mesh theirs = peer::from_cgal(cu);
  EXPECT_NEAR(mesh_stats(ours).volume, mesh_stats(theirs).volume, 1e-6 * mesh_stats(ours).volume);
  const Mesh ours5 = subdivide_catmull_clark(ours, {5}), theirs5 = subdivide_catmull_clark(theirs, {5});
  const Junction jo = junction(ours5), jt = junction(theirs5);
  std::cout << "union faces: airclay " << ours.n_faces() << ", CGAL " << theirs.n_faces()
            << "; extraordinary vertices: airclay " << extraordinary_vertices(ours) << ", CGAL "
            << extraordinary_vertices(theirs) << "\n"
            << "after 5 levels, sum |K dA| near the junction: airclay " << jo.absolute_curvature << " ("
            << jo.vertices << " vertices), CGAL " << jt.absolute_curvature << " (" << jt.vertices << " vertices)\n";
  EXPECT_LT(extraordinary_vertices(ours), extraordinary_vertices(theirs));
  EXPECT_LT(jo.absolute_curvature, jt.absolute_curvature);
  if (const char* dir = std::getenv("AIRCLAY_FIGURE_DIR")) {
    const std::filesystem::path out(dir);
    std::filesystem::create_directories(out);
    write_mesh(ours, out / "union_airclay.off");
    write_mesh(theirs, out / "union_cgal.off");
    write_mesh(ours5, out / "union_airclay_5.off");
    write_mesh(theirs5, out / "union_cgal_5.off");
  }
}

}  // namespace
}  // namespace airclay
