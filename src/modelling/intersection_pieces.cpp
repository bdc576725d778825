#include "modelling/intersection_pieces.hpp"

#include <algorithm>

#include "core/polygon.hpp"
#include "modelling/exact_predicates.hpp"

namespace airclay::intersection {

Prepared prepare(const Mesh& mesh) {
  Prepared m;
  m.points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) m.points.push_back(mesh.point(v));
  m.edges.reserve(mesh.n_edges());
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    m.edges.push_back({mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()});
  }
  m.face_pieces.resize(mesh.n_faces());
  m.face_ready.assign(mesh.n_faces(), 0);
  return m;
}

void prepare_face(Prepared& m, const Mesh& mesh, int face) {
  if (m.face_ready[face]) return;
  m.face_ready[face] = 1;
  const auto f = Mesh::FaceHandle(face);
  std::vector<int> corners, sides;
  for (auto h : mesh.fh_range(f)) {
    corners.push_back(mesh.from_vertex_handle(h).idx());
    sides.push_back(mesh.edge_handle(h).idx());
  }
  const auto base = spanning_corners(m.points, corners);
  if (!base) return;  // a face of no area crosses nothing
  const bool planar = is_planar(m.points, corners, *base);
  auto add = [&](Piece p) {
    for (int c : p.corners) p.box.extend(m.points[c]);
    m.face_pieces[face].push_back(int(m.pieces.size()));
    m.pieces.push_back(std::move(p));
  };
  if (corners.size() == 3) {
    Piece p;
    p.face = face;
    p.corners = corners;
    p.side_edges = sides;
    p.base = *base;
    p.triangles.push_back({0, 1, 2});
    add(std::move(p));
    return;
  }
  std::vector<Vec3> at;
  for (int c : corners) at.push_back(m.points[c]);
  // A non-planar face's virtual triangles are its surface triangles, which its volume counts: the
  // pieces a Boolean cuts from it along their diagonals then add up to it exactly.
  const std::vector<uint32_t> tri = planar ? triangulate_polygon(at) : surface_triangles(at);
  if (planar) {
    Piece p;
    p.face = face;
    p.corners = corners;
    p.side_edges = sides;
    p.base = *base;
    for (std::size_t k = 0; k + 2 < tri.size(); k += 3) p.triangles.push_back({int(tri[k]), int(tri[k + 1]), int(tri[k + 2])});
    const auto [i, j] = projection_axes(m, p);
    int turn = 0;
    for (std::size_t k = 0; k < corners.size() && p.convex; ++k) {
      const int o = orient2d(at[k], at[(k + 1) % at.size()], at[(k + 2) % at.size()], i, j);
      if (o != 0 && turn != 0 && o != turn) p.convex = false;
      if (o != 0) turn = o;
    }
    add(std::move(p));
    return;
  }
  const int n = int(corners.size());
  for (std::size_t k = 0; k + 2 < tri.size(); k += 3) {
    Piece p;
    p.face = face;
    p.whole_face = false;
    const int local[3] = {int(tri[k]), int(tri[k + 1]), int(tri[k + 2])};
    for (int s = 0; s < 3; ++s) {
      const int u = local[s], v = local[(s + 1) % 3];
      p.corners.push_back(corners[u]);
      if ((u + 1) % n == v) p.side_edges.push_back(sides[u]);
      else if ((v + 1) % n == u) p.side_edges.push_back(sides[v]);
      else {  // a diagonal: a virtual edge shared by the two triangles beside it
        const auto key = std::make_pair(face, std::min(u, v) * n + std::max(u, v));
        auto it = m.virtual_edges.find(key);
        if (it == m.virtual_edges.end()) {
          it = m.virtual_edges.emplace(key, int(m.edges.size())).first;
          m.edges.push_back({corners[u], corners[v]});
          m.virtual_faces.push_back(face);
        }
        p.side_edges.push_back(it->second);
      }
    }
    p.triangles.push_back({0, 1, 2});
    if (collinear(m.points[p.corners[0]], m.points[p.corners[1]], m.points[p.corners[2]])) continue;
    add(std::move(p));
  }
}

std::vector<VirtualEdge> virtual_edges_of(const Prepared& m, int real_edges) {
  std::vector<VirtualEdge> out;
  for (std::size_t k = std::size_t(real_edges); k < m.edges.size(); ++k)
    out.push_back({m.virtual_faces[k - std::size_t(real_edges)], m.edges[k][0], m.edges[k][1]});
  return out;
}

Vec3 piece_normal(const Prepared& m, const Piece& p) {
  return OpenMesh::cross(m.points[p.corners[p.base[1]]] - m.points[p.corners[p.base[0]]],
                         m.points[p.corners[p.base[2]]] - m.points[p.corners[p.base[0]]]);
}

std::pair<int, int> projection_axes(const Prepared& m, const Piece& p) {
  const int k = dominant_axis(piece_normal(m, p));
  return {(k + 1) % 3, (k + 2) % 3};
}

Vec3 plane_crossing(const Vec3& b0, const Vec3& b1, const Vec3& b2, const Vec3& p, const Vec3& q) {
  using L = long double;
  L u[3], v[3], n[3], dp = 0, dq = 0;
  for (int k = 0; k < 3; ++k) {
    u[k] = L(b1[k]) - L(b0[k]);
    v[k] = L(b2[k]) - L(b0[k]);
  }
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  for (int k = 0; k < 3; ++k) {
    dp += n[k] * (L(p[k]) - L(b0[k]));
    dq += n[k] * (L(q[k]) - L(b0[k]));
  }
  if (dp == dq) return p;
  // The exact signs said the line crosses between p and q; rounding (a grazing crossing) must not
  // put the point outside the segment.
  const L t = std::clamp(dp / (dp - dq), L(0), L(1));
  Vec3 x;
  for (int k = 0; k < 3; ++k) x[k] = double(L(p[k]) + t * (L(q[k]) - L(p[k])));
  return x;
}

}  // namespace airclay::intersection
