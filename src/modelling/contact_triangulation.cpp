#include "modelling/contact_triangulation.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "core/mesh_build.hpp"
#include "core/polygon.hpp"
#include "modelling/exact_predicates.hpp"
#include "modelling/plane_polygon.hpp"

namespace airclay {
namespace {

using split::Node;

// Ear clipping in the coordinate plane (i, j) the face is most along, where it turns `turn` (+1
// counter-clockwise). Every test is an exact orientation, so no triangle folds or has no area; an ear
// is refused where any other corner lies in it or on it. Nothing where no ear is left (a polygon that
// touches itself).
std::optional<std::vector<std::array<int, 3>>> ear_clip(const std::vector<Vec3>& at, int i, int j, int turn) {
  std::vector<int> ring(at.size());
  for (std::size_t k = 0; k < ring.size(); ++k) ring[k] = int(k);
  std::vector<std::array<int, 3>> out;
  auto o = [&](int a, int b, int c) { return turn * orient2d(at[a], at[b], at[c], i, j); };
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t r = 0; r < ring.size() && !clipped; ++r) {
      const int a = ring[(r + ring.size() - 1) % ring.size()], b = ring[r], c = ring[(r + 1) % ring.size()];
      if (o(a, b, c) <= 0) continue;  // reflex or straight
      bool blocked = false;
      for (int p : ring)
        if (p != a && p != b && p != c && o(a, b, p) >= 0 && o(b, c, p) >= 0 && o(c, a, p) >= 0) blocked = true;
      if (blocked) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + std::ptrdiff_t(r));
      clipped = true;
    }
    if (!clipped) return std::nullopt;
  }
  if (o(ring[0], ring[1], ring[2]) <= 0) return std::nullopt;
  out.push_back({ring[0], ring[1], ring[2]});
  return out;
}

// The triangles of a planar face that is not convex, or nothing (convex, not planar, or not cut).
std::optional<std::vector<std::array<int, 3>>> concave_triangles(const std::vector<Vec3>& points, const std::vector<int>& corners) {
  if (corners.size() < 4) return std::nullopt;
  const auto base = spanning_corners(points, corners);
  if (!base || !is_planar(points, corners, *base)) return std::nullopt;
  std::vector<Vec3> at;
  for (int c : corners) at.push_back(points[c]);
  const Vec3 normal = newell_normal(at);
  const int k = dominant_axis(normal), i = (k + 1) % 3, j = (k + 2) % 3;
  if (polygon2(at, i, j).turn != 0) return std::nullopt;  // convex, as the imprint asks
  return ear_clip(at, i, j, normal[k] > 0 ? 1 : -1);
}

// The surface triangles of a visibly non-planar face (core/polygon: as mesh volumes count it and the
// intersection reads it), or nothing where it is planar.
std::optional<std::vector<std::array<int, 3>>> non_planar_surface(const std::vector<Vec3>& points, const std::vector<int>& corners) {
  std::vector<Vec3> at;
  for (int c : corners) at.push_back(points[c]);
  if (!visibly_non_planar(at)) return std::nullopt;
  const std::vector<uint32_t> t = surface_triangles(at);
  std::vector<std::array<int, 3>> out;
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) out.push_back({int(t[k]), int(t[k + 1]), int(t[k + 2])});
  return out;
}

std::uint64_t key(const Node& n) { return std::uint64_t(n.side) << 32 | std::uint32_t(n.index); }
using DirectedEdge = std::pair<std::uint64_t, std::uint64_t>;

// The union of two polygons that meet along diagonal pieces, when it is one simple polygon: their
// directed edges less the diagonal ones both use (once each way), chained. Nothing where they share no
// diagonal, or the rest is not one cycle through distinct nodes (a hole, a touching corner).
template <class IsDiagonal>
std::optional<std::vector<Node>> join(const std::vector<Node>& p, const std::vector<Node>& q, const IsDiagonal& is_diagonal) {
  std::set<DirectedEdge> in_p, in_q;
  for (std::size_t k = 0; k < p.size(); ++k) in_p.insert({key(p[k]), key(p[(k + 1) % p.size()])});
  for (std::size_t k = 0; k < q.size(); ++k) in_q.insert({key(q[k]), key(q[(k + 1) % q.size()])});
  std::map<std::uint64_t, Node> next;
  std::map<std::uint64_t, Node> node_of_key;
  bool cancelled = false, fork = false;
  auto keep = [&](const std::vector<Node>& c, const std::set<DirectedEdge>& other) {
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Node& u = c[k];
      const Node& w = c[(k + 1) % c.size()];
      if (other.count({key(w), key(u)}) && is_diagonal(u, w)) {
        cancelled = true;
        continue;
      }
      node_of_key[key(u)] = u;
      fork = fork || !next.emplace(key(u), w).second;
    }
  };
  keep(p, in_q);
  keep(q, in_p);
  if (!cancelled || fork || next.size() < 3) return std::nullopt;
  std::vector<Node> out{node_of_key.begin()->second};
  for (;;) {
    auto it = next.find(key(out.back()));
    if (it == next.end()) return std::nullopt;
    if (it->second == out.front()) break;
    out.push_back(it->second);
    if (out.size() > next.size()) return std::nullopt;
  }
  if (out.size() != next.size()) return std::nullopt;  // a second cycle: the join would have a hole
  return out;
}

// The copy's edge a curve point lies inside on this side, or -1.
int point_edge(const MeshIntersection& x, int point, int side, const Mesh& mesh) {
  const int e = x.points[point].edge_of(side);
  return e >= 0 && e < int(mesh.n_edges()) ? e : -1;
}

}  // namespace

TriangulatedCopy triangulate_for_contact_mode(const Mesh& mesh, const Bounds& near) {
  TriangulatedCopy out;
  std::vector<Vec3> points;
  points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) points.push_back(mesh.point(v));
  PolygonFaces faces, extra;
  std::vector<int> extra_origin;
  std::vector<int> corners;
  std::vector<char> cut(mesh.n_faces(), 0);
  for (auto f : mesh.faces()) {
    corners.clear();
    Bounds box;
    for (auto v : mesh.fv_range(f)) {
      corners.push_back(v.idx());
      box.extend(points[v.idx()]);
    }
    std::optional<std::vector<std::array<int, 3>>> triangles;
    bool non_planar = false;
    if (corners.size() > 3 && box.meets(near)) {
      triangles = concave_triangles(points, corners);
      if (!triangles) triangles = non_planar_surface(points, corners), non_planar = bool(triangles);
    }
    if (!triangles) {
      faces.add(corners);
      continue;
    }
    cut[f.idx()] = 1;
    ++out.cut_faces;
    if (non_planar) out.non_planar.insert(f.idx());
    for (std::size_t t = 0; t < triangles->size(); ++t) {
      const std::array<int, 3> tri{corners[(*triangles)[t][0]], corners[(*triangles)[t][1]], corners[(*triangles)[t][2]]};
      (t == 0 ? faces : extra).add(tri);
      if (t > 0) extra_origin.push_back(f.idx());
    }
    out.first_corner[f.idx()] = corners.front();
  }
  if (out.cut_faces == 0) return out;
  for (std::size_t f = 0; f < extra.size(); ++f) faces.add(extra[f]);
  for (const Vec3& p : points) out.mesh.add_vertex(p);
  if (add_polygon_faces(out.mesh, faces) == FacesAdded::SomeRefused) return TriangulatedCopy{};  // keep the faces whole
  out.origin.resize(mesh.n_faces());
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) out.origin[f] = int(f);
  out.origin.insert(out.origin.end(), extra_origin.begin(), extra_origin.end());
  out.diagonal.assign(out.mesh.n_edges(), 0);
  for (auto e : out.mesh.edges()) {
    const auto f0 = out.mesh.face_handle(out.mesh.halfedge_handle(e, 0));
    const auto f1 = out.mesh.face_handle(out.mesh.halfedge_handle(e, 1));
    if (f0.is_valid() && f1.is_valid() && out.origin[f0.idx()] == out.origin[f1.idx()] && cut[out.origin[f0.idx()]])
      out.diagonal[e.idx()] = 1;
  }
  return out;
}

void join_diagonal_pieces(split::SplitMesh& m, int side, const TriangulatedCopy& copy, const MeshIntersection& x) {
  const Mesh& mesh = copy.mesh;
  auto ends_at = [&](int e, int v) {
    const auto h = mesh.halfedge_handle(Mesh::EdgeHandle(e), 0);
    return mesh.from_vertex_handle(h).idx() == v || mesh.to_vertex_handle(h).idx() == v;
  };
  // Whether the polygon side u -> w runs along a diagonal of the copy.
  auto is_diagonal = [&](const Node& u, const Node& w) {
    int e = -1;
    if (u.side == side && w.side == side) {
      const auto h = mesh.find_halfedge(Mesh::VertexHandle(u.index), Mesh::VertexHandle(w.index));
      e = h.is_valid() ? mesh.edge_handle(h).idx() : -1;
    } else if (u.side == 2 && w.side == 2) {
      e = point_edge(x, u.index, side, mesh);
      if (e != point_edge(x, w.index, side, mesh)) e = -1;
    } else {
      const Node& point = u.side == 2 ? u : w;
      const Node& vertex = u.side == 2 ? w : u;
      e = point_edge(x, point.index, side, mesh);
      if (vertex.side != side || (e >= 0 && !ends_at(e, vertex.index))) e = -1;
    }
    return e >= 0 && copy.diagonal[e];
  };
  // The polygons of each cut face.
  std::map<int, std::vector<int>> pieces;
  for (std::size_t p = 0; p < m.polygons.size(); ++p) {
    const int origin = copy.origin[m.polygons[p].face];
    if (copy.first_corner.count(origin)) pieces[origin].push_back(int(p));
  }
  if (pieces.empty()) return;
  std::vector<std::vector<Node>> cycle(m.polygons.size());
  std::vector<char> gone(m.polygons.size(), 0);
  std::map<int, int> triangles;  // per non-planar cut face: its triangles in the copy
  for (int origin : copy.origin)
    if (copy.non_planar.count(origin)) ++triangles[origin];
  for (auto& [origin, pieces_of_origin] : pieces) {
    const auto& list = pieces_of_origin;  // a reference, not a binding: clang 14 cannot capture bindings
    for (int p : list) cycle[p].assign(m.polygons[p].nodes.begin(), m.polygons[p].nodes.end());
    if (copy.non_planar.count(origin)) {  // whole again only where no triangle of it was cut
      const bool one_place = std::all_of(list.begin(), list.end(), [&](int p) { return m.place[p] == m.place[list[0]]; });
      if (!one_place || int(list.size()) != triangles.at(origin)) continue;
    }
    // Each directed diagonal side -> its polygon; a join hands the other polygon's sides over.
    std::map<DirectedEdge, int> owner;
    for (int p : list)
      for (std::size_t k = 0; k < cycle[p].size(); ++k) owner[{key(cycle[p][k]), key(cycle[p][(k + 1) % cycle[p].size()])}] = p;
    for (int p : list) {
      for (bool joined = true; joined && !gone[p];) {
        joined = false;
        for (std::size_t k = 0; k < cycle[p].size() && !joined; ++k) {
          const Node& u = cycle[p][k];
          const Node& w = cycle[p][(k + 1) % cycle[p].size()];
          auto it = owner.find({key(w), key(u)});
          if (it == owner.end() || it->second == p || gone[it->second] || m.place[it->second] != m.place[p] ||
              !is_diagonal(u, w))
            continue;
          const int q = it->second;
          if (std::optional<std::vector<Node>> both = join(cycle[p], cycle[q], is_diagonal)) {
            cycle[p] = std::move(*both);
            gone[q] = 1;
            for (std::size_t s = 0; s < cycle[p].size(); ++s)
              owner[{key(cycle[p][s]), key(cycle[p][(s + 1) % cycle[p].size()])}] = p;
            joined = true;
          }
        }
      }
    }
    // A whole face again: its own corners, from its own first corner.
    const Node first{side, copy.first_corner.at(origin)};
    for (int p : list) {
      if (gone[p]) continue;
      auto it = std::find(cycle[p].begin(), cycle[p].end(), first);
      if (it != cycle[p].end()) std::rotate(cycle[p].begin(), it, cycle[p].end());
    }
  }
  split::SplitMesh joined;
  joined.polygons.reserve(m.polygons.size(), 0);
  joined.whole.assign(m.whole.size(), -1);
  for (std::size_t p = 0; p < m.polygons.size(); ++p) {
    if (gone[p]) continue;
    const split::Polygon polygon = m.polygons[p];
    const int origin = copy.origin[polygon.face];
    if (copy.first_corner.count(origin)) {
      joined.polygons.add(cycle[p], origin);
    } else {
      if (m.whole[polygon.face] == int(p)) joined.whole[polygon.face] = int(joined.polygons.size());
      joined.polygons.add(std::vector<Node>(polygon.nodes.begin(), polygon.nodes.end()), polygon.face);
    }
    joined.patch.push_back(m.patch[p]);
    joined.place.push_back(m.place[p]);
  }
  joined.dropped = std::move(m.dropped);
  for (auto& [segment, face] : joined.dropped) face = copy.origin[face];
  m = std::move(joined);
}

std::vector<char> points_on_diagonals(const MeshIntersection& x, const TriangulatedCopy* copies[2]) {
  std::vector<char> out(x.points.size(), 0);
  for (std::size_t i = 0; i < x.points.size(); ++i) {
    const IntersectionPoint& p = x.points[i];
    if (p.vertex[0] >= 0 || p.vertex[1] >= 0) continue;
    for (int side = 0; side < 2; ++side) {
      if (!copies[side]) continue;
      const int e = point_edge(x, int(i), side, copies[side]->mesh);
      if (e >= 0 && copies[side]->diagonal[e]) out[i] = 1;
    }
  }
  return out;
}

void remove_straight_vertices(std::vector<std::vector<int>>& faces, const std::vector<char>& removable, const Mesh& mesh) {
  std::map<int, std::vector<int>> faces_at;  // removable vertex -> the faces using it
  std::map<int, std::set<int>> neighbours;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t k = 0; k < faces[f].size(); ++k) {
      const int v = faces[f][k];
      if (v >= int(removable.size()) || !removable[v]) continue;
      faces_at[v].push_back(int(f));
      neighbours[v].insert(faces[f][(k + faces[f].size() - 1) % faces[f].size()]);
      neighbours[v].insert(faces[f][(k + 1) % faces[f].size()]);
    }
  for (const auto& [v, around] : neighbours) {
    if (around.size() != 2 || faces_at[v].size() > 2) continue;
    const Vec3 a = mesh.point(Mesh::VertexHandle(*around.begin())), b = mesh.point(Mesh::VertexHandle(*around.rbegin()));
    const Vec3 p = mesh.point(Mesh::VertexHandle(v));
    // Between them and in line, to rounding: the point was computed on a diagonal and the other mesh's edge.
    if (OpenMesh::cross(b - a, p - a).norm() > 1e-9 * (b - a).norm() * (p - a).norm() || OpenMesh::dot(p - a, p - b) >= 0)
      continue;
    const std::vector<int>& at = faces_at[v];
    if (std::any_of(at.begin(), at.end(), [&](int f) { return faces[f].size() < 4; })) continue;
    for (int f : at) std::erase(faces[f], v);
  }
}

}  // namespace airclay
