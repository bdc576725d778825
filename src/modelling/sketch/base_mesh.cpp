#include "modelling/sketch/base_mesh.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>

#include "core/error.hpp"
#include "modelling/sketch/polyline.hpp"
#include "modelling/sketch/triquadrify.hpp"

namespace airclay {
namespace {

std::vector<int> reversed(std::vector<int> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

std::vector<int> slice(const std::vector<int>& v, std::size_t from, std::size_t to) {
  return std::vector<int>(v.begin() + long(from), v.begin() + long(to) + 1);
}

class Builder {
 public:
  Builder(BaseMesh& mesh) : mesh_(mesh) {}

  int vertex(const glm::dvec3& p, bool on_curve) {
    mesh_.positions.push_back(p);
    mesh_.on_curve.push_back(on_curve);
    return int(mesh_.positions.size()) - 1;
  }

  // A grid of quads inside four boundaries of n + 1 vertices each: bottom from corner 00 to 10,
  // right from 10 to 11, top from 01 to 11, left from 00 to 01. Interior points by the discrete
  // bilinearly blended Coons patch.
  // A corner marked `split` (00, 10, 11, 01) has its quad cut into two triangles from it: a reflex
  // corner of the face then has twice the faces, and Catmull-Clark's limit beside it, which
  // folded over with one quad per piece there, stays one sheet.
  void grid(const std::vector<int>& bottom, const std::vector<int>& right, const std::vector<int>& top,
            const std::vector<int>& left, int face, std::array<bool, 4> split = {}) {
    const int n = int(bottom.size()) - 1;
    auto p = [&](int i) { return mesh_.positions[std::size_t(i)]; };
    const glm::dvec3 c00 = p(bottom[0]), c10 = p(bottom[std::size_t(n)]), c01 = p(top[0]), c11 = p(top[std::size_t(n)]);
    std::vector<std::vector<int>> index(std::size_t(n + 1), std::vector<int>(std::size_t(n + 1), -1));
    for (int i = 0; i <= n; ++i) {
      index[std::size_t(i)][0] = bottom[std::size_t(i)];
      index[std::size_t(i)][std::size_t(n)] = top[std::size_t(i)];
      index[0][std::size_t(i)] = left[std::size_t(i)];
      index[std::size_t(n)][std::size_t(i)] = right[std::size_t(i)];
    }
    for (int i = 1; i < n; ++i)
      for (int j = 1; j < n; ++j) {
        const double u = double(i) / n, v = double(j) / n;
        const glm::dvec3 q = (1 - v) * p(bottom[std::size_t(i)]) + v * p(top[std::size_t(i)]) + (1 - u) * p(left[std::size_t(j)]) +
                             u * p(right[std::size_t(j)]) -
                             ((1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + (1 - u) * v * c01 + u * v * c11);
        index[std::size_t(i)][std::size_t(j)] = vertex(q, false);
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const std::array<int, 4> quad{index[std::size_t(i)][std::size_t(j)], index[std::size_t(i + 1)][std::size_t(j)],
                                      index[std::size_t(i + 1)][std::size_t(j + 1)], index[std::size_t(i)][std::size_t(j + 1)]};
        // Which of the quad's corners is a split corner of the grid, if any.
        int at = -1;
        if (i == 0 && j == 0 && split[0]) at = 0;
        if (i == n - 1 && j == 0 && split[1]) at = 1;
        if (i == n - 1 && j == n - 1 && split[2]) at = 2;
        if (i == 0 && j == n - 1 && split[3]) at = 3;
        if (at < 0) {
          mesh_.faces.push_back({quad[0], quad[1], quad[2], quad[3]});
          mesh_.face_of_quad.push_back(face);
          continue;
        }
        const auto corner = [&](int k) { return quad[std::size_t((at + k) % 4)]; };
        mesh_.faces.push_back({corner(0), corner(1), corner(2)});
        mesh_.faces.push_back({corner(0), corner(2), corner(3)});
        mesh_.face_of_quad.push_back(face);
        mesh_.face_of_quad.push_back(face);
      }
  }

  // One quad per side around a centre: corner, the side's midpoint, the centre, the previous side's
  // midpoint (the sides of an even number of segments each, alike).
  void around_centre(const std::vector<std::vector<int>>& sides, int face, std::array<bool, 4> split = {}) {
    const std::size_t k = sides.size(), segments = sides[0].size() - 1, half = segments / 2;
    glm::dvec3 centre(0.0);
    for (const auto& side : sides) centre += mesh_.positions[std::size_t(side[half])];
    const int c = vertex(centre / double(k), false);
    std::vector<std::vector<int>> spokes;
    for (const auto& side : sides) spokes.push_back(line(side[half], c, int(half)));
    for (std::size_t s = 0; s < k; ++s) {
      const std::size_t prev = (s + k - 1) % k;
      grid(slice(sides[s], 0, half), spokes[s], spokes[prev], reversed(slice(sides[prev], half, segments)), face,
           {s < split.size() && split[s], false, false, false});
    }
  }

  // n + 1 vertices on the straight line from vertex a to vertex b, the ends being a and b.
  std::vector<int> line(int a, int b, int n) {
    std::vector<int> out{a};
    const glm::dvec3 pa = mesh_.positions[std::size_t(a)], pb = mesh_.positions[std::size_t(b)];
    for (int k = 1; k < n; ++k) out.push_back(vertex(pa + (pb - pa) * (double(k) / n), false));
    out.push_back(b);
    return out;
  }

 private:
  BaseMesh& mesh_;
};

}  // namespace

BaseMesh build_base_mesh(const CurveNetwork& network, const std::vector<NetworkFace>& faces, int segments) {
  if (segments < 2 || segments % 2 != 0) throw InputError("the base mesh needs an even number of segments per curve, 2 or more");
  BaseMesh mesh;
  Builder builder(mesh);
  std::vector<int> node_vertex(network.nodes().size(), -1);
  mesh.curves.resize(network.curves().size());
  auto node = [&](int n) {
    if (node_vertex[std::size_t(n)] < 0) node_vertex[std::size_t(n)] = builder.vertex(network.nodes()[std::size_t(n)], true);
    return node_vertex[std::size_t(n)];
  };
  auto samples = [&](int c) -> const std::vector<int>& {
    CurveSamples& s = mesh.curves[std::size_t(c)];
    if (s.vertices.empty()) {
      const NetworkCurve& curve = network.curve(c);
      const double length = polyline_length(curve.points);
      for (int k = 0; k <= segments; ++k) {
        s.along.push_back(length * k / segments);
        s.vertices.push_back(k == 0 ? node(curve.from) : k == segments ? node(curve.to)
                                    : builder.vertex(polyline_point(curve.points, s.along.back()), true));
      }
    }
    return s.vertices;
  };
  // The curves' samples first, so each face's own vertices come in one run.
  for (const NetworkFace& face : faces)
    for (const FaceSide& s : face.sides) samples(s.curve);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const NetworkFace& face = faces[f];
    const std::size_t k = face.sides.size();
    if (k < 2) throw InputError("a network face has only one side (a curve closing on itself)");
    mesh.face_vertices.push_back({int(mesh.positions.size()), 0});
    std::vector<std::vector<int>> sides;
    for (const FaceSide& s : face.sides) sides.push_back(s.reversed ? reversed(samples(s.curve)) : samples(s.curve));
    // Triquadrified (a simple face of three or more sides); a face that cannot be, or runs
    // through a node twice, is one grid if it has four sides, else one quad per side around a centre.
    std::optional<Triquadrified> pieces;
    if (k >= 3 && face.repeated_corner() < 0) {
      std::vector<std::vector<glm::dvec3>> outline;
      for (const FaceSide& s : face.sides) {
        outline.push_back(network.curve(s.curve).points);
        if (s.reversed) std::reverse(outline.back().begin(), outline.back().end());
      }
      std::vector<glm::dvec3> others;
      for (std::size_t n = 0; n < network.nodes().size(); ++n)
        if (std::find(face.corners.begin(), face.corners.end(), int(n)) == face.corners.end()) others.push_back(network.nodes()[n]);
      pieces = triquadrify(outline, others);
    }
    if (!pieces && k == 4) {
      builder.grid(sides[0], sides[1], reversed(sides[2]), reversed(sides[3]), int(f));
    } else if (!pieces) {
      builder.around_centre(sides, int(f));
    } else {
      // Consecutive corners of a piece: a side of the face, or a chord (straight; the smoother
      // bends it with the face) shared by the two pieces beside it.
      std::map<std::pair<int, int>, std::vector<int>> chords;
      auto between = [&](int a, int b) {
        if ((a + 1) % int(k) == b) return sides[std::size_t(a)];
        if ((b + 1) % int(k) == a) return reversed(sides[std::size_t(b)]);
        auto [it, added] = chords.try_emplace({std::min(a, b), std::max(a, b)});
        if (added) it->second = builder.line(sides[std::size_t(std::min(a, b))][0], sides[std::size_t(std::max(a, b))][0], segments);
        return a < b ? it->second : reversed(it->second);
      };
      const int first_own = mesh.face_vertices.back().first;
      for (const std::vector<int>& piece : pieces->pieces) {
        std::vector<std::vector<int>> around;
        std::array<bool, 4> split{};
        for (std::size_t c = 0; c < piece.size(); ++c) {
          around.push_back(between(piece[c], piece[(c + 1) % piece.size()]));
          split[c] = pieces->reflex[std::size_t(piece[c])];
        }
        if (around.size() == 4) builder.grid(around[0], around[1], reversed(around[2]), reversed(around[3]), int(f), split);
        else builder.around_centre(around, int(f), split);
      }
      if (pieces->pieces.size() > 1) {
        mesh.keep_spacing.resize(mesh.positions.size(), 0);
        std::fill(mesh.keep_spacing.begin() + first_own, mesh.keep_spacing.end(), 1);
      }
    }
    mesh.face_vertices.back().second = int(mesh.positions.size());
  }
  mesh.keep_spacing.resize(mesh.positions.size(), 0);
  return mesh;
}

void relax_base_mesh(BaseMesh& mesh, const CurveNetwork& network, const std::vector<char>& movable) {
  const std::size_t n = mesh.positions.size();
  std::vector<std::set<int>> neighbours(n);
  std::map<std::pair<int, int>, int> edge_faces;
  for (const auto& f : mesh.faces)
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      neighbours[std::size_t(a)].insert(b), neighbours[std::size_t(b)].insert(a);
      ++edge_faces[{std::min(a, b), std::max(a, b)}];
    }
  // Curve vertices whose Laplacian is cut: on sharp curves and on the border.
  std::vector<char> cut(n, 0);
  for (std::size_t c = 0; c < mesh.curves.size(); ++c)
    if (!mesh.curves[c].vertices.empty() && network.curve(int(c)).sharp)
      for (int v : mesh.curves[c].vertices) cut[std::size_t(v)] = 1;
  for (const auto& [edge, count] : edge_faces)
    if (count < 2) cut[std::size_t(edge.first)] = cut[std::size_t(edge.second)] = 1;

  const std::vector<glm::dvec3> initial = mesh.positions;
  // Each vertex's normal on the points as they were (the faces' area vectors summed).
  std::vector<glm::dvec3> vertex_normal(n, glm::dvec3(0.0));
  for (const auto& f : mesh.faces) {
    glm::dvec3 area(0.0);
    for (std::size_t k = 0; k < f.size(); ++k) area += glm::cross(initial[std::size_t(f[k])], initial[std::size_t(f[(k + 1) % f.size()])]);
    for (int v : f) vertex_normal[std::size_t(v)] += area;
  }
  for (glm::dvec3& m : vertex_normal) m = glm::length(m) > 0 ? glm::normalize(m) : m;
  std::vector<int> unknown(n, -1);
  int unknowns = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (!mesh.on_curve[v] && (movable.empty() || movable[v])) unknown[v] = unknowns++;
  if (unknowns == 0) return;
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<Eigen::Vector3d> rhs;
  int rows = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (cut[v] || neighbours[v].empty()) continue;
    // Does this Laplacian involve an unknown?
    bool involves = unknown[v] >= 0;
    for (int w : neighbours[v]) involves = involves || unknown[std::size_t(w)] >= 0;
    if (!involves) continue;
    // Scale-dependent umbrella (weights 1 / edge length on the Coons points, normalised): the base's
    // quads are long and thin where a face is (a handle's), and the uniform umbrella would pull such
    // a face in across its short side.
    double total = 0;
    for (int w : neighbours[v]) total += 1.0 / std::max(1e-9, glm::length(initial[std::size_t(w)] - initial[v]));
    Eigen::Vector3d known = Eigen::Vector3d::Zero();
    auto term = [&](std::size_t i, double w) {
      if (unknown[i] >= 0) entries.emplace_back(rows, unknown[i], w);
      else known -= w * Eigen::Vector3d(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
    };
    term(v, -1.0);
    glm::dvec3 umbrella = -initial[v];
    for (int w : neighbours[v]) {
      const double weight = 1.0 / std::max(1e-9, glm::length(initial[std::size_t(w)] - initial[v])) / total;
      term(std::size_t(w), weight);
      umbrella += weight * initial[std::size_t(w)];
    }
    // In a face cut by chords the flow moves the points along the normal only: the umbrella's part
    // in the tangent plane (how the points are spaced) is kept, so a flat face stays as it was.
    // Zeroing the whole umbrella there respaced the points and, beside a reflex corner, pulled the
    // chord's first point out past it (the face folded). Elsewhere the whole umbrella is zeroed as
    // before: keeping the spacing everywhere moved the surface enough for a hole laid on it to come
    // out differently, and the face search then found a worse embedding (docs/sketching.md).
    const glm::dvec3 along = umbrella - vertex_normal[v] * glm::dot(vertex_normal[v], umbrella);
    if (v < mesh.keep_spacing.size() && mesh.keep_spacing[v]) known += Eigen::Vector3d(along.x, along.y, along.z);
    rhs.push_back(known);
    ++rows;
  }
  Eigen::SparseMatrix<double> a(rows, unknowns);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixXd b(rows, 3);
  for (int r = 0; r < rows; ++r) b.row(r) = rhs[std::size_t(r)].transpose();
  const Eigen::SparseMatrix<double> normal = a.transpose() * a;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) return;  // an unconstrained island: keep the Coons points
  const Eigen::MatrixXd x = solver.solve(a.transpose() * b);
  for (std::size_t v = 0; v < n; ++v)
    if (unknown[v] >= 0) mesh.positions[v] = {x(unknown[v], 0), x(unknown[v], 1), x(unknown[v], 2)};
}

}  // namespace airclay
