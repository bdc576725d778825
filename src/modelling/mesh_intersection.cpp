#include "modelling/mesh_intersection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "core/bvh.hpp"
#include "core/polygon.hpp"
#include "modelling/exact_predicates.hpp"

namespace airclay {
namespace {

// A planar part of a face: the whole face when it is exactly planar, else one virtual triangle.
struct Piece {
  int face = -1;
  std::vector<int> corners;              // vertex indices in order
  std::vector<int> side_edges;           // side k (corners[k] -> corners[k+1]): its edge id
  std::vector<std::array<int, 3>> triangles;  // for the inside test, indices into corners
  std::array<int, 3> base{0, 1, 2};      // three non-collinear corners spanning the plane
  Bounds box;
  bool is_side(int u, int v) const {
    const int n = int(corners.size());
    return (u + 1) % n == v || (v + 1) % n == u;
  }
};

// A mesh as the intersection sees it. Faces are cut into pieces only when a face of the other mesh
// comes near them: most of a large mesh is never looked at.
struct Prepared {
  std::vector<Vec3> points;
  std::vector<Piece> pieces;
  std::vector<std::vector<int>> face_pieces;
  std::vector<char> face_ready;
  std::vector<std::array<int, 2>> edges;  // every edge id's two vertices (real, then virtual)
  std::map<std::pair<int, int>, int> virtual_edges;
};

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

// Cuts face f into its pieces (once).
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
  const std::vector<uint32_t> tri = triangulate_polygon(at);
  if (planar) {
    Piece p;
    p.face = face;
    p.corners = corners;
    p.side_edges = sides;
    p.base = *base;
    for (std::size_t k = 0; k + 2 < tri.size(); k += 3) p.triangles.push_back({int(tri[k]), int(tri[k + 1]), int(tri[k + 2])});
    add(std::move(p));
    return;
  }
  const int n = int(corners.size());
  for (std::size_t k = 0; k + 2 < tri.size(); k += 3) {
    Piece p;
    p.face = face;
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
        }
        p.side_edges.push_back(it->second);
      }
    }
    p.triangles.push_back({0, 1, 2});
    if (collinear(m.points[p.corners[0]], m.points[p.corners[1]], m.points[p.corners[2]])) continue;
    add(std::move(p));
  }
}

// A piece's plane normal, from its spanning corners (floating point: used for directions only).
Vec3 piece_normal(const Prepared& m, const Piece& p) {
  return OpenMesh::cross(m.points[p.corners[p.base[1]]] - m.points[p.corners[p.base[0]]],
                         m.points[p.corners[p.base[2]]] - m.points[p.corners[p.base[0]]]);
}

// The coordinate plane a piece is projected on for 2D tests: the one its normal is most along.
std::pair<int, int> projection_axes(const Prepared& m, const Piece& p) {
  const int k = dominant_axis(piece_normal(m, p));
  return {(k + 1) % 3, (k + 2) % 3};
}

bool on_segment_2d(const Vec3& a, const Vec3& b, const Vec3& w, int i, int j) {
  return orient2d(a, b, w, i, j) == 0 && std::min(a[i], b[i]) <= w[i] && w[i] <= std::max(a[i], b[i]) &&
         std::min(a[j], b[j]) <= w[j] && w[j] <= std::max(a[j], b[j]);
}

// Whether a point of the piece's plane is inside the piece or on its boundary (exact: input points only).
bool touches_piece(const Prepared& m, const Piece& p, const Vec3& w) {
  const auto [i, j] = projection_axes(m, p);
  int crossings = 0;
  const int n = int(p.corners.size());
  for (int k = 0; k < n; ++k) {
    const Vec3& a = m.points[p.corners[k]];
    const Vec3& b = m.points[p.corners[(k + 1) % n]];
    if (on_segment_2d(a, b, w, i, j)) return true;
    if ((a[j] > w[j]) != (b[j] > w[j])) {
      const int o = orient2d(a, b, w, i, j);
      if (b[j] > a[j] ? o > 0 : o < 0) ++crossings;
    }
  }
  return crossings % 2 == 1;
}

bool segments_touch_2d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int i, int j) {
  const int o1 = orient2d(a, b, c, i, j), o2 = orient2d(a, b, d, i, j);
  const int o3 = orient2d(c, d, a, i, j), o4 = orient2d(c, d, b, i, j);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment_2d(a, b, c, i, j) || on_segment_2d(a, b, d, i, j) || on_segment_2d(c, d, a, i, j) ||
         on_segment_2d(c, d, b, i, j);
}

// Where the line p q crosses the plane through b0, b1, b2, computed in long double.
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
  const L t = dp / (dp - dq);
  Vec3 x;
  for (int k = 0; k < 3; ++k) x[k] = double(L(p[k]) + t * (L(q[k]) - L(p[k])));
  return x;
}

class Intersector {
 public:
  Intersector(const Mesh& a, const Mesh& b, IntersectionMode mode)
      : input_{&a, &b}, mesh_{prepare(a), prepare(b)}, bvh_b_(b), strict_(mode == IntersectionMode::Contacts) {}

  MeshIntersection run() {
    const Mesh& a = *input_[0];
    for (auto f : a.faces()) {
      Bounds box;
      for (auto v : a.fv_range(f)) box.extend(a.point(v));
      const std::vector<Mesh::FaceHandle> near = bvh_b_.faces_in_box(box);
      if (near.empty()) continue;
      prepare_face(mesh_[0], a, f.idx());
      for (auto fb : near) {
        prepare_face(mesh_[1], *input_[1], fb.idx());
        for (int pa : mesh_[0].face_pieces[f.idx()])
          for (int pb : mesh_[1].face_pieces[fb.idx()]) cross_pieces(pa, pb);
      }
    }
    chain();
    return std::move(out_);
  }

 private:
  std::string where(int side, int edge, int piece) const {
    const char* names[2] = {"A", "B"};
    return std::string(names[side]) + " edge " + std::to_string(edge) + ", " + names[1 - side] + " face " +
           std::to_string(mesh_[1 - side].pieces[piece].face);
  }

  [[noreturn]] void degenerate(const std::string& what, int side, int edge, int piece) const {
    throw DegenerateContact("the meshes touch without crossing (" + what + ": " + where(side, edge, piece) +
                            "); this contact is not handled yet");
  }

  // Where edge `edge` of mesh `side` crosses piece `piece` of the other mesh, as a point index.
  std::optional<int> pierce(int side, int edge, int piece) {
    const auto key = std::make_tuple(side, edge, piece);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    const std::optional<int> result = compute_pierce(side, edge, piece);
    cache_[key] = result;
    return result;
  }

  std::optional<int> compute_pierce(int side, int edge, int piece) {
    const Prepared& e_mesh = mesh_[side];
    const Prepared& f_mesh = mesh_[1 - side];
    const Vec3& p = e_mesh.points[e_mesh.edges[edge][0]];
    const Vec3& q = e_mesh.points[e_mesh.edges[edge][1]];
    const Piece& pc = f_mesh.pieces[piece];
    const Vec3& b0 = f_mesh.points[pc.corners[pc.base[0]]];
    const Vec3& b1 = f_mesh.points[pc.corners[pc.base[1]]];
    const Vec3& b2 = f_mesh.points[pc.corners[pc.base[2]]];
    const int rp = orient3d(b0, b1, b2, p), rq = orient3d(b0, b1, b2, q);
    if (rp == 0 && rq == 0) {
      // The edge lies in the piece's plane: a coplanar contact if it meets the piece at all. This one
      // is not perturbed away: a perturbation would turn it into a sliver, not the pure union.
      const auto [i, j] = projection_axes(f_mesh, pc);
      bool touch = touches_piece(f_mesh, pc, p) || touches_piece(f_mesh, pc, q);
      const int n = int(pc.corners.size());
      for (int k = 0; k < n && !touch; ++k)
        touch = segments_touch_2d(p, q, f_mesh.points[pc.corners[k]], f_mesh.points[pc.corners[(k + 1) % n]], i, j);
      if (touch && !strict_) throw CoplanarContact("an edge lies in a face (" + where(side, edge, piece) + ")");
      return std::nullopt;
    }
    // Every other contact (a vertex on a face, edges meeting) is decided as if B were moved by an
    // infinitesimal generic vector: the same way in every test, so the curve stays consistent. In
    // contact mode it is no crossing at all: only an edge through a piece's inside counts.
    const bool em = side == 1, fm = side == 0;
    auto sign = [&](const Vec3& w, const Vec3& x, const Vec3& y, const Vec3& z, const std::array<bool, 4>& moved) {
      return strict_ ? orient3d(w, x, y, z) : orient3d_perturbed(w, x, y, z, moved);
    };
    const int sp = strict_ ? rp : sign(b0, b1, b2, p, {fm, fm, fm, em});
    const int sq = strict_ ? rq : sign(b0, b1, b2, q, {fm, fm, fm, em});
    if (strict_ && (sp == 0 || sq == 0)) return std::nullopt;
    if (sp == 0 || sq == 0) degenerate("an orientation no perturbation decides", side, edge, piece);
    if (sp == sq) return std::nullopt;
    // The edge's line crosses the plane inside the piece when it passes every triangle side the same way.
    for (const auto& t : pc.triangles) {
      int pos = 0, neg = 0;
      bool on_boundary = false;
      for (int s = 0; s < 3; ++s) {
        const int o = sign(p, q, f_mesh.points[pc.corners[t[s]]], f_mesh.points[pc.corners[t[(s + 1) % 3]]], {em, em, fm, fm});
        if (o == 0 && !strict_) degenerate("an orientation no perturbation decides", side, edge, piece);
        if (o == 0 && pc.is_side(t[s], t[(s + 1) % 3])) on_boundary = true;  // contact mode: a touch
        pos += o > 0;
        neg += o < 0;
      }
      if (pos > 0 && neg > 0) continue;  // misses this triangle
      if (on_boundary) return std::nullopt;
      // Inside. The point, in extended precision rounded once to double, so both meshes' faces meet
      // it as closely as a double can (on a contact it is the contact point itself).
      IntersectionPoint ip;
      ip.position = plane_crossing(b0, b1, b2, p, q);
      ip.edge_mesh = side;
      ip.edge = edge;
      ip.face = pc.face;
      out_.points.push_back(ip);
      return int(out_.points.size() - 1);
    }
    return std::nullopt;
  }

  void cross_pieces(int pa, int pb) {
    const Piece& A = mesh_[0].pieces[pa];
    const Piece& B = mesh_[1].pieces[pb];
    if (A.box.empty || B.box.empty) return;
    for (int k = 0; k < 3; ++k)
      if (A.box.max[k] < B.box.min[k] || B.box.max[k] < A.box.min[k]) return;
    std::vector<int> found;
    for (int e : A.side_edges)
      if (auto i = pierce(0, e, pb)) found.push_back(*i);
    for (int e : B.side_edges)
      if (auto i = pierce(1, e, pa)) found.push_back(*i);
    if (found.empty()) return;
    if (found.size() % 2 == 1 && strict_)
      throw DegenerateContact("A face " + std::to_string(A.face) + " and B face " + std::to_string(B.face) +
                              " cross through a point where the meshes also touch: crossings that meet a "
                              "coplanar contact are not handled yet");
    if (found.size() % 2 == 1)
      throw DegenerateContact("an odd number of crossings between A face " + std::to_string(A.face) + " and B face " +
                              std::to_string(B.face) + ": the input is not a closed crossing there");
    if (found.size() > 2) {
      // Concave faces: several intervals on the planes' common line; pair them in order along it.
      const Vec3 d = OpenMesh::cross(piece_normal(mesh_[0], A), piece_normal(mesh_[1], B));
      std::sort(found.begin(), found.end(), [&](int x, int y) {
        return OpenMesh::dot(out_.points[x].position, d) < OpenMesh::dot(out_.points[y].position, d);
      });
    }
    for (std::size_t k = 0; k + 1 < found.size(); k += 2)
      out_.segments.push_back({A.face, B.face, found[k], found[k + 1]});
  }

  void chain() {
    std::vector<std::vector<int>> at(out_.points.size());
    for (std::size_t s = 0; s < out_.segments.size(); ++s) {
      at[out_.segments[s].from].push_back(int(s));
      at[out_.segments[s].to].push_back(int(s));
    }
    for (std::size_t p = 0; p < at.size(); ++p)
      if (at[p].size() > 2)
        throw DegenerateContact("the intersection curve branches at a point of A/B edge " +
                                std::to_string(out_.points[p].edge) + ": non-manifold input or a touching contact");
    std::vector<char> used(out_.segments.size(), 0);
    auto walk = [&](int start, int first_segment) {
      std::vector<int> chain{start};
      int point = start, segment = first_segment;
      while (segment >= 0 && !used[segment]) {
        used[segment] = 1;
        const IntersectionSegment& s = out_.segments[segment];
        point = s.from == point ? s.to : s.from;
        chain.push_back(point);
        int next = -1;
        for (int t : at[point])
          if (!used[t]) next = t;
        segment = next;
      }
      return chain;
    };
    for (std::size_t p = 0; p < at.size(); ++p)  // open chains start at their ends
      if (at[p].size() == 1 && !used[at[p][0]]) out_.chains.push_back(walk(int(p), at[p][0]));
    for (std::size_t s = 0; s < out_.segments.size(); ++s)
      if (!used[s]) {
        std::vector<int> loop = walk(out_.segments[s].from, int(s));
        if (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
        out_.loops.push_back(std::move(loop));
      }
  }

  const Mesh* input_[2];
  Prepared mesh_[2];
  FaceBvh bvh_b_;
  bool strict_ = false;
  std::map<std::tuple<int, int, int>, std::optional<int>> cache_;
  MeshIntersection out_;
};

}  // namespace

MeshIntersection intersect_meshes(const Mesh& a, const Mesh& b, IntersectionMode mode) {
  return Intersector(a, b, mode).run();
}

}  // namespace airclay
