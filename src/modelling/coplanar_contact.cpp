#include "modelling/coplanar_contact.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/bvh.hpp"
#include "core/polygon.hpp"
#include "modelling/exact_predicates.hpp"
#include "modelling/plane_polygon.hpp"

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
  PlanePoint what;  // exactly: the input point, or the two edges crossing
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
    return std::move(out_);
  }

 private:
  const Vec3& at(int side, int vertex) const { return points_[side][vertex]; }

  std::vector<Vec3> corners(int side, const FaceInfo& f) const {
    std::vector<Vec3> c;
    for (int v : f.vertices) c.push_back(at(side, v));
    return c;
  }

  void overlap(int fa, const FaceInfo& ia, int fb, const FaceInfo& ib) {
    if (!ib.base) return;
    const std::vector<Vec3> ca = corners(0, ia), cb = corners(1, ib);
    if (const std::optional<bool> same = identical(ca, cb)) {  // any shape, planar or not
      const int k = dominant_axis(newell_normal(ca));
      out_.overlaps.push_back({fa, fb, *same, ca, (k + 1) % 3, (k + 2) % 3});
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
    if (!ia.planar || !ib.planar || pa.turn == 0 || pb.turn == 0) {
      if (touches(pa, pb))
        throw DegenerateContact("A face " + std::to_string(fa) + " and B face " + std::to_string(fb) +
                                " lie in one plane and touch, and one is not a planar convex polygon: this coplanar "
                                "contact is not handled yet");
      return;
    }
    std::vector<OverlapCorner> o = overlap_corners(ia, pa, ib, pb);
    if (!positive_area(o, pa.i, pa.j)) return;  // touching along an edge or at a point only
    order_around_centre(o, pa.i, pa.j, pa.turn);
    CoplanarOverlap overlap{fa, fb, same, {}, pa.i, pa.j};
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

  std::vector<OverlapCorner> overlap_corners(const FaceInfo& ia, const Polygon2& pa, const FaceInfo& ib,
                                             const Polygon2& pb) {
    std::vector<OverlapCorner> o;
    const int na = int(ia.vertices.size()), nb = int(ib.vertices.size());
    std::vector<char> b_taken(nb, 0);
    for (int c = 0; c < na; ++c) {  // A's corners inside or on B's face
      const PointPlace where = place(pb, pa.corners[c]);
      if (where.kind == PointPlace::Outside) continue;
      OverlapCorner corner{-1, pa.corners[c], {(c + na - 1) % na, c}, {}, {false, pa.corners[c]}};
      IntersectionPoint p;
      p.position = pa.corners[c];
      p.vertex[0] = ia.vertices[c];
      if (where.kind == PointPlace::OnCorner) {
        p.vertex[1] = ib.vertices[where.index];
        b_taken[where.index] = 1;
        corner.edges_b = {(where.index + nb - 1) % nb, where.index};
      } else if (where.kind == PointPlace::OnEdge) {
        p.edge_mesh = 1;
        p.edge = ib.edges[where.index];
        corner.edges_b = {where.index};
      }
      corner.point = add_point(p);
      o.push_back(std::move(corner));
    }
    for (int d = 0; d < nb; ++d) {  // B's corners inside or on A's face
      if (b_taken[d]) continue;
      const PointPlace where = place(pa, pb.corners[d]);
      if (where.kind == PointPlace::Outside) continue;
      OverlapCorner corner{-1, pb.corners[d], {}, {(d + nb - 1) % nb, d}, {false, pb.corners[d]}};
      IntersectionPoint p;
      p.position = pb.corners[d];
      p.vertex[1] = ib.vertices[d];
      if (where.kind == PointPlace::OnEdge) {
        p.edge_mesh = 0;
        p.edge = ia.edges[where.index];
        corner.edges_a = {where.index};
      }
      corner.point = add_point(p);
      o.push_back(std::move(corner));
    }
    for (int x = 0; x < na; ++x)  // edges crossing in the plane
      for (int y = 0; y < nb; ++y) {
        const Vec3 &p = pa.corners[x], &q = pa.corners[(x + 1) % na], &r = pb.corners[y], &s = pb.corners[(y + 1) % nb];
        if (!proper_crossing(p, q, r, s, pa.i, pa.j)) continue;
        IntersectionPoint ip;
        ip.position = crossing_point(p, q, r, s, pa.i, pa.j);
        ip.edge_mesh = 0;
        ip.edge = ia.edges[x];
        ip.other_edge = ib.edges[y];
        o.push_back({add_point(ip), ip.position, {x}, {y}, {true, p, q, r, s}});
      }
    return o;
  }

  // Positive area: certain when two edges cross properly; otherwise the corners are input points and
  // the exact test decides.
  static bool positive_area(const std::vector<OverlapCorner>& o, int i, int j) {
    if (o.size() < 3) return false;
    for (const OverlapCorner& c : o)
      if (c.edges_a.size() == 1 && c.edges_b.size() == 1) return true;  // a crossing point
    for (std::size_t k = 2; k < o.size(); ++k)
      if (orient2d(o[0].position, o[1].position, o[k].position, i, j) != 0) return true;
    return false;
  }

  // The overlap is convex: its corners in order round it, turning like A's face (exactly: sorted by
  // angle in floating point, a sliver's corners came out crossed and the outline's sides with them).
  static void order_around_centre(std::vector<OverlapCorner>& o, int i, int j, int turn) {
    std::vector<PlanePoint> what;
    for (const OverlapCorner& c : o) what.push_back(c.what);
    std::vector<OverlapCorner> ordered;
    for (int k : convex_order(what, i, j, turn)) ordered.push_back(std::move(o[std::size_t(k)]));
    o = std::move(ordered);
  }

  // One point per input vertex or crossing, whichever overlap finds it first.
  int add_point(const IntersectionPoint& p) {
    std::tuple<int, int, int> key;
    if (p.vertex[0] >= 0) key = {0, p.vertex[0], 0};
    else if (p.vertex[1] >= 0) key = {1, p.vertex[1], 0};
    else key = {2, p.edge, p.other_edge};
    if (p.vertex[1] >= 0 && p.vertex[0] < 0) {
      if (auto it = b_vertex_point_.find(p.vertex[1]); it != b_vertex_point_.end()) return it->second;
    }
    auto [it, fresh] = point_index_.emplace(key, int(out_.points.size()));
    if (fresh) {
      out_.points.push_back(p);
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
  MeshIntersection out_;
};

}  // namespace

MeshIntersection find_coplanar_contacts(const Mesh& a, const Mesh& b) { return ContactFinder(a, b).run(); }

bool inside_outline(const CoplanarOverlap& overlap, const Vec3& p) {
  const int i = overlap.axis_i, j = overlap.axis_j;
  const std::size_t m = overlap.outline.size();
  int sign = 0;
  for (std::size_t e = 0; e < m; ++e) {
    const Vec3& a = overlap.outline[e];
    const Vec3& b = overlap.outline[(e + 1) % m];
    const double c = (b[i] - a[i]) * (p[j] - a[j]) - (b[j] - a[j]) * (p[i] - a[i]);
    const int s = c > 0 ? 1 : c < 0 ? -1 : 0;
    if (s == 0) continue;  // on a side: only sides inside the contact can pass through a polygon's inside
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

}  // namespace airclay
