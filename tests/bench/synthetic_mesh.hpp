// Synthetic meshes for benchmarks and tests at sizes and shapes no sample mesh has.
#pragma once

#include <cmath>

#include "core/mesh.hpp"

namespace airclay::bench {

inline Mesh quad_torus(std::size_t faces, double major = 100, double minor = 30) {
  const std::size_t nv = std::max<std::size_t>(3, std::size_t(std::sqrt(double(faces) / 4)));
  const std::size_t nu = std::max<std::size_t>(3, faces / nv);
  Mesh mesh;
  std::vector<Mesh::VertexHandle> v(nu * nv);
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv, r = major + minor * std::cos(b);
      v[i * nv + j] = mesh.add_vertex(Vec3(r * std::cos(a), minor * std::sin(b), -r * std::sin(a)));
    }
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      const std::size_t i1 = (i + 1) % nu, j1 = (j + 1) % nv;
      mesh.add_face(v[i * nv + j], v[i1 * nv + j], v[i1 * nv + j1], v[i * nv + j1]);
    }
  mesh.update_normals();
  return mesh;
}

// A flat n x n quad grid in the plane y = 0 spanning [-size/2, size/2] in x and z, normals up.
inline Mesh quad_grid(std::size_t n, double size) {
  Mesh mesh;
  std::vector<Mesh::VertexHandle> v((n + 1) * (n + 1));
  for (std::size_t i = 0; i <= n; ++i)
    for (std::size_t j = 0; j <= n; ++j)
      v[i * (n + 1) + j] = mesh.add_vertex(Vec3(size * (double(j) / n - 0.5), 0, size * (double(i) / n - 0.5)));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t a = i * (n + 1) + j;
      // Counter-clockwise seen from above (+y), so the normals point up.
      mesh.add_face(v[a], v[a + n + 1], v[a + n + 2], v[a + 1]);
    }
  mesh.update_normals();
  return mesh;
}

}  // namespace airclay::bench
