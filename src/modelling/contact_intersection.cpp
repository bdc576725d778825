// Contact mode of the intersection (modelling/coplanar_contact.hpp): no perturbation, so every point
// where the two surfaces meet is named by the input elements it is — an input vertex (of A, B or
// both), an edge of A meeting an edge of B, an edge crossing a face's inside — and each is made once,
// whichever pair of faces finds it first. Each pair of faces near each other then meets in the
// segment between the points of theirs that lie in both (the faces are convex: a concave one only
// where every point is a plain crossing), split at every point on it.
#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "core/bvh.hpp"
#include "modelling/coplanar_contact.hpp"
#include "modelling/exact_predicates.hpp"
#include "modelling/intersection_pieces.hpp"

namespace airclay {
namespace {

using namespace intersection;

// A point found by one pair of pieces, with the sides (edge ids) of each piece it lies on.
struct Found {
  std::set<int> sides[2];
  bool crossing = false;  // an edge through the other piece's inside (no contact)
};

class ContactIntersector {
 public:
  ContactIntersector(const Mesh& a, const Mesh& b, const ProgressTick& tick)
      : input_{&a, &b}, mesh_{prepare(a), prepare(b)}, real_edges_{int(a.n_edges()), int(b.n_edges())},
        out_(find_coplanar_contacts(a, b)), tick_(tick) {
    for (std::size_t i = 0; i < out_.points.size(); ++i) {
      const IntersectionPoint& p = out_.points[i];
      if (p.vertex[0] >= 0) key_[{0, p.vertex[0], 0, 0}] = int(i);
      if (p.vertex[1] >= 0) key_[{1, p.vertex[1], 0, 0}] = int(i);
      if (p.vertex[0] < 0 && p.vertex[1] < 0) key_[{2, p.edge, p.other_edge, 0}] = int(i);
    }
    for (const IntersectionSegment& s : out_.segments) add_segment(s.from, s.to, s.face_a, s.face_b);
    out_.segments.clear();
    for (const CoplanarOverlap& o : out_.overlaps) overlapping_.insert({o.face_a, o.face_b});
  }

  MeshIntersection run() {
    const FaceBvh bvh_b(*input_[1]);
    for (auto fa : input_[0]->faces()) {
      if (tick_ && fa.idx() % 1024 == 0) tick_(double(fa.idx()) / double(input_[0]->n_faces()));
      Bounds box;
      for (auto v : input_[0]->fv_range(fa)) box.extend(input_[0]->point(v));
      const std::vector<Mesh::FaceHandle> near = bvh_b.faces_in_box(box);
      if (near.empty()) continue;
      prepare_face(mesh_[0], *input_[0], fa.idx());
      for (auto fb : near) {
        prepare_face(mesh_[1], *input_[1], fb.idx());
        for (int pa : mesh_[0].face_pieces[fa.idx()])
          for (int pb : mesh_[1].face_pieces[fb.idx()]) cross(pa, pb);
      }
    }
    for (const auto& [ends, faces] : segments_) out_.segments.push_back({faces[0], faces[1], ends.first, ends.second});
    for (int side = 0; side < 2; ++side) out_.virtual_edges[side] = virtual_edges_of(mesh_[side], real_edges_[side]);
    return std::move(out_);
  }

 private:
  using Key = std::tuple<int, int, int, int>;

  const Piece& piece(int side, int index) const { return mesh_[side].pieces[index]; }
  const Vec3& corner(int side, const Piece& p, int k) const { return mesh_[side].points[p.corners[k]]; }
  int n_corners(const Piece& p) const { return int(p.corners.size()); }

  void add_segment(int from, int to, int face_a, int face_b) {
    if (from == to) return;
    auto [it, fresh] = segments_.emplace(std::minmax(from, to), std::array<int, 2>{face_a, face_b});
    if (!fresh)
      for (int s = 0; s < 2; ++s) it->second[s] = std::max(it->second[s], s == 0 ? face_a : face_b);
  }

  // The point that is vertex v of mesh `side`; lying inside edge `on_edge` of the other mesh, or
  // being its vertex `other_vertex` too, where known.
  int vertex_point(int side, int v, int on_edge, int other_vertex) {
    int index = -1;
    if (auto it = key_.find({side, v, 0, 0}); it != key_.end()) index = it->second;
    else if (auto jt = key_.find({1 - side, other_vertex, 0, 0}); other_vertex >= 0 && jt != key_.end()) index = jt->second;
    if (index < 0) {
      index = int(out_.points.size());
      IntersectionPoint p;
      p.position = mesh_[side].points[v];
      out_.points.push_back(p);
    }
    IntersectionPoint& p = out_.points[index];
    p.vertex[side] = v;
    if (other_vertex >= 0) p.vertex[1 - side] = other_vertex;
    if (on_edge >= 0 && p.edge < 0) p.edge_mesh = 1 - side, p.edge = on_edge;
    key_[{side, v, 0, 0}] = index;
    if (other_vertex >= 0) key_[{1 - side, other_vertex, 0, 0}] = index;
    return index;
  }

  int keyed_point(const Key& key, const IntersectionPoint& p) {
    auto [it, fresh] = key_.emplace(key, int(out_.points.size()));
    if (fresh) out_.points.push_back(p);
    return it->second;
  }

  // Edge e of mesh `side` meeting edge f of the other mesh (ids real or virtual).
  int edge_edge_point(int side, int e, int f, const Vec3& at) {
    IntersectionPoint p;
    p.position = at;
    p.edge_mesh = 0;
    p.edge = side == 0 ? e : f;
    p.other_edge = side == 0 ? f : e;
    return keyed_point({2, p.edge, p.other_edge, 0}, p);
  }

  int edge_face_point(int side, int e, int other_piece, const Vec3& at) {
    IntersectionPoint p;
    p.position = at;
    p.edge_mesh = side;
    p.edge = e;
    p.face = piece(1 - side, other_piece).face;
    return keyed_point({3, side, e, other_piece}, p);
  }

  // The piece side a triangle side (corners u, v) is, or -1 for a diagonal.
  static int side_index(const Piece& p, int u, int v) {
    const int n = int(p.corners.size());
    if ((u + 1) % n == v) return u;
    if ((v + 1) % n == u) return v;
    return -1;
  }

  // The two sides at corner c.
  static std::set<int> sides_at(const Piece& p, int c) {
    const int n = int(p.corners.size());
    return {p.side_edges[(c + n - 1) % n], p.side_edges[c]};
  }

  void note(std::map<int, Found>& found, int point, int side, const std::set<int>& own, const std::set<int>& other,
            bool crossing) {
    Found& f = found[point];
    f.sides[side].insert(own.begin(), own.end());
    f.sides[1 - side].insert(other.begin(), other.end());
    f.crossing = f.crossing || crossing;
  }

  // Corner c of piece x (mesh `side`) lies in the plane of piece y: where in y, if at all.
  void corner_in_plane(int side, const Piece& x, int c, const Piece& y, std::map<int, Found>& found) {
    const Prepared& my = mesh_[1 - side];
    const Vec3& w = corner(side, x, c);
    const auto [i, j] = projection_axes(my, y);
    for (const auto& t : y.triangles) {
      const int turn = orient2d(corner(1 - side, y, t[0]), corner(1 - side, y, t[1]), corner(1 - side, y, t[2]), i, j);
      int zeros[3], n_zero = 0;
      bool outside = false;
      for (int s = 0; s < 3 && !outside; ++s) {
        const int o = turn * orient2d(my.points[y.corners[t[s]]], my.points[y.corners[t[(s + 1) % 3]]], w, i, j);
        if (o < 0) outside = true;
        if (o == 0) zeros[n_zero++] = s;
      }
      if (outside) continue;
      const int v = x.corners[c];
      if (n_zero == 2) {  // on y's corner: a vertex of both meshes
        const int s0 = zeros[0], s1 = zeros[1];
        const int shared = (s0 + 1) % 3 == s1 ? t[s1] : t[s0];
        note(found, vertex_point(side, v, -1, y.corners[shared]), side, sides_at(x, c), sides_at(y, shared), false);
      } else if (n_zero == 1 && side_index(y, t[zeros[0]], t[(zeros[0] + 1) % 3]) >= 0) {  // inside one of y's sides
        const int edge = y.side_edges[side_index(y, t[zeros[0]], t[(zeros[0] + 1) % 3])];
        note(found, vertex_point(side, v, edge, -1), side, sides_at(x, c), {edge}, false);
      } else {
        note(found, vertex_point(side, v, -1, -1), side, sides_at(x, c), {}, false);
      }
      return;
    }
  }

  // Side k of piece x (mesh `side`) crosses the plane of piece y strictly: where in y, if at all.
  void side_through_plane(int side, const Piece& x, int k, int y_index, std::map<int, Found>& found) {
    const Piece& y = piece(1 - side, y_index);
    const Vec3& p = corner(side, x, k);
    const Vec3& q = corner(side, x, (k + 1) % n_corners(x));
    const int e = x.side_edges[k];
    for (const auto& t : y.triangles) {
      int zeros[3], n_zero = 0, pos = 0, neg = 0;
      for (int s = 0; s < 3; ++s) {
        const int o = orient3d(p, q, corner(1 - side, y, t[s]), corner(1 - side, y, t[(s + 1) % 3]));
        pos += o > 0;
        neg += o < 0;
        if (o == 0) zeros[n_zero++] = s;
      }
      if (pos > 0 && neg > 0) continue;
      const Vec3 at = plane_crossing(corner(1 - side, y, y.base[0]), corner(1 - side, y, y.base[1]),
                                     corner(1 - side, y, y.base[2]), p, q);
      if (n_zero == 2) {  // through y's corner: that vertex lies inside edge e
        const int s0 = zeros[0], s1 = zeros[1];
        const int shared = (s0 + 1) % 3 == s1 ? t[s1] : t[s0];
        note(found, vertex_point(1 - side, y.corners[shared], e, -1), side, {e}, sides_at(y, shared), false);
      } else if (n_zero == 1 && side_index(y, t[zeros[0]], t[(zeros[0] + 1) % 3]) >= 0) {  // through one of y's sides
        const int f = y.side_edges[side_index(y, t[zeros[0]], t[(zeros[0] + 1) % 3])];
        note(found, edge_edge_point(side, e, f, at), side, {e}, {f}, false);
      } else {
        note(found, edge_face_point(side, e, y_index, at), side, {e}, {}, true);
      }
      return;
    }
  }

  bool on_one_real_side(const Found& u, const Found& w, int side) const {
    for (int e : u.sides[side])
      if (e < real_edges_[side] && w.sides[side].count(e)) return true;
    return false;
  }

  void cross(int pa, int pb) {
    const Piece& A = piece(0, pa);
    const Piece& B = piece(1, pb);
    if (!A.box.meets(B.box)) return;
    const Vec3 *plane[2][3] = {{&corner(0, A, A.base[0]), &corner(0, A, A.base[1]), &corner(0, A, A.base[2])},
                               {&corner(1, B, B.base[0]), &corner(1, B, B.base[1]), &corner(1, B, B.base[2])}};
    const Piece* pieces[2] = {&A, &B};
    const int indices[2] = {pa, pb};
    // Which corners of each lie in the other's plane (sign 0), and on which side the others are.
    std::vector<int> sign[2];
    for (int side = 0; side < 2; ++side) {
      const Piece& x = *pieces[side];
      const Vec3* const* pl = plane[1 - side];
      for (int c = 0; c < n_corners(x); ++c) sign[side].push_back(orient3d(*pl[0], *pl[1], *pl[2], corner(side, x, c)));
    }
    if (std::all_of(sign[1].begin(), sign[1].end(), [](int s) { return s == 0; })) {
      // One plane: the imprint's business — it handles planar faces and identical ones.
      if ((!A.whole_face || !B.whole_face) && !overlapping_.count({A.face, B.face}))
        throw DegenerateContact("A face " + std::to_string(A.face) + " and B face " + std::to_string(B.face) +
                                " lie in one plane where one of them is not planar: this coplanar contact is "
                                "not handled yet");
      return;
    }
    std::map<int, Found> found;
    for (int side = 0; side < 2; ++side) {
      const Piece& x = *pieces[side];
      const Piece& y = *pieces[1 - side];
      const int n = n_corners(x);
      for (int c = 0; c < n; ++c)
        if (sign[side][c] == 0) corner_in_plane(side, x, c, y, found);
      for (int k = 0; k < n; ++k)
        if (sign[side][k] * sign[side][(k + 1) % n] < 0) side_through_plane(side, x, k, indices[1 - side], found);
    }
    if (found.size() < 2) return;  // apart, or touching at one point
    std::vector<int> order;
    for (const auto& [point, f] : found) order.push_back(point);
    const Vec3 d = OpenMesh::cross(piece_normal(mesh_[0], A), piece_normal(mesh_[1], B));
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return OpenMesh::dot(out_.points[x].position, d) < OpenMesh::dot(out_.points[y].position, d);
    });
    // Convex pieces meet in one segment, through every point found; concave ones in several, told
    // apart only when every point is a plain crossing.
    const bool convex = A.convex && B.convex;
    if (!convex && std::any_of(order.begin(), order.end(), [&](int p) { return !found[p].crossing; }))
      throw DegenerateContact("a concave face (A face " + std::to_string(A.face) + " or B face " + std::to_string(B.face) +
                              ") meets the other mesh at a contact point: not handled yet");
    if (!convex && order.size() % 2 == 1)
      throw DegenerateContact("an odd number of crossings between A face " + std::to_string(A.face) + " and B face " +
                              std::to_string(B.face));
    for (std::size_t k = 0; k + 1 < order.size(); k += convex ? 1 : 2) {
      const Found& u = found[order[k]];
      const Found& w = found[order[k + 1]];
      add_segment(order[k], order[k + 1], on_one_real_side(u, w, 0) ? -1 : A.face, on_one_real_side(u, w, 1) ? -1 : B.face);
    }
  }

  const Mesh* input_[2];
  Prepared mesh_[2];
  int real_edges_[2];
  MeshIntersection out_;
  std::map<Key, int> key_;
  std::map<std::pair<int, int>, std::array<int, 2>> segments_;  // (point, point) -> (face of A, face of B)
  std::set<std::pair<int, int>> overlapping_;
  const ProgressTick& tick_;
};

}  // namespace

MeshIntersection intersect_with_contacts(const Mesh& a, const Mesh& b, const ProgressTick& tick) {
  return ContactIntersector(a, b, tick).run();
}

}  // namespace airclay
