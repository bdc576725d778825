// A closed quad mesh of about the requested face count (a torus), for benchmarks at sizes no sample
// mesh has.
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
  return mesh;
}

}  // namespace airclay::bench
