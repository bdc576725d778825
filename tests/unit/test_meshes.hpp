// Meshes the Boolean tests build from CGAL's samples: moved copies and the unit quad cube.
#pragma once

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/mesh_io.hpp"
#include "unit/test_paths.hpp"

namespace airclay::test {

inline Mesh transformed(Mesh m, const glm::dmat4& t) {
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    const glm::dvec4 q = t * glm::dvec4(p[0], p[1], p[2], 1.0);
    m.set_point(v, Vec3(q.x, q.y, q.z));
  }
  m.update_normals();
  return m;
}

// The unit cube [0, 1]^3 (moved by offset) from CGAL's quad cube ([-1, 1]^3).
inline Mesh unit_cube(glm::dvec3 offset = glm::dvec3(0.0)) {
  return transformed(read_mesh(cgal("cube_quad.off")),
                     glm::translate(glm::dmat4(1.0), offset + glm::dvec3(0.5)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.5)));
}

// Two cubes of side `size` placed face to face and turned together by a general rotation: the
// placements the turned side-by-side tests share (a fixed sequence, so both see the same ones).
struct FlushTurnedPlacement {
  glm::dvec3 offset;  // of the second cube: components 0, size/2 or size, one of them size
  double angle;
  glm::dvec3 axis;
};
inline std::vector<FlushTurnedPlacement> flush_turned_placements(int count, double size) {
  std::uint32_t seed = 99;
  auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
  std::vector<FlushTurnedPlacement> out(static_cast<std::size_t>(count));
  for (auto& p : out) {
    for (int k = 0; k < 3; ++k) p.offset[k] = 0.5 * size * double(next() % 3);
    p.offset[next() % 3] = size;  // face to face along one axis
    p.angle = 0.1 + 0.05 * double(next() % 20);
    p.axis = glm::normalize(glm::dvec3(double(next() % 5) - 2, double(next() % 5) - 2, 1.0));
  }
  return out;
}

// The paths of mcut's benchmark pair i (src-mesh i, cut-mesh i), or nothing where the data lacks it.
inline std::optional<std::array<std::filesystem::path, 2>> mcut_pair(int i) {
  char a[64], b[64];
  std::snprintf(a, sizeof a, "boolean/mcut-benchmarks/src-mesh%03d.off", i);
  std::snprintf(b, sizeof b, "boolean/mcut-benchmarks/cut-mesh%03d.off", i);
  std::array<std::filesystem::path, 2> paths{shared(a), shared(b)};
  if (!std::filesystem::exists(paths[0]) || !std::filesystem::exists(paths[1])) return std::nullopt;
  return paths;
}

}  // namespace airclay::test
