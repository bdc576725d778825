#include "modelling/coplanar_contact.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/bvh.hpp"
#include "core/polygon.hpp"
#include "modelling/exact_predicates.hpp"

namespace airclay {
namespace {

struct FaceInfo {
  std::vector<int> vertices;  // in order
  std::vector<int> edges;     // edge k runs from vertices[k] to vertices[k + 1]
  std::optional<std::array<int, 3>> base;
  bool planar = false;
};

FaceInfo face_info(const Mesh& mesh, const std::vector<Vec3>& points, int face) {
  FaceInfo info;
  for (auto h : mesh.fh_range(Mesh::FaceHandle(face))) {
    info.vertices.push_back(mesh.from_vertex_handle(h).idx());
    info.edges.push_back(mesh.edge_handle(h).idx());
  }
  info.base = spanning_corners(points, info.vertices);
  info.planar = info.base && is_planar(points, info.vertices, *info.base);
  return info;
}

std::vector<Vec3> points_of(const Mesh& mesh) {
  std::vector<Vec3> p;
  p.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) p.push_back(mesh.point(v));
  return p;
}

// A planar face seen in the coordinate plane its normal is most along.
struct Polygon2 {
  std::vector<Vec3> corners;
  int i = 0, j = 1;
  int turn = 0;  // the sign of its orientation in that plane; 0: not strictly convex there

  int side(std::size_t k, const Vec3& w) const {  // > 0 inside edge k's half-plane
    return turn * orient2d(corners[k], corners[(k + 1) % corners.size()], w, i, j);
  }
};

Polygon2 polygon2(const std::vector<Vec3>& corners, int i, int j) {
  Polygon2 p{corners, i, j, 0};
  const std::size_t n = corners.size();
  for (std::size_t k = 0; k < n; ++k) {  // convex: every turn the same way (straight corners allowed)
    const int o = orient2d(corners[k], corners[(k + 1) % n], corners[(k + 2) % n], i, j);
    if (o == 0) continue;
    if (p.turn != 0 && o != p.turn) return Polygon2{corners, i, j, 0};
    p.turn = o;
  }
  return p;
}

// A convex piece of a planar face: the whole face when it is convex, else one triangle of it (a
// concave face is cut for the overlap only). Its corners are the face's corners local[k]; side k
// (local[k] -> local[k + 1]) is the face's edge side[k] (a face-local index) or, below 0, a virtual
// diagonal -1 - id, inside the face: overlaps on both sides of it meet there, and their outline
// pieces along it are counted twice and dropped (the contact runs on across it).
struct Piece2 {
  Polygon2 poly;
  std::vector<int> local, side;
};

// Where w is with respect to a convex polygon: outside, inside, on edge k's inside, or on corner k.
struct Place {
  enum Kind { Outside, Inside, OnEdge, OnCorner } kind = Outside;
  int index = -1;
};

Place place(const Polygon2& poly, const Vec3& w) {
  const std::size_t n = poly.corners.size();
  for (std::size_t k = 0; k < n; ++k)
    if (poly.corners[k] == w) return {Place::OnCorner, int(k)};
  int on = -1;
  for (std::size_t k = 0; k < n; ++k) {
    const int s = poly.side(k, w);
    if (s < 0) return {};
    if (s == 0) {  // on edge k's line; with straight corners, on the segment that holds it
      const Vec3& a = poly.corners[k];
      const Vec3& b = poly.corners[(k + 1) % n];
      const bool between = std::min(a[poly.i], b[poly.i]) <= w[poly.i] && w[poly.i] <= std::max(a[poly.i], b[poly.i]) &&
                           std::min(a[poly.j], b[poly.j]) <= w[poly.j] && w[poly.j] <= std::max(a[poly.j], b[poly.j]);
      if (between) on = int(k);
    }
  }
  return on >= 0 ? Place{Place::OnEdge, on} : Place{Place::Inside, -1};
}

bool proper_crossing(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, int i, int j) {
  return orient2d(p, q, r, i, j) * orient2d(p, q, s, i, j) < 0 && orient2d(r, s, p, i, j) * orient2d(r, s, q, i, j) < 0;
}

// Where segments p q and r s cross (they do, properly), in extended precision rounded once.
Vec3 crossing_point(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, int i, int j) {
  using L = long double;
  const L dx = L(q[i]) - L(p[i]), dy = L(q[j]) - L(p[j]);
  const L ex = L(s[i]) - L(r[i]), ey = L(s[j]) - L(r[j]);
  const L t = ((L(r[i]) - L(p[i])) * ey - (L(r[j]) - L(p[j])) * ex) / (dx * ey - dy * ex);
  Vec3 x;
  for (int k = 0; k < 3; ++k) x[k] = double(L(p[k]) + t * (L(q[k]) - L(p[k])));
  return x;
}

// One corner of an overlap, with what it is in the input: which edges of the two faces (local
// indices) it lies on, and its point.
struct OverlapCorner {
  int point = -1;
  Vec3 position;
  std::vector<int> edges_a, edges_b;
  bool crossing = false;  // where two sides cross properly (not an input vertex)
};

bool share(const std::vector<int>& x, const std::vector<int>& y) {
  for (int e : x)
    if (std::find(y.begin(), y.end(), e) != y.end()) return true;
  return false;
}

class ContactFinder {
 public:
  ContactFinder(const Mesh& a, const Mesh& b) : mesh_{&a, &b}, points_{points_of(a), points_of(b)} {}

  MeshIntersection run() {
    const FaceBvh bvh_b(*mesh_[1]);
    std::map<int, FaceInfo> info_b;
    for (auto fa : mesh_[0]->faces()) {
      Bounds box;
      for (auto v : mesh_[0]->fv_range(fa)) box.extend(mesh_[0]->point(v));
      const auto near = bvh_b.faces_in_box(box);
      if (near.empty()) continue;
      const FaceInfo ia = face_info(*mesh_[0], points_[0], fa.idx());
      if (!ia.base) continue;
      for (auto fb : near) {
        auto it = info_b.find(fb.idx());
        if (it == info_b.end()) it = info_b.emplace(fb.idx(), face_info(*mesh_[1], points_[1], fb.idx())).first;
        overlap(fa.idx(), ia, fb.idx(), it->second);
      }
    }
    for (const auto& [key, count] : chord_count_)
      if (count == 1) {
        const auto [side, face, p, q] = key;
        out_.segments.push_back({side == 0 ? face : -1, side == 1 ? face : -1, p, q});
      }
    drop_unused_diagonal_points();
    return std::move(out_);
  }

 private:
  const Vec3& at(int side, int vertex) const { return points_[side][vertex]; }

  // A crossing on a diagonal that no curve segment uses lies inside the contact: not a point of the
  // intersection (two diagonals' crossing always is one).
  // A crossing of an edge with the other face's diagonal has the curve along that edge on both sides:
  // the two pieces are one (the rest of the intersection, which sees whole faces, makes them one).
  void drop_unused_diagonal_points() {
    for (bool merged = true; merged;) {
      merged = false;
      std::vector<std::vector<std::size_t>> at(out_.points.size());
      for (std::size_t g = 0; g < out_.segments.size(); ++g)
        at[out_.segments[g].from].push_back(g), at[out_.segments[g].to].push_back(g);
      for (std::size_t k = 0; k < out_.points.size() && !merged; ++k) {
        if (!on_diagonal_[k] || at[k].size() != 2) continue;
        IntersectionSegment& u = out_.segments[at[k][0]];
        const IntersectionSegment w = out_.segments[at[k][1]];
        if (u.face_a != w.face_a || u.face_b != w.face_b) continue;
        u = {u.face_a, u.face_b, u.from == int(k) ? u.to : u.from, w.from == int(k) ? w.to : w.from};
        out_.segments.erase(out_.segments.begin() + std::ptrdiff_t(at[k][1]));
        merged = true;
      }
    }
    std::vector<char> used(out_.points.size(), 0);
    for (const IntersectionSegment& g : out_.segments) used[g.from] = used[g.to] = 1;
    std::vector<int> index(out_.points.size(), -1);
    std::vector<IntersectionPoint> kept;
    for (std::size_t k = 0; k < out_.points.size(); ++k)
      if (used[k] || !on_diagonal_[k]) index[k] = int(kept.size()), kept.push_back(out_.points[k]);
    out_.points = std::move(kept);
    for (IntersectionSegment& g : out_.segments) g.from = index[g.from], g.to = index[g.to];
  }

  std::vector<Vec3> corners(int side, const FaceInfo& f) const {
    std::vector<Vec3> c;
    for (int v : f.vertices) c.push_back(at(side, v));
    return c;
  }

  void overlap(int fa, const FaceInfo& ia, int fb, const FaceInfo& ib) {
    if (!ib.base) return;
    const std::vector<Vec3> ca = corners(0, ia), cb = corners(1, ib);
    if (const std::optional<bool> same = identical(ca, cb)) {  // any shape, planar or not
      out_.overlaps.push_back({fa, fb, *same, ca});
      return;
    }
    const Vec3& b0 = at(0, ia.vertices[(*ia.base)[0]]);
    const Vec3& b1 = at(0, ia.vertices[(*ia.base)[1]]);
    const Vec3& b2 = at(0, ia.vertices[(*ia.base)[2]]);
    for (int v : ib.vertices)
      if (orient3d(b0, b1, b2, at(1, v)) != 0) return;  // not in A's face's plane (or A's face is not planar)
    const Vec3 normal_a = newell_normal(ca);
    const bool same = OpenMesh::dot(normal_a, newell_normal(cb)) > 0;
    const int k = dominant_axis(normal_a);
    const Polygon2 pa = polygon2(ca, (k + 1) % 3, (k + 2) % 3), pb = polygon2(cb, (k + 1) % 3, (k + 2) % 3);
    if (!ia.planar || !ib.planar) {
      if (touches(pa, pb))
        throw DegenerateContact("A face " + std::to_string(fa) + " and B face " + std::to_string(fb) +
                                " lie in one plane and touch, and one is not planar: this coplanar contact is not "
                                "handled yet");
      return;
    }
    for (const Piece2& qa : pieces(0, fa, pa))
      for (const Piece2& qb : pieces(1, fb, pb)) overlap_pieces(fa, ia, qa, fb, ib, qb, same);
  }

  // The convex pieces of a planar face (seen as `whole`, in its projection plane).
  std::vector<Piece2> pieces(int side, int face, const Polygon2& whole) {
    const int n = int(whole.corners.size());
    if (whole.turn != 0) {  // convex: itself, every side an edge
      Piece2 p{whole, {}, {}};
      for (int k = 0; k < n; ++k) p.local.push_back(k), p.side.push_back(k);
      return {p};
    }
    std::vector<Piece2> out;
    const std::vector<uint32_t> tri = triangulate_polygon(whole.corners);
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
      Piece2 p;
      for (int k = 0; k < 3; ++k) p.local.push_back(int(tri[t + k]));
      std::vector<Vec3> corners;
      for (int k = 0; k < 3; ++k) {
        const int u = p.local[k], v = p.local[(k + 1) % 3];
        corners.push_back(whole.corners[u]);
        if ((u + 1) % n == v) p.side.push_back(u);
        else if ((v + 1) % n == u) p.side.push_back(v);
        else {
          const auto key = std::make_tuple(side, face, std::min(u, v), std::max(u, v));
          auto it = diagonal_id_.emplace(key, int(diagonal_id_.size())).first;
          p.side.push_back(-1 - it->second);
        }
      }
      p.poly = polygon2(corners, whole.i, whole.j);
      if (p.poly.turn != 0) out.push_back(std::move(p));  // a sliver of collinear corners covers nothing
    }
    return out;
  }

  void overlap_pieces(int fa, const FaceInfo& ia, const Piece2& qa, int fb, const FaceInfo& ib, const Piece2& qb, bool same) {
    std::vector<OverlapCorner> o = overlap_corners(fa, ia, qa, fb, ib, qb);
    const Polygon2& pa = qa.poly;
    if (!positive_area(o, pa.i, pa.j)) return;  // touching along an edge or at a point only
    order_around_centre(o, pa.i, pa.j, pa.turn);
    CoplanarOverlap overlap{fa, fb, same, {}};
    for (const OverlapCorner& c : o) overlap.outline.push_back(c.position);
    out_.overlaps.push_back(std::move(overlap));
    for (std::size_t n = 0; n < o.size(); ++n) {  // the outline's sides that are not edges already
      const OverlapCorner& u = o[n];
      const OverlapCorner& w = o[(n + 1) % o.size()];
      if (!share(u.edges_a, w.edges_a)) ++chord_count_[{0, fa, std::min(u.point, w.point), std::max(u.point, w.point)}];
      if (!share(u.edges_b, w.edges_b)) ++chord_count_[{1, fb, std::min(u.point, w.point), std::max(u.point, w.point)}];
    }
  }

  // The same corners in the same cyclic order (true: same orientation) or in the reverse one (false).
  static std::optional<bool> identical(const std::vector<Vec3>& ca, const std::vector<Vec3>& cb) {
    const std::size_t n = ca.size();
    if (cb.size() != n) return std::nullopt;
    for (int same = 1; same >= 0; --same)
      for (std::size_t start = 0; start < n; ++start) {
        bool all = true;
        for (std::size_t k = 0; k < n && all; ++k) all = ca[k] == cb[same ? (start + k) % n : (start + n - k) % n];
        if (all) return same == 1;
      }
    return std::nullopt;
  }

  // Whether two polygons of one plane share any point (for refusing what the imprint cannot do).
  bool touches(const Polygon2& pa, const Polygon2& pb) const {
    const std::size_t na = pa.corners.size(), nb = pb.corners.size();
    for (std::size_t x = 0; x < na; ++x)
      for (std::size_t y = 0; y < nb; ++y) {
        const Vec3 &p = pa.corners[x], &q = pa.corners[(x + 1) % na], &r = pb.corners[y], &s = pb.corners[(y + 1) % nb];
        const int o1 = orient2d(p, q, r, pa.i, pa.j), o2 = orient2d(p, q, s, pa.i, pa.j);
        const int o3 = orient2d(r, s, p, pa.i, pa.j), o4 = orient2d(r, s, q, pa.i, pa.j);
        if (o1 * o2 <= 0 && o3 * o4 <= 0) return true;  // crossing or touching (collinear overlap counted too)
      }
    return false;  // no boundaries meet: disjoint, or one inside the other (ignored: both concave is rare)
  }

  // The corners of two convex pieces' overlap: each piece's corners inside or on the other, and
  // their sides' crossings. Edge lists hold the faces' real edges only (face-local indices), so a
  // side along a diagonal is counted as a chord.
  std::vector<OverlapCorner> overlap_corners(int fa, const FaceInfo& ia, const Piece2& qa, int fb, const FaceInfo& ib,
                                             const Piece2& qb) {
    const Polygon2 &pa = qa.poly, &pb = qb.poly;
    std::vector<OverlapCorner> o;
    const int na = int(ia.vertices.size()), nb = int(ib.vertices.size());
    const int ka = int(qa.local.size()), kb = int(qb.local.size());
    std::vector<char> b_taken(kb, 0);
    for (int c = 0; c < ka; ++c) {  // A's corners inside or on B's piece
      const Place where = place(pb, pa.corners[c]);
      if (where.kind == Place::Outside) continue;
      const int ca = qa.local[c];
      OverlapCorner corner{-1, pa.corners[c], {(ca + na - 1) % na, ca}, {}};
      IntersectionPoint p;
      p.position = pa.corners[c];
      p.vertex[0] = ia.vertices[ca];
      if (where.kind == Place::OnCorner) {
        const int cb = qb.local[where.index];
        p.vertex[1] = ib.vertices[cb];
        b_taken[where.index] = 1;
        corner.edges_b = {(cb + nb - 1) % nb, cb};
      } else if (where.kind == Place::OnEdge && qb.side[where.index] >= 0) {
        p.edge_mesh = 1;
        p.edge = ib.edges[qb.side[where.index]];
        corner.edges_b = {qb.side[where.index]};
      }
      corner.point = add_point(p);
      o.push_back(std::move(corner));
    }
    for (int d = 0; d < kb; ++d) {  // B's corners inside or on A's piece
      if (b_taken[d]) continue;
      const Place where = place(pa, pb.corners[d]);
      if (where.kind == Place::Outside) continue;
      const int cb = qb.local[d];
      OverlapCorner corner{-1, pb.corners[d], {}, {(cb + nb - 1) % nb, cb}};
      IntersectionPoint p;
      p.position = pb.corners[d];
      p.vertex[1] = ib.vertices[cb];
      if (where.kind == Place::OnCorner) {  // an A corner the A loop did not take (cannot happen: it takes all)
        p.vertex[0] = ia.vertices[qa.local[where.index]];
        const int ca = qa.local[where.index];
        corner.edges_a = {(ca + na - 1) % na, ca};
      } else if (where.kind == Place::OnEdge && qa.side[where.index] >= 0) {
        p.edge_mesh = 0;
        p.edge = ia.edges[qa.side[where.index]];
        corner.edges_a = {qa.side[where.index]};
      }
      corner.point = add_point(p);
      o.push_back(std::move(corner));
    }
    for (int x = 0; x < ka; ++x)  // sides crossing in the plane
      for (int y = 0; y < kb; ++y) {
        const Vec3 &p = pa.corners[x], &q = pa.corners[(x + 1) % ka], &r = pb.corners[y], &s = pb.corners[(y + 1) % kb];
        if (!proper_crossing(p, q, r, s, pa.i, pa.j)) continue;
        const int ea = qa.side[x], eb = qb.side[y];  // face-local edges, or diagonals below 0
        IntersectionPoint ip;
        ip.position = crossing_point(p, q, r, s, pa.i, pa.j);
        std::tuple<int, int, int> key;
        if (ea >= 0 && eb >= 0) {
          ip.edge_mesh = 0, ip.edge = ia.edges[ea], ip.other_edge = ib.edges[eb];
          key = {2, ip.edge, ip.other_edge};
        } else if (ea >= 0) {  // A's edge across B's diagonal: inside B's face
          ip.edge_mesh = 0, ip.edge = ia.edges[ea], ip.face = fb;
          key = {3, ip.edge, -1 - eb};
        } else if (eb >= 0) {  // B's edge across A's diagonal: inside A's face
          ip.edge_mesh = 1, ip.edge = ib.edges[eb], ip.face = fa;
          key = {4, -1 - ea, ip.edge};
        } else {  // two diagonals: inside both faces, inside the contact (no curve through it)
          key = {5, -1 - ea, -1 - eb};
        }
        std::vector<int> on_a, on_b;
        if (ea >= 0) on_a.push_back(ea);
        if (eb >= 0) on_b.push_back(eb);
        o.push_back({add_point(ip, key), ip.position, on_a, on_b, true});
      }
    return o;
  }

  // Positive area: certain when two edges cross properly; otherwise the corners are input points and
  // the exact test decides.
  static bool positive_area(const std::vector<OverlapCorner>& o, int i, int j) {
    if (o.size() < 3) return false;
    for (const OverlapCorner& c : o)
      if (c.edges_a.size() <= 1 && c.edges_b.size() <= 1 && c.crossing) return true;  // a crossing point
    for (std::size_t k = 2; k < o.size(); ++k)
      if (orient2d(o[0].position, o[1].position, o[k].position, i, j) != 0) return true;
    return false;
  }

  // The overlap is convex: its corners in order of angle about their centre, turning like A's face.
  static void order_around_centre(std::vector<OverlapCorner>& o, int i, int j, int turn) {
    double cx = 0, cy = 0;
    for (const OverlapCorner& c : o) cx += c.position[i], cy += c.position[j];
    cx /= double(o.size());
    cy /= double(o.size());
    std::sort(o.begin(), o.end(), [&](const OverlapCorner& u, const OverlapCorner& w) {
      const double au = std::atan2(u.position[j] - cy, u.position[i] - cx);
      const double aw = std::atan2(w.position[j] - cy, w.position[i] - cx);
      return turn > 0 ? au < aw : au > aw;
    });
  }

  // One point per input vertex or crossing, whichever overlap finds it first (a crossing's key
  // names its two sides, edges or diagonals).
  int add_point(const IntersectionPoint& p, std::optional<std::tuple<int, int, int>> crossing = std::nullopt) {
    std::tuple<int, int, int> key;
    if (crossing) key = *crossing;
    else if (p.vertex[0] >= 0) key = {0, p.vertex[0], 0};
    else if (p.vertex[1] >= 0) key = {1, p.vertex[1], 0};
    else key = {2, p.edge, p.other_edge};
    if (p.vertex[1] >= 0 && p.vertex[0] < 0) {
      if (auto it = b_vertex_point_.find(p.vertex[1]); it != b_vertex_point_.end()) return it->second;
    }
    auto [it, fresh] = point_index_.emplace(key, int(out_.points.size()));
    if (fresh) {
      out_.points.push_back(p);
      on_diagonal_.push_back(std::get<0>(key) >= 3);
    } else {  // the same point seen from another face pair may know more about it
      IntersectionPoint& known = out_.points[it->second];
      if (known.vertex[1] < 0) known.vertex[1] = p.vertex[1];
      if (known.edge < 0 && p.edge >= 0) known.edge_mesh = p.edge_mesh, known.edge = p.edge;
    }
    if (p.vertex[1] >= 0) b_vertex_point_[p.vertex[1]] = it->second;
    return it->second;
  }

  const Mesh* mesh_[2];
  std::vector<Vec3> points_[2];
  std::map<std::tuple<int, int, int>, int> point_index_;
  std::map<int, int> b_vertex_point_;
  std::map<std::tuple<int, int, int, int>, int> chord_count_;  // (side, face, point, point) -> overlaps
  std::map<std::tuple<int, int, int, int>, int> diagonal_id_;  // (side, face, corner, corner) -> id
  std::vector<char> on_diagonal_;  // per point: a crossing with a diagonal (dropped when no curve uses it)
  MeshIntersection out_;
};

}  // namespace

MeshIntersection find_coplanar_contacts(const Mesh& a, const Mesh& b) { return ContactFinder(a, b).run(); }

bool inside_outline(const CoplanarOverlap& overlap, const Vec3& p) {
  // Any shape (an identical pair's outline is the faces', concave or not); a point on a side counts:
  // only sides inside the contact pass through a polygon's inside.
  const int k = dominant_axis(newell_normal(overlap.outline));
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  double size = 0;
  for (const Vec3& c : overlap.outline)
    size = std::max({size, std::abs(c[i] - overlap.outline[0][i]), std::abs(c[j] - overlap.outline[0][j])});
  return inside_or_on(overlap.outline, p, i, j, 1e-12 * size);
}

}  // namespace airclay
