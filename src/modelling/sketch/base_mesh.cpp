#include "modelling/sketch/base_mesh.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <map>
#include <set>

#include "core/error.hpp"
#include "modelling/sketch/polyline.hpp"

namespace airclay {
namespace {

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
  void grid(const std::vector<int>& bottom, const std::vector<int>& right, const std::vector<int>& top,
            const std::vector<int>& left, int face) {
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
        mesh_.faces.push_back({index[std::size_t(i)][std::size_t(j)], index[std::size_t(i + 1)][std::size_t(j)],
                               index[std::size_t(i + 1)][std::size_t(j + 1)], index[std::size_t(i)][std::size_t(j + 1)]});
        mesh_.face_of_quad.push_back(face);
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

std::vector<int> reversed(std::vector<int> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

std::vector<int> slice(const std::vector<int>& v, std::size_t from, std::size_t to) {
  return std::vector<int>(v.begin() + long(from), v.begin() + long(to) + 1);
}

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
    if (k == 4) {
      builder.grid(sides[0], sides[1], reversed(sides[2]), reversed(sides[3]), int(f));
      mesh.face_vertices.back().second = int(mesh.positions.size());
      continue;
    }
    // One quad per side around a centre: corner, the side's midpoint, the centre, the previous
    // side's midpoint.
    const std::size_t half = std::size_t(segments / 2);
    glm::dvec3 centre(0.0);
    for (const auto& side : sides) centre += mesh.positions[std::size_t(side[half])];
    const int c = builder.vertex(centre / double(k), false);
    std::vector<std::vector<int>> spokes;
    for (const auto& side : sides) spokes.push_back(builder.line(side[half], c, int(half)));
    for (std::size_t s = 0; s < k; ++s) {
      const std::size_t prev = (s + k - 1) % k;
      builder.grid(slice(sides[s], 0, half), spokes[s], spokes[prev], reversed(slice(sides[prev], half, std::size_t(segments))), int(f));
    }
    mesh.face_vertices.back().second = int(mesh.positions.size());
  }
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
    for (int w : neighbours[v])
      term(std::size_t(w), 1.0 / std::max(1e-9, glm::length(initial[std::size_t(w)] - initial[v])) / total);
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
