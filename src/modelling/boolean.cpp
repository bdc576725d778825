#include "modelling/boolean.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <future>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <OpenMesh/Core/System/omstream.hh>

#include "core/mesh_build.hpp"
#include "core/mesh_checks.hpp"
#include "core/polygon.hpp"
#include "modelling/contact_triangulation.hpp"
#include "modelling/coplanar_contact.hpp"
#include "modelling/exact_predicates.hpp"
#include "modelling/face_frame.hpp"
#include "modelling/pinched_vertices.hpp"
#include "modelling/plane_polygon.hpp"
#include "modelling/rounding_snap.hpp"
#include "modelling/split_mesh.hpp"

namespace airclay {
namespace {

using namespace split;

// Whether w lies inside the polygon of these 2D corners (even-odd crossings of a ray; floating
// point: it shapes polygons and finds a polygon around a point well inside it, it decides nothing
// about inside and outside of the other mesh).
bool inside_even_odd(const std::vector<std::array<double, 2>>& c, std::array<double, 2> w) {
  bool in = false;
  for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
    const auto& a = c[i];
    const auto& b = c[j];
    if ((a[1] > w[1]) != (b[1] > w[1]) && w[0] < (b[0] - a[0]) * (w[1] - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

// The two vertices of an edge the intersection names: one of the mesh's own (id < n_edges) or, id
// n_edges + k, the k-th virtual edge (a non-planar face's diagonal) of mesh `side`.
std::array<int, 2> edge_ends(const Mesh& mesh, const MeshIntersection& x, int side, int edge) {
  if (edge < int(mesh.n_edges())) {
    const auto h = mesh.halfedge_handle(Mesh::EdgeHandle(edge), 0);
    return {mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()};
  }
  const VirtualEdge& e = x.virtual_edges[side][std::size_t(edge - int(mesh.n_edges()))];
  return {e.from, e.to};
}

class Splitter {
 public:
  Splitter(const Mesh& mesh, const Mesh& other, int side, const MeshIntersection& x, bool contacts)
      : mesh_(mesh), other_(other), side_(side), x_(x), contacts_(contacts) {
    for (std::size_t i = 0; i < x.points.size(); ++i) {
      const IntersectionPoint& p = x.points[i];
      // Inside one of this mesh's edges: a real one, or (id n_edges + k) a non-planar face's diagonal.
      if (const int edge = p.edge_of(side); edge >= 0) on_edge_[edge].push_back(int(i));
      if (p.vertex[side] >= 0) point_at_vertex_[p.vertex[side]] = int(i);
    }
    for (std::size_t s = 0; s < x.segments.size(); ++s) {
      const int face = side == 0 ? x.segments[s].face_a : x.segments[s].face_b;
      if (face >= 0) in_face_[face].push_back(int(s));
    }
    const int real = int(mesh.n_edges());
    for (std::size_t k = 0; k < x.virtual_edges[side].size(); ++k) diagonals_[x.virtual_edges[side][k].face].push_back(real + int(k));
  }

  // Curve left out of faces by split(): (segment, face).
  std::vector<std::pair<int, int>> take_dropped() { return std::move(dropped_); }

  PolygonList split(HugeVector<int>& whole) {
    PolygonList out;
    whole.assign(mesh_.n_faces(), -1);
    std::vector<Node> boundary;
    // Every face's corners (twice the edges of a closed mesh) and, at most, each curve point in the
    // two regions on either side of it in each of the two faces at its edge.
    out.reserve(mesh_.n_faces() + x_.segments.size(), 2 * mesh_.n_edges() + 4 * x_.points.size());
    std::vector<Mesh::HalfedgeHandle> sides;
    for (auto f : mesh_.faces()) {
      boundary.clear();
      bool touched = false;
      // From the face's first vertex (OpenMesh's face halfedge runs from the last corner to it), so a
      // face that comes through is listed as the input face is.
      sides.clear();
      for (auto h : mesh_.fh_range(f)) sides.push_back(h);
      std::rotate(sides.begin(), sides.begin() + 1, sides.end());
      for (auto h : sides) {
        const auto from = mesh_.from_vertex_handle(h), to = mesh_.to_vertex_handle(h);
        boundary.push_back({side_, from.idx()});
        // The crossing points on this side, in order from `from` to `to`.
        auto it = on_edge_.find(mesh_.edge_handle(h).idx());
        if (it == on_edge_.end()) continue;
        touched = true;
        std::vector<int> pts = it->second;
        sort_along_edge(pts, mesh_.edge_handle(h).idx(), mesh_.point(from), mesh_.point(to), f.idx());
        for (int p : pts) boundary.push_back({2, p});
      }
      auto seg = in_face_.find(f.idx());
      if (seg == in_face_.end()) {  // not cut (most faces): one polygon, and no copies made
        if (!touched) whole[f.idx()] = int(out.size());
        out.add(boundary, f.idx());
        continue;
      }
      std::vector<std::vector<Node>> regions{boundary};
      {
        std::vector<std::vector<Node>> loops;
        for (std::vector<Node>& chord : chords(f.idx(), seg->second, boundary, loops)) {
          if (chord.front() == chord.back()) {  // pinned to the boundary: bridged like a loop, in turn
            chord.pop_back();
            bridge(f, regions, std::move(chord), {});
          } else {
            cut(f, regions, chord);
          }
        }
        // Largest first: a loop that holds others (a bowl's rim and its inside, cut flat) is bridged
        // before them, so each later one lies wholly inside one region; the bridges of each keep
        // clear of the loops still to come.
        const FacePlane plane = face_plane(f);
        std::vector<std::pair<double, std::size_t>> by_area;
        for (std::size_t k = 0; k < loops.size(); ++k) by_area.emplace_back(-std::abs(plane_area(plane, loops[k])), k);
        std::sort(by_area.begin(), by_area.end());
        std::vector<std::vector<Node>> pending;
        for (const auto& [area, k] : by_area) pending.push_back(std::move(loops[k]));
        for (std::size_t k = 0; k < pending.size(); ++k)
          bridge(f, regions, pending[k], std::span<const std::vector<Node>>(pending).subspan(k + 1));
      }
      if (auto d = diagonals_.find(f.idx()); d != diagonals_.end() && visibly_non_planar(f))
        for (int edge : d->second) cut_along_diagonal(f, regions, edge);
      for (auto& r : regions) {
        if (r.size() < 3)
          throw DegenerateContact("cutting face " + std::to_string(f.idx()) + " of " + (side_ == 0 ? "A" : "B") +
                                  " leaves a sliver with fewer than three corners (a touching contact)");
        out.add(r, f.idx());
      }
    }
    return out;
  }

 private:
  // Orders the curve points inside edge `edge`, from `from` to `to`. Contact mode: points closer than
  // a millionth of the edge exactly, by what each is (modelling/exact_predicates compare_along), where
  // that is known for all of them;
  // else by the coordinate the edge runs most along, compared as computed (the edge's two faces get
  // exactly opposite orders), then by the projection, and a tie there is refused rather than
  // guessed (a wrong guess left results open). The perturbed path orders by the projection: the
  // tangent contacts it meets land on each other and are merged by position, and the coordinate order
  // turned the union of figure 4.14's cylinders into "not a manifold".
  void sort_along_edge(std::vector<int>& pts, int edge, const Vec3& from, const Vec3& to, int face) const {
    const Vec3 d = to - from;
    auto along = [&](int p) { return OpenMesh::dot(x_.points[p].position - from, d); };
    if (!contacts_ || pts.size() < 2) {
      sort_by_projection(pts, from, to);
      return;
    }
    std::vector<OnSegment> what;
    for (int p : pts)
      if (std::optional<OnSegment> w = definition(p, edge)) what.push_back(*w);
    auto refuse = [&] {
      throw DegenerateContact("two crossing points on one edge of face " + std::to_string(face) + " of " +
                              (side_ == 0 ? "A" : "B") + " are at one place under two names: not handled yet");
    };
    if (what.size() == pts.size()) {
      // Points well apart (a millionth of the edge) are ordered as computed; closer ones exactly.
      const double near = 1e-6 * OpenMesh::dot(d, d);
      auto compare = [&](std::size_t i, std::size_t j) {
        const double gap = along(pts[j]) - along(pts[i]);
        return std::abs(gap) > near ? (gap > 0 ? -1 : 1) : compare_along(from, to, what[i], what[j]);
      };
      std::vector<std::size_t> order(pts.size());
      for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
      std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return compare(i, j) < 0; });
      for (std::size_t k = 1; k < order.size(); ++k)
        if (compare(order[k - 1], order[k]) == 0) refuse();
      std::vector<int> sorted;
      for (std::size_t k : order) sorted.push_back(pts[k]);
      pts = std::move(sorted);
      return;
    }
    int k = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(d[c]) > std::abs(d[k])) k = c;
    const double sign = d[k] < 0 ? -1.0 : 1.0;
    std::sort(pts.begin(), pts.end(), [&](int p, int q) {
      const double cp = sign * x_.points[p].position[k], cq = sign * x_.points[q].position[k];
      return cp != cq ? cp < cq : along(p) < along(q);
    });
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (x_.points[pts[i - 1]].position[k] == x_.points[pts[i]].position[k] && along(pts[i - 1]) == along(pts[i]))
        throw DegenerateContact("two crossing points on one edge of face " + std::to_string(face) + " of " +
                                (side_ == 0 ? "A" : "B") + " are a rounding apart (faces nearly coplanar): not handled yet");
  }

  // Orders curve points on the segment from -> to by their computed positions' projection on it.
  void sort_by_projection(std::vector<int>& pts, const Vec3& from, const Vec3& to) const {
    const Vec3 d = to - from;
    auto along = [&](int p) { return OpenMesh::dot(x_.points[p].position - from, d); };
    std::sort(pts.begin(), pts.end(), [&](int p, int q) { return along(p) < along(q); });
  }

  // What curve point p is on this mesh's edge `edge`, for ordering exactly: a vertex of the other
  // mesh on it, its crossing with an edge of the other mesh (real or virtual), or with a planar face
  // of it. None for a crossing with a non-planar face (which of its virtual triangles is not kept).
  std::optional<OnSegment> definition(int point, int edge) const {
    const IntersectionPoint& p = x_.points[point];
    const int other_side = 1 - side_;
    if (p.vertex[other_side] >= 0) return OnSegment{OnSegment::Point, other_.point(Mesh::VertexHandle(p.vertex[other_side]))};
    if (p.vertex[side_] >= 0) return std::nullopt;
    if (p.edge_of(side_) != edge) return std::nullopt;
    const int other_edge = p.edge_of(other_side);
    if (other_edge >= 0) {
      const auto [u, v] = edge_ends(other_, x_, other_side, other_edge);
      return OnSegment{OnSegment::Line, other_.point(Mesh::VertexHandle(u)), other_.point(Mesh::VertexHandle(v))};
    }
    if (p.face < 0) return std::nullopt;
    std::vector<Vec3> corners;
    for (auto w : other_.fv_range(Mesh::FaceHandle(p.face))) corners.push_back(other_.point(w));
    std::vector<int> index(corners.size());
    for (std::size_t k = 0; k < index.size(); ++k) index[k] = int(k);
    const auto base = spanning_corners(corners, index);
    if (!base || !is_planar(corners, index, *base)) return std::nullopt;
    return OnSegment{OnSegment::Plane, corners[(*base)[0]], corners[(*base)[1]], corners[(*base)[2]]};
  }

  // The face's curve pieces, each from one boundary point to another.
  std::vector<std::vector<Node>> chords(int face, const std::vector<int>& segments, const std::vector<Node>& boundary,
                                        std::vector<std::vector<Node>>& loops) {
    std::map<int, std::vector<int>> at;  // point -> segments in this face
    for (int s : segments) {
      at[x_.segments[s].from].push_back(s);
      at[x_.segments[s].to].push_back(s);
    }
    std::set<int> on_boundary;  // curve points on the face's boundary, its own corners included
    for (const Node& n : boundary)
      if (n.side == 2) on_boundary.insert(n.index);
      else if (auto it = point_at_vertex_.find(n.index); it != point_at_vertex_.end()) on_boundary.insert(it->second);
    std::set<int> used;
    // Contact mode: curve that ends inside the face — where the surfaces touch along a line without
    // crossing — separates nothing and is left out. (With the perturbation a dead end is a contact
    // the perturbation moved apart, whose other end would be missing: it is refused, and contact mode
    // takes over.)
    std::vector<int> dead_ends;
    auto live_degree = [&](int point) {
      int d = 0;
      for (int t : at[point]) d += !used.count(t);
      return d;
    };
    for (const auto& [point, list] : at)
      if (contacts_ && !on_boundary.count(point) && live_degree(point) == 1) dead_ends.push_back(point);
    while (!dead_ends.empty()) {
      const int point = dead_ends.back();
      dead_ends.pop_back();
      for (int t : at[point])
        if (!used.count(t)) {
          used.insert(t);
          dropped_.push_back({t, face});
          const int other = x_.segments[t].from == point ? x_.segments[t].to : x_.segments[t].from;
          if (!on_boundary.count(other) && live_degree(other) == 1) dead_ends.push_back(other);
        }
    }
    std::vector<std::vector<Node>> out;
    // Chords run from boundary to boundary; once cut, a chord's points are boundary too, so the curve
    // may branch where the surfaces touch (contact mode) and later chords end on earlier ones.
    for (bool more = true; more;) {
      more = false;
      for (const auto& [start, list] : at) {
        if (!on_boundary.count(start)) continue;
        for (const int first : list) {  // a corner of the face may start several chords
          if (used.count(first)) continue;
          std::vector<Node> chord{node_of(x_, start, side_)};
          std::vector<int> passed;
          int point = start, s = first;
          while (s >= 0 && !used.count(s)) {
            used.insert(s);
            point = x_.segments[s].from == point ? x_.segments[s].to : x_.segments[s].from;
            chord.push_back(node_of(x_, point, side_));
            if (on_boundary.count(point)) break;
            passed.push_back(point);
            int next = -1;
            for (int t : at[point])
              if (!used.count(t)) next = t;
            s = next;
          }
          if (!on_boundary.count(point))
            throw DegenerateContact("a crossing curve ends inside face " + std::to_string(face) + " of " +
                                    (side_ == 0 ? "A" : "B") + ": the input is not closed there");
          on_boundary.insert(passed.begin(), passed.end());
          out.push_back(std::move(chord));  // back at its start: a loop touching the boundary at one point
          more = true;
        }
      }
    }
    // What is left are loops wholly inside the face.
    for (int s : segments) {
      if (used.count(s)) continue;
      std::vector<Node> loop;
      int point = x_.segments[s].from, t = s;
      while (t >= 0 && !used.count(t)) {
        used.insert(t);
        loop.push_back(node_of(x_, point, side_));
        point = x_.segments[t].from == point ? x_.segments[t].to : x_.segments[t].from;
        int next = -1;
        for (int u : at[point])
          if (!used.count(u)) next = u;
        t = next;
      }
      loops.push_back(std::move(loop));
    }
    return out;
  }

  bool visibly_non_planar(Mesh::FaceHandle f) const { return airclay::visibly_non_planar(mesh_, f); }

  // A non-planar face that the curve cuts is also cut along its virtual triangles' diagonals, so that
  // every piece is planar, in one of them: the pieces then add up to the face's volume exactly (its
  // surface triangles, core/polygon, which mesh volumes count and the virtual triangles are).
  // A diagonal runs corner to corner through the curve points on it; each stretch between two of them
  // splits the region it lies in.
  void cut_along_diagonal(Mesh::FaceHandle f, std::vector<std::vector<Node>>& regions, int edge) {
    const VirtualEdge& e = x_.virtual_edges[side_][std::size_t(edge - int(mesh_.n_edges()))];
    std::vector<int> pts;
    if (auto it = on_edge_.find(edge); it != on_edge_.end()) pts = it->second;
    sort_by_projection(pts, mesh_.point(Mesh::VertexHandle(e.from)), mesh_.point(Mesh::VertexHandle(e.to)));
    std::vector<Node> stops{{side_, e.from}};
    for (int p : pts) stops.push_back(node_of(x_, p, side_));
    stops.push_back({side_, e.to});
    for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
      const Node& u = stops[k];
      const Node& w = stops[k + 1];
      const bool side_already = std::any_of(regions.begin(), regions.end(), [&](const std::vector<Node>& r) {
        for (std::size_t i = 0; i < r.size(); ++i)
          if ((r[i] == u && r[(i + 1) % r.size()] == w) || (r[i] == w && r[(i + 1) % r.size()] == u)) return true;
        return false;
      });
      if (!side_already) cut(f, regions, {u, w});
    }
  }

  // Splits the region holding both ends of the chord into two, keeping the orientation.
  // Splits the region holding the chord into two, keeping the orientation. Where several regions
  // hold both ends (chords ending on earlier chords), the one around the chord's first step does.
  void cut(Mesh::FaceHandle f, std::vector<std::vector<Node>>& regions, const std::vector<Node>& chord) const {
    std::vector<std::size_t> holding;
    for (std::size_t r = 0; r < regions.size(); ++r)
      if (std::find(regions[r].begin(), regions[r].end(), chord.front()) != regions[r].end() &&
          std::find(regions[r].begin(), regions[r].end(), chord.back()) != regions[r].end())
        holding.push_back(r);
    if (holding.size() > 1 && chord.size() == 2) {
      // A diagonal's stretch: the region whose corner at its first end opens towards the other end.
      // Not the stretch's middle inside a region: the curve may run a rounding beside the diagonal
      // between the two ends (mpi.off against 3torus.off), and the middle then fell in the region on
      // the curve's other side, which was cut into a piece of no area along the diagonal.
      const FacePlane plane = face_plane(f);
      auto turn = [&](const Node& a, const Node& b, const Node& c) {
        const auto pa = plane.p2(at(a)), pb = plane.p2(at(b)), pc = plane.p2(at(c));
        return (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
      };
      std::erase_if(holding, [&](std::size_t r) {
        const std::vector<Node>& c = regions[r];
        const std::size_t i = std::size_t(std::find(c.begin(), c.end(), chord[0]) - c.begin()), n = c.size();
        const Node& before = c[(i + n - 1) % n];
        const Node& after = c[(i + 1) % n];
        const Node& u = chord[0];
        const Node& w = chord[1];
        if (turn(before, u, after) >= 0) return !(turn(u, w, before) > 0 && turn(w, u, after) > 0);  // convex corner
        return turn(u, w, after) >= 0 && turn(w, u, before) >= 0;                                      // reflex corner
      });
    } else if (holding.size() > 1) {
      const FacePlane plane = face_plane(f);
      const auto step = plane.p2((at(chord[0]) + at(chord[1])) / 2.0);
      std::erase_if(holding, [&](std::size_t r) { return !inside(plane, regions[r], step); });
    }
    for (std::size_t r : holding) {
      std::vector<Node>& cycle = regions[r];
      const auto iu = std::find(cycle.begin(), cycle.end(), chord.front());
      const auto iv = std::find(cycle.begin(), cycle.end(), chord.back());
      const std::size_t n = cycle.size(), i = std::size_t(iu - cycle.begin()), j = std::size_t(iv - cycle.begin());
      std::vector<Node> first, second;
      for (std::size_t k = i;; k = (k + 1) % n) {  // u ... v along the boundary, back along the chord
        first.push_back(cycle[k]);
        if (k == j) break;
      }
      for (std::size_t k = chord.size() - 2; k >= 1; --k) first.push_back(chord[k]);
      for (std::size_t k = j;; k = (k + 1) % n) {  // v ... u along the boundary, back along the chord
        second.push_back(cycle[k]);
        if (k == i) break;
      }
      for (std::size_t k = 1; k + 1 < chord.size(); ++k) second.push_back(chord[k]);
      regions[r] = std::move(first);
      regions.push_back(std::move(second));
      return;
    }
    // Crossing points at one place on one edge (tangent surfaces) are ordered by their computed
    // positions, which cannot tell them apart; the perturbation that decided them is not used here yet.
    throw DegenerateContact("tangent contact: pieces of the crossing curve meet inside one face");
  }

  Vec3 at(const Node& n) const {
    return n.side == 2 ? x_.points[n.index].position : mesh_.point(Mesh::VertexHandle(n.index));
  }

  // A face's plane seen along its dominant axis, turned so that counter-clockwise is the face's
  // orientation (floating point: it shapes polygons, it decides nothing about inside and outside).
  struct FacePlane {
    int ia = 0, ib = 1;
    double flip = 1;
    std::array<double, 2> p2(const Vec3& p) const { return {p[ia], flip * p[ib]}; }
  };

  FacePlane face_plane(Mesh::FaceHandle f) const {
    const Vec3 n = newell_normal(mesh_, f);
    const int k = dominant_axis(n);
    return {(k + 1) % 3, (k + 2) % 3, n[k] < 0 ? -1.0 : 1.0};
  }

  // The signed area of a polygon of nodes in the face's plane (positive: the face's turn).
  double plane_area(const FacePlane& plane, const std::vector<Node>& c) const {
    double a = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const auto p = plane.p2(at(c[i])), q = plane.p2(at(c[(i + 1) % c.size()]));
      a += p[0] * q[1] - q[0] * p[1];
    }
    return a / 2;
  }

  bool inside(const FacePlane& plane, const std::vector<Node>& c, std::array<double, 2> w) const {
    std::vector<std::array<double, 2>> corners;
    for (const Node& n : c) corners.push_back(plane.p2(at(n)));
    return inside_even_odd(corners, w);
  }

  // A loop wholly inside a face: the region holding it becomes the loop's polygon and, instead of a
  // polygon with a hole, two simple polygons joined to the loop by two bridge edges (no new vertex).
  // The bridges are chosen in the face's plane (floating point: they shape the output polygons, they
  // decide nothing about inside and outside).
  // `later`: the face's loops still to be bridged, which the bridges must not cross either.
  void bridge(Mesh::FaceHandle f, std::vector<std::vector<Node>>& regions, std::vector<Node> loop,
              std::span<const std::vector<Node>> later) {
    const FacePlane plane = face_plane(f);
    auto p2 = [&](const Node& node) { return plane.p2(at(node)); };
    auto area = [&](const std::vector<Node>& c) { return plane_area(plane, c); };
    // A non-planar face is cut along its diagonals afterwards, so that every piece lies in one of its
    // virtual triangles: a bridge across a diagonal would leave a piece spanning two (its volume then
    // not the face's share; a torus's quads, 3e-7 of their size off planar, broke the volume
    // identities by 1.7e-8).
    std::vector<std::vector<Node>> diagonals;
    if (auto d = diagonals_.find(f.idx()); d != diagonals_.end() && visibly_non_planar(f))
      for (int edge : d->second) {
        const auto [u, v] = edge_ends(mesh_, x_, side_, edge);
        diagonals.push_back({Node{side_, u}, Node{side_, v}});
      }
    auto crosses = [&](std::array<double, 2> a, std::array<double, 2> b, std::array<double, 2> c, std::array<double, 2> d) {
      auto o = [](std::array<double, 2> p, std::array<double, 2> q, std::array<double, 2> r) {
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
      };
      return o(a, b, c) * o(a, b, d) < 0 && o(c, d, a) * o(c, d, b) < 0;
    };
    if (area(loop) < 0) std::reverse(loop.begin(), loop.end());  // the loop's polygon keeps the face's turn
    // A loop pinned to a region's boundary at one of its points has its first bridge there already.
    std::size_t r = regions.size(), pin = loop.size();
    for (std::size_t k = 0; k < loop.size() && r == regions.size(); ++k)
      for (std::size_t q = 0; q < regions.size() && r == regions.size(); ++q)
        if (std::find(regions[q].begin(), regions[q].end(), loop[k]) != regions[q].end() &&
            inside(plane, regions[q], plane.p2((at(loop[k]) + at(loop[(k + 1) % loop.size()])) / 2.0)))
          r = q, pin = k;
    if (r == regions.size()) {
      r = 0;
      while (r < regions.size() && !inside(plane, regions[r], p2(loop[0]))) ++r;
    }
    if (r == regions.size()) throw DegenerateContact("a crossing loop inside a face lies in none of its parts");
    const std::vector<Node> outer = regions[r];
    // A bridge from loop vertex li to outer vertex oj that crosses no edge of either.
    auto clear = [&](std::size_t li, std::size_t oj, const std::array<double, 2>* other_a, const std::array<double, 2>* other_b) {
      const auto a = p2(loop[li]), b = p2(outer[oj]);
      auto crosses_one = [&](const std::vector<Node>& c) {
        for (std::size_t i = 0; i < c.size(); ++i) {
          const Node& u = c[i];
          const Node& v = c[(i + 1) % c.size()];
          if (u == loop[li] || v == loop[li] || u == outer[oj] || v == outer[oj]) continue;
          if (crosses(a, b, p2(u), p2(v))) return true;
        }
        return false;
      };
      if (crosses_one(loop) || crosses_one(outer)) return false;
      for (const std::vector<Node>& c : later)
        if (crosses_one(c)) return false;
      for (const std::vector<Node>& d : diagonals)
        if (crosses_one(d)) return false;
      return !(other_a && crosses(a, b, *other_a, *other_b));
    };
    auto nearest = [&](std::size_t li, const std::array<double, 2>* oa, const std::array<double, 2>* ob, std::size_t skip) {
      std::size_t best = outer.size();
      double best_d = 1e300;
      for (std::size_t j = 0; j < outer.size(); ++j) {
        if (j == skip) continue;
        const auto a = p2(loop[li]), b = p2(outer[j]);
        const double d = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
        if (d < best_d && clear(li, j, oa, ob)) best_d = d, best = j;
      }
      return best;
    };
    // Two bridges that cross nothing and meet neither each other's ends: the second from the loop
    // vertex farthest round from the first's where it can, else from the next nearest round (in a
    // concave face the opposite one may see no corner of the outline); the first from each loop
    // vertex in turn until a second is found.
    const bool pinned = pin < loop.size();
    std::size_t l1 = 0, l2 = 0, o1 = outer.size(), o2 = outer.size();
    bool any_first = false;
    for (std::size_t first = 0; first < loop.size() && o2 == outer.size(); ++first) {
      if (pinned && first > 0) break;
      l1 = pinned ? pin : first;
      o1 = pinned ? std::size_t(std::find(outer.begin(), outer.end(), loop[pin]) - outer.begin())
                  : nearest(l1, nullptr, nullptr, outer.size());
      if (o1 == outer.size()) continue;
      any_first = true;
      const auto a1 = p2(loop[l1]), b1 = p2(outer[o1]);
      const std::size_t half = loop.size() / 2;
      for (std::size_t step = 0; step < loop.size() && o2 == outer.size(); ++step) {
        // offsets from l1: half, half + 1, half - 1, half + 2, ... (never 0: the bridges' loop ends differ)
        const std::size_t away = step % 2 == 0 ? step / 2 : step / 2 + 1;
        const long offset = step % 2 == 0 ? long(half) + long(away) : long(half) - long(away);
        if (offset <= 0 || offset >= long(loop.size())) continue;
        l2 = (l1 + std::size_t(offset)) % loop.size();
        o2 = nearest(l2, pinned ? nullptr : &a1, pinned ? nullptr : &b1, o1);
      }
    }
    if (!any_first) throw DegenerateContact("no bridge from a crossing loop to its face's boundary");
    if (o2 == outer.size()) throw DegenerateContact("no second bridge from a crossing loop to its face's boundary");
    // Outer boundary o1 -> o2 forward, bridge to l2, the loop backwards to l1, bridge back to o1; and
    // the same from o2 round to o1.
    auto piece = [&](std::size_t from_o, std::size_t to_o, std::size_t from_l, std::size_t to_l) {
      std::vector<Node> c;
      for (std::size_t j = from_o;; j = (j + 1) % outer.size()) {
        c.push_back(outer[j]);
        if (j == to_o) break;
      }
      for (std::size_t i = from_l;; i = (i + loop.size() - 1) % loop.size()) {
        if (!(c.back() == loop[i])) c.push_back(loop[i]);  // a pinned loop's bridge has no length
        if (i == to_l) break;
      }
      if (c.size() > 1 && c.back() == c.front()) c.pop_back();
      return c;
    };
    regions[r] = piece(o1, o2, l2, l1);
    regions.push_back(piece(o2, o1, l1, l2));
    regions.push_back(loop);
  }

  const Mesh& mesh_;
  const Mesh& other_;
  int side_;
  const MeshIntersection& x_;
  bool contacts_;
  std::map<int, std::vector<int>> on_edge_;  // mesh edge (real or virtual) -> crossing points on it
  std::map<int, std::vector<int>> in_face_;  // face -> segments in it
  std::map<int, std::vector<int>> diagonals_;  // non-planar face -> its virtual edges' ids
  std::map<int, int> point_at_vertex_;       // this mesh's vertex -> the curve point it is
  std::vector<std::pair<int, int>> dropped_;  // curve left out of faces: (segment, face)
};

Vec3 position(const Node& n, const Mesh* mesh[2], const MeshIntersection& x) {
  return n.side == 2 ? x.points[n.index].position : mesh[n.side]->point(Mesh::VertexHandle(n.index));
}

// Patches: polygons joined by an edge that is not part of the curve. Contact polygons join none.
// Faces that came through whole are joined through the mesh's own edges; only the polygons of cut
// faces, and the sides of whole faces next to them, are matched by their corners.
HugeVector<int> patches(const Mesh& mesh, int side, const SplitMesh& m,
                        const std::unordered_map<std::uint64_t, int>& curve, const NodeIds& ids) {
  const PolygonList& polygons = m.polygons;
  HugeVector<int> parent(polygons.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto joins = [&](int p) { return m.place[p] != ContactSame && m.place[p] != ContactOpposite; };
  std::unordered_map<std::uint64_t, int> first_owner;
  auto meet = [&](std::uint64_t key, int p) {
    if (curve.count(key)) return;
    auto [it, fresh] = first_owner.emplace(key, p);
    if (!fresh) parent[find(p)] = find(it->second);
  };
  for (auto e : mesh.edges()) {
    const auto h0 = mesh.halfedge_handle(e, 0), h1 = mesh.halfedge_handle(e, 1);
    const auto f0 = mesh.face_handle(h0), f1 = mesh.face_handle(h1);
    if (!f0.is_valid() || !f1.is_valid()) continue;
    const int p0 = m.whole[f0.idx()], p1 = m.whole[f1.idx()];
    if (p0 < 0 && p1 < 0) continue;
    const std::uint64_t key = ids.edge({side, mesh.from_vertex_handle(h0).idx()}, {side, mesh.to_vertex_handle(h0).idx()});
    if (p0 >= 0 && p1 >= 0) {
      if (joins(p0) && joins(p1) && !curve.count(key)) parent[find(p0)] = find(p1);
    } else {
      const int p = p0 >= 0 ? p0 : p1;
      if (joins(p)) meet(key, p);
    }
  }
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    if (!joins(int(p)) || m.whole[polygons[p].face] == int(p)) continue;
    const auto c = polygons[p].nodes;
    for (std::size_t k = 0; k < c.size(); ++k) meet(ids.edge(c[k], c[(k + 1) % c.size()]), int(p));
  }
  HugeVector<int> out(polygons.size());
  for (std::size_t p = 0; p < polygons.size(); ++p) out[p] = find(int(p));
  return out;
}

// A point strictly inside the polygon: the centroid of one of its triangles.
Vec3 sample_point(const Polygon& p, const Mesh* mesh[2], const MeshIntersection& x) {
  std::vector<Vec3> at;
  for (const Node& n : p.nodes) at.push_back(position(n, mesh, x));
  const std::vector<uint32_t> t = triangulate_polygon(at);
  if (t.size() < 3) throw DegenerateContact("a polygon of no area in the split faces");
  // The largest triangle: farthest from the polygon's edges, so from the other surface too.
  std::size_t best = 0;
  double best_area = -1;
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) {
    const double area = OpenMesh::cross(at[t[k + 1]] - at[t[k]], at[t[k + 2]] - at[t[k]]).norm();
    if (area > best_area) best_area = area, best = k;
  }
  return (at[t[best]] + at[t[best + 1]] + at[t[best + 2]]) / 3.0;
}

// Which polygons of one split mesh go into a result, and whether they are turned round.
struct Part {
  const SplitMesh* split;
  std::array<bool, 4> take;  // by Place
  bool reverse = false;
  bool takes(std::size_t polygon) const { return take[split->place[polygon]]; }
};

// A result's vertices, added to out, and its faces over them: all that it takes from the split meshes.
// `on_diagonal` (contact mode, concave faces cut for it): per curve point, whether it is there only
// because a diagonal was crossed; a result vertex made of such points alone goes where it is not needed.
PolygonFaces collect(Mesh& out, const std::vector<Part>& parts, const Mesh* mesh[2], const MeshIntersection& x,
                     const NodeIds& ids, bool contact_mode, const std::vector<char>& on_diagonal) {
  // Contact mode names every point by the input elements it is, so one place is one node — except
  // that a point which is an input vertex is that vertex, and a vertex of A and one of B may be one
  // point: such nodes share the first of them (A's vertex, else B's, else the point). No position is
  // compared: two points a rounding apart (nearly coplanar faces) stay two vertices.
  std::unordered_map<std::uint64_t, std::uint64_t> alias;
  if (contact_mode)
    for (std::size_t i = 0; i < x.points.size(); ++i) {
      const auto [v0, v1] = x.points[i].vertex;
      if (v0 < 0 && v1 < 0) continue;
      const std::uint64_t first = v0 >= 0 ? ids(Node{0, v0}) : ids(Node{1, v1});
      alias[ids(Node{2, int(i)})] = first;
      if (v0 >= 0 && v1 >= 0) alias[ids(Node{1, v1})] = first;
    }
  auto slot_of = [&](const Node& n) {
    const std::uint64_t id = ids(n);
    if (alias.empty()) return id;
    auto it = alias.find(id);
    return it == alias.end() ? id : it->second;
  };
  // Sized exactly: the vertices the polygons use (the edges and faces are made in one go). A node's
  // result vertex, until it is made: -1 unused, -2 used, -3 used by a cut face (only there can an
  // input vertex be where a crossing point is: that point is on one of its edges or faces).
  constexpr int kUnused = -1, kUsed = -2, kAtCutFace = -3;
  std::size_t faces = 0, corners_total = 0, nodes_used = 0;
  HugeVector<int> vertex(ids.a + ids.b + x.points.size(), kUnused);
  for (const Part& part : parts)
    for (std::size_t p = 0; p < part.split->polygons.size(); ++p)
      if (part.takes(p)) {
        const Polygon polygon = part.split->polygons[p];
        const bool cut = part.split->whole[polygon.face] != int(p);
        ++faces, corners_total += polygon.nodes.size();
        for (const Node& n : polygon.nodes) {
          int& v = vertex[slot_of(n)];
          nodes_used += v == kUnused;
          v = cut ? kAtCutFace : std::min(v, kUsed);
        }
      }
  reserve_vertices_on_huge_pages(out, nodes_used);  // the edges and faces: add_polygon_faces
  // Perturbed mode: at a touching contact crossing points land exactly on each other or on an input
  // vertex: they are one vertex of the result (their zero-length edges disappear, and so do faces left
  // with < 3 corners).
  struct PositionHash {
    std::size_t operator()(const Vec3& p) const {
      std::size_t h = 0;
      for (int k = 0; k < 3; ++k) h = h * 1000003u ^ std::hash<double>()(p[k] + 0.0);
      return h;
    }
  };
  std::unordered_map<Vec3, int, PositionHash> crossing_at;
  auto shared_vertex = [&](const Vec3& at) {  // the result's one vertex at this position
    auto [it, fresh] = crossing_at.emplace(at, -1);
    if (fresh) it->second = out.add_vertex(at).idx();
    return it->second;
  };
  if (!contact_mode)
    for (const Part& part : parts)
      for (std::size_t p = 0; p < part.split->polygons.size(); ++p)
        if (part.takes(p))
          for (const Node& n : part.split->polygons[p].nodes)
            if (n.side == 2 && vertex[ids(n)] < 0) vertex[ids(n)] = shared_vertex(x.points[n.index].position);
  std::vector<int> corners;
  PolygonFaces faces_out;
  faces_out.reserve(faces, corners_total);
  std::vector<std::vector<int>> held;  // contact mode: faces wait for pinched vertices to split
  for (const Part& part : parts) {
    for (std::size_t p = 0; p < part.split->polygons.size(); ++p) {
      if (!part.takes(p)) continue;
      corners.clear();
      for (const Node& n : part.split->polygons[p].nodes) {
        int& v = vertex[slot_of(n)];
        if (v < 0) {
          const Vec3 at = position(n, mesh, x);
          if (contact_mode) {
            v = out.add_vertex(at).idx();
          } else if (v == kAtCutFace) {
            auto it = crossing_at.find(at);
            v = it != crossing_at.end() ? it->second : out.add_vertex(at).idx();
          } else {
            v = out.add_vertex(at).idx();
          }
        }
        if (corners.empty() || corners.back() != v) corners.push_back(v);
      }
      while (corners.size() > 1 && corners.front() == corners.back()) corners.pop_back();
      if (corners.size() < 3) continue;  // collapsed onto a contact point or edge
      // Turned round about its first corner, which stays first: the same fan, facing the other way.
      if (part.reverse) std::reverse(corners.begin() + 1, corners.end());
      if (contact_mode) held.push_back(corners);
      else faces_out.add(corners);
    }
  }
  if (contact_mode && !on_diagonal.empty()) {
    std::vector<char> removable(out.n_vertices(), 0), needed(out.n_vertices(), 0);
    for (std::size_t id = 0; id < vertex.size(); ++id) {
      const int v = vertex[id];
      if (v < 0) continue;
      const bool point = id >= ids.a + ids.b;
      (point && on_diagonal[id - ids.a - ids.b] ? removable : needed)[v] = 1;
    }
    for (std::size_t v = 0; v < removable.size(); ++v) removable[v] = removable[v] && !needed[v];
    remove_straight_vertices(held, removable, out);
  }
  if (contact_mode) {  // solids touching at a point keep one vertex each there
    for (int v : split_pinched_vertices(held, int(out.n_vertices()))) {
      const Vec3 at = out.point(Mesh::VertexHandle(v));  // a copy: adding a vertex may move the points
      out.add_vertex(at);
    }
    for (const auto& face : held) faces_out.add(face);
  }
  return faces_out;
}

// The result's faces over the vertices collect() added.
void build_faces(Mesh& out, PolygonFaces&& faces) {
  if (add_polygon_faces(out, std::move(faces)) == FacesAdded::SomeRefused)
    throw DegenerateContact("a result would not be a manifold (faces meet at a touching contact)");
  // Vertices only collapsed faces used are left over: drop them (rare: only then is the mesh compacted).
  bool isolated = false;
  for (auto v : out.vertices()) isolated = isolated || out.is_isolated(v);
  if (isolated) {
    out.request_vertex_status();
    for (auto v : out.vertices())
      if (out.is_isolated(v)) out.delete_vertex(v, false);
    out.garbage_collection();
    out.release_vertex_status();
  }
}

// A face OpenMesh refuses is reported in one line (DegenerateContact); its own message would be a
// second one. Held around all assemblies (they may run side by side).
struct QuietOpenMesh {
  QuietOpenMesh() { omerr().disable(); }
  ~QuietOpenMesh() { omerr().enable(); }
};

}  // namespace

const char* to_string(BooleanOp op) {
  switch (op) {
    case BooleanOp::Union: return "union";
    case BooleanOp::Intersection: return "intersection";
    case BooleanOp::AMinusB: return "a-minus-b";
    case BooleanOp::BMinusA: return "b-minus-a";
  }
  return "?";
}

const Mesh& BooleanResults::get(BooleanOp op) const {
  switch (op) {
    case BooleanOp::Union: return union_of;
    case BooleanOp::Intersection: return intersection;
    case BooleanOp::AMinusB: return a_minus_b;
    case BooleanOp::BMinusA: return b_minus_a;
  }
  return union_of;
}

double winding_number(const Mesh& mesh, const Vec3& p) {
  double total = 0;
  auto add = [&](const Vec3& pa, const Vec3& pb, const Vec3& pc) {
    const Vec3 a = pa - p, b = pb - p, c = pc - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = OpenMesh::dot(a, OpenMesh::cross(b, c));
    const double den = la * lb * lc + OpenMesh::dot(a, b) * lc + OpenMesh::dot(a, c) * lb + OpenMesh::dot(b, c) * la;
    total += 2.0 * std::atan2(det, den);
  };
  for (auto f : mesh.faces()) {
    // The surface the intersection cut (core/polygon), as the volumes count it. Seen from outside the
    // box of its corners, any triangulation of a face subtends the same solid angle (two of them
    // bound solids inside that box): there the fan as listed, which is cheaper.
    Bounds box;
    for (auto v : mesh.fv_range(f)) box.extend(mesh.point(v));
    const bool near = box.contains(p);
    if (near) {
      for_each_surface_triangle(mesh, f, add);
      continue;
    }
    auto it = mesh.cfv_iter(f);
    const Vec3 first = mesh.point(*it);
    Vec3 previous = mesh.point(*++it);
    for (++it; it.is_valid(); ++it) {
      const Vec3 next = mesh.point(*it);
      add(first, previous, next);
      previous = next;
    }
  }
  return total / (4.0 * M_PI);
}

namespace {

// The curve, both meshes split along it and classified: what every result is assembled from.
struct Classified {
  MeshIntersection x;
  NodeIds ids;
  SplitMesh split[2];
  bool contact_mode = false;  // coplanar contacts: the meshes' vertices meet, named by the points
  std::vector<char> on_diagonal;   // per curve point: made by a diagonal of a cut concave face
  std::array<bool, 2> closed{false, false};  // per input; both closed: every result must be closed
  bool inputs_closed() const { return closed[0] && closed[1]; }
  // Where the surfaces touch along a line without crossing (contact mode): per side, the polygons
  // that meet the line. A result that takes polygons of both sides there touches itself.
  std::vector<std::array<std::vector<int>, 2>> touching;
  // Contact mode: two curve points at distinct places lie a rounding apart (faces a rounding off
  // coplanar): the results are worth trying again with such coordinates made one.
  bool rounding_apart = false;
  // What the results are assembled from, once all have taken what they need (closed stays).
  void free_what_results_read() {
    x = MeshIntersection();
    for (SplitMesh& m : split) m = SplitMesh();
    on_diagonal = {};
    touching = {};
  }
};

// Whether p lies inside the polygon, seen along the dominant axis of its face's normal (floating
// point: the line it is used for lies well inside one polygon of the face).
bool polygon_contains(const Polygon& polygon, const Mesh* mesh[2], const MeshIntersection& x, const Vec3& p) {
  std::vector<Vec3> c;
  for (const Node& n : polygon.nodes) c.push_back(position(n, mesh, x));
  const int k = dominant_axis(newell_normal(c)), i = (k + 1) % 3, j = (k + 2) % 3;
  std::vector<std::array<double, 2>> corners;
  for (const Vec3& q : c) corners.push_back({q[i], q[j]});
  return inside_even_odd(corners, {p[i], p[j]});
}

// The lines where the surfaces touch without crossing: curve a face left out (it separated nothing
// there), with the polygons of both sides at it — on the side that left it out, the polygon it lies
// in; on the other, the polygons it is an edge of (or the one it lies in, where it was left out
// there too).
std::vector<std::array<std::vector<int>, 2>> touching_lines(const Classified& c, const Mesh* mesh[2]) {
  std::map<int, std::array<std::vector<int>, 2>> at;  // segment -> polygons per side
  std::map<int, std::array<bool, 2>> dropped_in;
  for (int side = 0; side < 2; ++side) {
    const SplitMesh& m = c.split[side];
    if (m.dropped.empty()) continue;
    std::unordered_map<int, std::vector<int>> of_face;  // the faces with curve left out -> their polygons
    for (const auto& [segment, face] : m.dropped) of_face[face];
    for (std::size_t p = 0; p < m.polygons.size(); ++p)
      if (auto it = of_face.find(m.polygons[p].face); it != of_face.end()) it->second.push_back(int(p));
    for (const auto& [segment, face] : m.dropped) {
      dropped_in[segment][side] = true;
      const IntersectionSegment& sg = c.x.segments[segment];
      const Vec3 mid = (c.x.points[sg.from].position + c.x.points[sg.to].position) / 2.0;
      for (int p : of_face[face])
        if (polygon_contains(m.polygons[std::size_t(p)], mesh, c.x, mid)) at[segment][side].push_back(p);
    }
  }
  if (at.empty()) return {};
  for (int side = 0; side < 2; ++side) {
    std::unordered_map<std::uint64_t, int> wanted;  // edge -> segment, for lines left out by the other side only
    for (const auto& [segment, sides] : dropped_in)
      if (!sides[side])
        wanted[c.ids.edge(node_of(c.x, c.x.segments[segment].from, side), node_of(c.x, c.x.segments[segment].to, side))] = segment;
    if (wanted.empty()) continue;
    const SplitMesh& m = c.split[side];
    for (std::size_t p = 0; p < m.polygons.size(); ++p) {
      const auto nodes = m.polygons[p].nodes;
      for (std::size_t k = 0; k < nodes.size(); ++k)
        if (auto it = wanted.find(c.ids.edge(nodes[k], nodes[(k + 1) % nodes.size()])); it != wanted.end())
          at[it->second][side].push_back(int(p));
    }
  }
  std::vector<std::array<std::vector<int>, 2>> out;
  for (auto& [segment, polygons] : at)
    if (!polygons[0].empty() && !polygons[1].empty()) out.push_back(std::move(polygons));
  return out;
}

// The other mesh's face of an overlap seen in its plane, for exact tests of input points against it.
Polygon2 face_polygon2(const Mesh& mesh, int face) {
  std::vector<Vec3> corners;
  for (auto v : mesh.fv_range(Mesh::FaceHandle(face))) corners.push_back(mesh.point(v));
  return polygon2(corners);
}

// +1 strictly inside the face, -1 strictly outside, 0 on its outline (or unknown: not convex; identical
// faces of any shape overlap too).
int where(const Polygon2& face, const Vec3& w) {
  if (face.turn == 0) return 0;
  const PointPlace at = place(face, w);
  return at.kind == PointPlace::Outside ? -1 : at.kind == PointPlace::Inside ? 1 : 0;
}

// Contact polygons: those of a face in a coplanar overlap that lie inside the overlap (the overlaps
// of one face together: a side two of them share is no curve). A polygon with an input point strictly
// inside one of the other faces is in it, one with an input point strictly outside all of them is
// not (exact tests: a sliver a rounding wide, left between nearly coplanar faces, has no reliable
// inside point); only a polygon whose input points all lie on outlines is told by its inside point.
void mark_contacts(SplitMesh& m, int side, const Mesh* mesh[2], const MeshIntersection& x) {
  std::multimap<int, std::pair<const CoplanarOverlap*, Polygon2>> by_face;
  for (const CoplanarOverlap& o : x.overlaps)
    by_face.emplace(side == 0 ? o.face_a : o.face_b, std::make_pair(&o, face_polygon2(*mesh[1 - side], side == 0 ? o.face_b : o.face_a)));
  if (by_face.empty()) return;
  auto input_point = [&](const Node& n) -> std::optional<Vec3> {
    if (n.side == side) return mesh[side]->point(Mesh::VertexHandle(n.index));
    if (n.side == 2 && x.points[n.index].vertex[1 - side] >= 0)
      return mesh[1 - side]->point(Mesh::VertexHandle(x.points[n.index].vertex[1 - side]));
    return std::nullopt;
  };
  for (std::size_t p = 0; p < m.polygons.size(); ++p) {
    const auto [first, last] = by_face.equal_range(m.polygons[p].face);
    if (first == last) continue;
    const CoplanarOverlap* in = nullptr;
    bool decided = false;
    for (const Node& n : m.polygons[p].nodes) {
      const std::optional<Vec3> q = input_point(n);
      if (!q) continue;
      bool outside_all = true;
      for (auto it = first; it != last && !in; ++it) {
        const int w = where(it->second.second, *q);
        if (w > 0) in = it->second.first;
        outside_all = outside_all && w < 0;
      }
      if (in || outside_all) {
        decided = true;
        break;
      }
    }
    if (!decided) {
      const Vec3 at = sample_point(m.polygons[p], mesh, x);
      for (auto it = first; it != last && !in; ++it)
        if (inside_outline(*it->second.first, at)) in = it->second.first;
    }
    if (in) m.place[p] = in->same_orientation ? ContactSame : ContactOpposite;
  }
}

// A polygon a rounding wide (left between nearly coplanar faces): no point inside it is reliably off
// the other surface, so its own winding number says nothing.
bool is_sliver(const Polygon& polygon, const Mesh* mesh[2], const MeshIntersection& x) {
  std::vector<Vec3> corners;
  for (const Node& n : polygon.nodes) corners.push_back(position(n, mesh, x));
  double perimeter = 0;
  for (std::size_t k = 0; k < corners.size(); ++k) perimeter += (corners[(k + 1) % corners.size()] - corners[k]).norm();
  return newell_normal(corners).norm() <= 1e-12 * perimeter * perimeter;
}

// With coplanar contacts only the crossings through faces' insides are curve; a crossing through a
// contact point would leave a patch that is partly inside and partly outside. Polygons at the contact
// are checked against their patch's side, and every winding number must be clearly in or out.
void check_contact_patches(const SplitMesh& m, int side, const Mesh* mesh[2], const MeshIntersection& x,
                           const std::map<int, double>& patch_winding) {
  for (const auto& [patch, w] : patch_winding)
    if (std::abs(w - 0.5) < 0.25)
      throw DegenerateContact(std::string("a patch of ") + (side == 0 ? "A" : "B") +
                              " is neither inside nor outside the other mesh (winding number " + std::to_string(w) +
                              "): an open mesh or a crossing at a coplanar contact, not handled yet");
  std::set<Node> contact_nodes;
  for (std::size_t p = 0; p < m.polygons.size(); ++p)
    if (m.place[p] == ContactSame || m.place[p] == ContactOpposite)
      for (const Node& n : m.polygons[p].nodes) contact_nodes.insert(n);
  int checked = 0;
  for (std::size_t p = 0; p < m.polygons.size() && checked < 64; ++p) {
    if (m.place[p] != Inside && m.place[p] != Outside) continue;
    const auto nodes = m.polygons[p].nodes;
    if (std::none_of(nodes.begin(), nodes.end(), [&](const Node& n) { return contact_nodes.count(n) > 0; })) continue;
    if (is_sliver(m.polygons[p], mesh, x)) continue;  // its inside point lies on the other surface
    ++checked;
    const double w = winding_number(*mesh[1 - side], sample_point(m.polygons[p], mesh, x));
    if ((w > 0.5) != (m.place[p] == Inside) || std::abs(w - 0.5) < 0.25)
      throw DegenerateContact(std::string("face ") + std::to_string(m.polygons[p].face) + " of " + (side == 0 ? "A" : "B") +
                              " crosses the other mesh where the two touch in a plane: crossings that meet a "
                              "coplanar contact are not handled yet");
  }
}

bool is_closed(const Mesh& m) {
  for (auto h : m.halfedges())
    if (m.is_boundary(h)) return false;
  return true;
}

// Against an open mesh a winding number is fractional; a patch that meets the curve inside one of
// the other mesh's faces is then inside where it lies behind that face (its normal points out), as
// CGAL's corefinement decides. None where the patch's polygon has no such curve edge.
std::optional<bool> behind_face_at_curve(const Polygon& polygon, int side, const Mesh* mesh[2], const MeshIntersection& x,
                                         const std::unordered_map<std::uint64_t, int>& curve, const NodeIds& ids) {
  const auto c = polygon.nodes;
  for (std::size_t k = 0; k < c.size(); ++k) {
    auto it = curve.find(ids.edge(c[k], c[(k + 1) % c.size()]));
    if (it == curve.end()) continue;
    const IntersectionSegment& s = x.segments[it->second];
    const int face = side == 0 ? s.face_b : s.face_a;
    if (face < 0) continue;  // along an edge of the other mesh: its two faces there would both count
    const Mesh& other = *mesh[1 - side];
    std::vector<Vec3> corners;
    for (auto v : other.fv_range(Mesh::FaceHandle(face))) corners.push_back(other.point(v));
    Vec3 centre(0, 0, 0);
    for (const Vec3& q : corners) centre += q;
    centre /= double(corners.size());
    const double d = OpenMesh::dot(newell_normal(corners), sample_point(polygon, mesh, x) - centre);
    if (d != 0) return d < 0;
  }
  return std::nullopt;
}

// Reports the fraction of the whole done, from the fraction of one step, and stops when asked.
// A retry reports into what is left of the bar: fractions map to [from, to].
struct Reporter {
  BooleanProgress* progress = nullptr;
  double bar_from = 0, bar_to = 1;
  void at(double fraction) const {
    if (!progress) return;
    if (progress->cancel) throw BooleanCancelled();
    progress->fraction = bar_from + (bar_to - bar_from) * fraction;
  }
  ProgressTick step(double from, double to) const {
    if (!progress) return {};
    return [this, from, to](double f) { at(from + (to - from) * f); };
  }
};

// Splits one mesh along the curve and decides where each of its patches is. Reads c.x and writes
// only c.split[side]: the two sides run side by side.
void classify_side(Classified& c, int side, const Mesh* mesh[2], const Reporter& report) {
  std::unordered_map<std::uint64_t, int> curve;  // curve edge -> its segment
  for (std::size_t s = 0; s < c.x.segments.size(); ++s)
    curve.emplace(c.ids.edge(node_of(c.x, c.x.segments[s].from, side), node_of(c.x, c.x.segments[s].to, side)), int(s));
  SplitMesh& m = c.split[side];
  Splitter splitter(*mesh[side], *mesh[1 - side], side, c.x, c.contact_mode);
  m.polygons = splitter.split(m.whole);
  m.dropped = splitter.take_dropped();
  m.place.assign(m.polygons.size(), Outside);
  mark_contacts(m, side, mesh, c.x);
  m.patch = patches(*mesh[side], side, m, curve, c.ids);
  // One decision per patch: every polygon of a patch is on the same side.
  std::map<int, double> patch_winding;  // 0 or 1 where decided at the curve (open meshes)
  const bool other_closed = c.closed[1 - side];
  if (!other_closed)
    for (std::size_t p = 0; p < m.polygons.size(); ++p)
      if (m.place[p] == Outside && !patch_winding.count(m.patch[p]))
        if (const auto behind = behind_face_at_curve(m.polygons[p], side, mesh, c.x, curve, c.ids))
          patch_winding[m.patch[p]] = *behind ? 1.0 : 0.0;
  // Contact mode: each patch is sampled in its largest polygon, not its first, which may be a sliver
  // a rounding wide whose inside point lies on the other surface (nearly coplanar faces).
  std::unordered_map<int, int> sampled;  // patch -> its polygon to sample
  if (c.contact_mode) {
    std::unordered_map<int, double> largest;
    for (std::size_t p = 0; p < m.polygons.size(); ++p) {
      if (m.place[p] != Outside || patch_winding.count(m.patch[p])) continue;
      std::vector<Vec3> corners;
      for (const Node& n : m.polygons[p].nodes) corners.push_back(position(n, mesh, c.x));
      const double area = newell_normal(corners).norm();
      auto [it, fresh] = largest.emplace(m.patch[p], area);
      if (fresh || area > it->second) it->second = area, sampled[m.patch[p]] = int(p);
    }
  }
  for (std::size_t p = 0; p < m.polygons.size(); ++p) {
    if (m.place[p] != Outside) continue;  // a contact polygon
    auto it = patch_winding.find(m.patch[p]);
    if (it == patch_winding.end()) {
      report.at(0.6 + 0.2 * double(p) / double(m.polygons.size()));
      auto chosen = sampled.find(m.patch[p]);
      const Polygon sample = m.polygons[chosen == sampled.end() ? p : std::size_t(chosen->second)];
      it = patch_winding.emplace(m.patch[p], winding_number(*mesh[1 - side], sample_point(sample, mesh, c.x))).first;
    }
    m.place[p] = it->second > 0.5 ? Inside : Outside;
  }
  if (c.contact_mode && other_closed) check_contact_patches(m, side, mesh, c.x, patch_winding);
}

Classified classify(const Mesh& a, const Mesh& b, IntersectionMode mode, const Reporter& report) {
  Classified c;
  c.x = intersect_meshes(a, b, mode, report.step(0.0, 0.5));
  c.contact_mode = mode == IntersectionMode::Contacts;
  c.closed = {is_closed(a), is_closed(b)};
  const Mesh* mesh[2] = {&a, &b};
  c.ids = NodeIds{a.n_vertices(), b.n_vertices()};
  report.at(0.5);
  // B on a second core; only A's side reports progress (one fraction, rising), B's side is as long.
  auto side_b = std::async(std::launch::async, [&c, &mesh] { classify_side(c, 1, mesh, Reporter{}); });
  classify_side(c, 0, mesh, report);
  side_b.get();
  return c;
}

// A face's unit normal from its corners (the stored normals may not be up to date).
Vec3 unit_face_normal(const Mesh& m, int f) {
  const Vec3 n = newell_normal(m, Mesh::FaceHandle(f));
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : n;
}

// Whether a curve point lies on a diagonal of a face planar but for roundings, where that face is
// flush (to a rounding) with a face of the other mesh it meets there: its two virtual triangles are
// bent by a rounding, so the other face crosses it along the diagonal, and the curve runs where the
// solids only touch (boxes flush under a general rotation: a cut from a corner to the middle of an
// edge). Worth trying again where the snap makes such faces planar.
bool crossing_a_flush_faces_diagonal(const MeshIntersection& x, const Mesh& a, const Mesh& b) {
  const Mesh* mesh[2] = {&a, &b};
  auto unit_normal = [&](int side, int f) { return unit_face_normal(*mesh[side], f); };
  for (const IntersectionPoint& p : x.points)
    for (int side = 0; side < 2; ++side) {
      const int e = p.edge_of(side), real = int(mesh[side]->n_edges());
      if (e < real) continue;
      const int face = x.virtual_edges[side][std::size_t(e - real)].face;
      if (visibly_non_planar(*mesh[side], Mesh::FaceHandle(face))) continue;
      std::vector<int> others;  // the other mesh's faces at the point: the one crossed, or an edge's two
      if (p.edge_mesh == side) others.push_back(p.face);
      if (const int o = p.edge_of(1 - side); o >= 0 && o < int(mesh[1 - side]->n_edges()))
        for (int k = 0; k < 2; ++k) others.push_back(mesh[1 - side]->face_handle(mesh[1 - side]->halfedge_handle(Mesh::EdgeHandle(o), k)).idx());
      const Vec3 n = unit_normal(side, face);
      for (int f : others)
        if (f >= 0 && OpenMesh::cross(n, unit_normal(1 - side, f)).norm() < 1e-12) return true;
    }
  return false;
}

// Contact mode decides convex faces: concave planar faces near the other mesh are cut into
// triangles for it (modelling/contact_triangulation.hpp), and their pieces joined back after the
// classification, so every result sees the input's faces again.
Classified classify_with_contacts(const Mesh& a, const Mesh& b, const Reporter& report) {
  const TriangulatedCopy cut[2] = {triangulate_for_contact_mode(a, mesh_bounds(b)), triangulate_for_contact_mode(b, mesh_bounds(a))};
  if (cut[0].cut_faces == 0 && cut[1].cut_faces == 0) {
    Classified c = classify(a, b, IntersectionMode::Contacts, report);
    c.rounding_apart = crossing_a_flush_faces_diagonal(c.x, a, b);
    return c;
  }
  const TriangulatedCopy* copies[2] = {cut[0].cut_faces ? &cut[0] : nullptr, cut[1].cut_faces ? &cut[1] : nullptr};
  const Mesh& used_a = copies[0] ? copies[0]->mesh : a;
  const Mesh& used_b = copies[1] ? copies[1]->mesh : b;
  Classified c = classify(used_a, used_b, IntersectionMode::Contacts, report);
  c.rounding_apart = crossing_a_flush_faces_diagonal(c.x, used_a, used_b);  // the curve names the copies' edges
  for (int side = 0; side < 2; ++side)
    if (copies[side]) join_diagonal_pieces(c.split[side], side, *copies[side], c.x);
  c.on_diagonal = points_on_diagonals(c.x, copies);
  return c;
}

// Whether a crossing point lies a rounding from an end of its edge, not at it (at it, it is a contact
// the perturbation decides): a vertex meant to be on the other mesh's face.
bool crossing_a_rounding_from_a_vertex(const MeshIntersection& x, const Mesh& a, const Mesh& b) {
  const Mesh* mesh[2] = {&a, &b};
  const double tolerance = rounding_tolerance(a, b);
  for (const IntersectionPoint& p : x.points) {
    if (p.edge < 0) continue;
    const Mesh& m = *mesh[p.edge_mesh];
    for (int end : edge_ends(m, x, p.edge_mesh, p.edge)) {
      const double d = (p.position - m.point(Mesh::VertexHandle(end))).norm();
      if (d > 0 && d <= tolerance) return true;
    }
  }
  return false;
}

// The perturbed intersection first (the fast path, and every contact it can decide); where it
// cannot — coplanar faces, or contacts the perturbation moves apart so that the curve would end
// inside a face or meet itself (tangent surfaces, open meshes ending on the other's edges) — contact
// mode takes over, which names every contact exactly.
Classified classify(const Mesh& a, const Mesh& b, const Reporter& report = {}) {
  try {
    Classified c = classify(a, b, IntersectionMode::Perturbed, report);
    // Faces that cross at an angle of a few roundings are faces meant to be coplanar (flush, turned by
    // a general rotation): decided as given, but worth trying again where they are made one.
    for (const IntersectionSegment& s : c.x.segments) {
      if (s.face_a < 0 || s.face_b < 0) continue;
      const Vec3 na = unit_face_normal(a, s.face_a), nb = unit_face_normal(b, s.face_b);
      if (na.sqrnorm() > 0 && nb.sqrnorm() > 0 && OpenMesh::cross(na, nb).norm() < 1e-12) {
        c.rounding_apart = true;
        break;
      }
    }
    // So are faces that meet a rounding past flush: the other's faces then cross the one's edges a
    // rounding from their ends (a sliver of a solid, 1e-17 thick, where the faces overlap).
    if (!c.rounding_apart) c.rounding_apart = crossing_a_rounding_from_a_vertex(c.x, a, b) || crossing_a_flush_faces_diagonal(c.x, a, b);
    return c;
  } catch (const DegenerateContact&) {
    Classified c = classify_with_contacts(a, b, report);
    const Mesh* mesh[2] = {&a, &b};
    if (c.inputs_closed()) c.touching = touching_lines(c, mesh);  // an open mesh may end on a face
    std::vector<Vec3> at;
    at.reserve(c.x.points.size());
    for (const IntersectionPoint& p : c.x.points) at.push_back(p.position);
    c.rounding_apart = c.rounding_apart || points_a_rounding_apart(at, rounding_tolerance(a, b));
    return c;
  }
}

// Which polygons each result takes (table 4.2). A coplanar contact is kept once where both solids
// are on one side of it (union, intersection) and by the difference whose solid it bounds where they
// are on opposite sides; the pure union keeps nothing of it.
// `read` is called once the result has taken what it needs from c (before its mesh is built).
void assemble_op(Mesh& out, BooleanOp op, const Classified& c, const Mesh& a, const Mesh& b,
                 const std::function<void()>& read) {
  const Mesh* mesh[2] = {&a, &b};
  const SplitMesh* s = c.split;
  //                        Outside, Inside, ContactSame, ContactOpposite
  constexpr std::array<bool, 4> outside{true, false, false, false}, inside{false, true, false, false};
  std::vector<Part> parts;
  switch (op) {
    case BooleanOp::Union: parts = {{&s[0], {true, false, true, false}}, {&s[1], outside}}; break;
    case BooleanOp::Intersection: parts = {{&s[0], {false, true, true, false}}, {&s[1], inside}}; break;
    case BooleanOp::AMinusB: parts = {{&s[0], {true, false, false, true}}, {&s[1], inside, true}}; break;
    case BooleanOp::BMinusA: parts = {{&s[1], {true, false, false, true}}, {&s[0], inside, true}}; break;
  }
  for (const auto& line : c.touching) {
    bool takes[2] = {false, false};
    for (const Part& part : parts) {
      const int side = part.split == &s[0] ? 0 : 1;
      for (int p : line[side]) takes[side] = takes[side] || part.takes(std::size_t(p));
    }
    if (takes[0] && takes[1])  // as CGAL refuses it: the result would touch itself along that line
      throw DegenerateContact("a result would not be a manifold (it would touch itself along a line where the surfaces touch)");
  }
  PolygonFaces faces = collect(out, parts, mesh, c.x, c.ids, c.contact_mode, c.on_diagonal);
  read();
  build_faces(out, std::move(faces));
  // A guard, not a repair: from two closed inputs an open result is wrong. Where points a rounding
  // apart (faces nearly coplanar or nearly touching) were placed inconsistently, the result is named
  // as not made rather than handed out.
  if (c.inputs_closed() && out.n_faces() > 0 && !is_closed(out))
    throw DegenerateContact(std::string("the ") + to_string(op) +
                            " came out open (faces nearly coplanar: points a rounding apart could not be placed "
                            "consistently); not made");
}

}  // namespace

namespace {

std::string inside_out_detail(double volume) {
  char v[32];
  std::snprintf(v, sizeof v, "%.6g", volume);
  return std::string("closed but turned inside out (volume ") + v +
         ": its faces look inwards); a Boolean needs a solid whose faces look out: reverse its faces first";
}

void check_not_inside_out(const Mesh& m, int side) {
  if (m.n_faces() == 0) return;
  const double volume = signed_volume(m);
  if (volume >= 0 || !is_closed(m)) return;  // closedness only asked of the rare negative one
  const Bounds box = mesh_bounds(m);
  const double size = box.size().max();
  if (volume < -1e-9 * size * size * size) throw InsideOutInput(side, volume);
}

// The classification with both inputs checked beside it (on two cores the check is mostly hidden);
// an input turned inside out is reported before whatever the Boolean made of it.
Classified checked_classify(const Mesh& a, const Mesh& b, const Reporter& report) {
  auto check = std::async(std::launch::async, [&a, &b] {
    check_not_inside_out(a, 0);
    check_not_inside_out(b, 1);
  });
  std::optional<Classified> c;
  std::exception_ptr failed;
  try {
    c = classify(a, b, report);
  } catch (...) {
    failed = std::current_exception();
  }
  check.get();  // throws InsideOutInput first, if that is what went wrong
  if (failed) std::rethrow_exception(failed);
  return std::move(*c);
}

}  // namespace

InsideOutInput::InsideOutInput(int which, double volume) : InsideOutInput(which, inside_out_detail(volume)) {}

InsideOutInput::InsideOutInput(int which, std::string described)
    : InputError(std::string(which == 0 ? "A" : "B") + " is " + described), detail(std::move(described)), mesh(which) {}

namespace {

// Where each asked result goes (by BooleanOp; null: not asked) and why one could not be made. OpenMesh's
// meshes have no move: results are built where they end up, never returned through a copy.
using Targets = std::array<Mesh*, 4>;
using Errors = std::array<std::string, 4>;

// The asked results from the inputs as given; true where the classification found curve points a
// rounding apart.
bool attempt(const Mesh& a, const Mesh& b, std::span<const BooleanOp> ops, const Reporter& report, const Targets& out,
             Errors& errors) {
  Classified c = checked_classify(a, b, report);
  for (SplitMesh& m : c.split) HugeVector<int>().swap(m.patch);  // the places are decided
  const bool rounding_apart = c.rounding_apart;
  report.at(0.8);
  const QuietOpenMesh quiet;
  // The assemblies only read what classify() made: build them side by side (most of the cost of
  // four results is making four meshes). One that cannot be a manifold is named, not made. The
  // last to have read the classification frees it, so that it is not held while the meshes are
  // built (at 524k triangles each, 38 MiB of the peak of all four).
  std::atomic<int> reading{int(ops.size())};
  auto make = [&](BooleanOp op) {
    bool read = false;
    auto done_reading = [&] {
      if (std::exchange(read, true)) return;
      if (reading.fetch_sub(1) == 1) c.free_what_results_read();
    };
    try {
      assemble_op(*out[int(op)], op, c, a, b, done_reading);
    } catch (const DegenerateContact& e) {
      *out[int(op)] = Mesh();
      errors[int(op)] = e.what();
    }
    done_reading();
  };
  std::vector<std::future<void>> others;
  for (std::size_t k = 1; k < ops.size(); ++k) others.push_back(std::async(std::launch::async, make, ops[k]));
  // The first asked (the union, with all four) here: the calling thread's heap is kept between calls,
  // a worker's gives its memory back, so the largest result's pages are not fresh each time. Fewer
  // threads than results (lanes) held less memory but were slower (docs/architecture.md).
  make(ops[0]);
  for (auto& f : others) f.get();
  return rounding_apart;
}

// Each try reports into what is left of the bar, on from where the one before stopped: it never runs
// back (with_retry puts it at the end).
Reporter rest_of_bar(BooleanProgress* progress) { return Reporter{progress, progress ? progress->fraction.load() : 0.0, 1.0}; }

// Where the inputs as given leave a result undecided, or their classification found curve points a
// rounding apart (faces a rounding off coplanar), the Boolean is tried once more with coordinates a
// rounding apart made one (modelling/rounding_snap.hpp): only then, so a Boolean that succeeds
// cleanly never pays for it. The retry's results are taken wherever it made them, the first's
// elsewhere; where nothing can be made, the first refusal is the one reported.
// Returns whether the results were made from a classification that still found curve points a rounding
// apart (faces a rounding off coplanar that the snap could not make one).
bool with_snap_retry(const Mesh& a, const Mesh& b, std::span<const BooleanOp> ops, BooleanProgress* progress,
                     const Targets& out, Errors& errors) {
  std::exception_ptr failed;
  bool apart = false;
  try {
    apart = attempt(a, b, ops, rest_of_bar(progress), out, errors);
    if (!apart && std::all_of(ops.begin(), ops.end(), [&](BooleanOp op) { return errors[int(op)].empty(); })) return false;
  } catch (const DegenerateContact&) {
    failed = std::current_exception();
  }
  const std::optional<RoundingSnap> snap = snap_rounding_apart(a, b);
  if (!snap) {
    if (failed) std::rethrow_exception(failed);
    return apart;
  }
  // A result not made goes straight to its place; one made (its curve had points a rounding apart)
  // is built beside it and copied over only if the retry makes it.
  std::array<Mesh, 4> beside;
  Targets to{};
  for (BooleanOp op : ops) to[int(op)] = failed || !errors[int(op)].empty() ? out[int(op)] : &beside[int(op)];
  Errors again;
  bool apart_again = false;
  try {
    apart_again = attempt(snap->a, snap->b, ops, rest_of_bar(progress), to, again);
  } catch (const DegenerateContact&) {
    if (failed) std::rethrow_exception(failed);
    return apart;  // nothing was assembled: the first's results stand
  }
  for (BooleanOp op : ops) {
    const int k = int(op);
    if (to[k] == out[k]) {
      if (again[k].empty()) errors[k].clear();
      else if (failed) errors[k] = again[k];
    } else if (again[k].empty()) {
      *out[k] = *to[k];
    }
  }
  return apart_again;
}

// What the inputs as given (and snapped) leave unmade, or made from faces still a rounding off
// coplanar, is tried once more in A's face frame (modelling/face_frame.hpp): faces flush under a general
// rotation are axis planes there. The results made there are carried back to the inputs' coordinates
// (one made before is replaced only by one whose contact was settled there); where nothing is made
// there either, the first refusal is the one reported.
void with_retry(const Mesh& a, const Mesh& b, std::span<const BooleanOp> ops, BooleanProgress* progress, const Targets& out,
                Errors& errors) {
  struct BarAtTheEnd {  // however the tries end
    BooleanProgress* progress;
    ~BarAtTheEnd() {
      if (progress) progress->fraction = 1.0;
    }
  } bar_at_the_end{progress};
  std::exception_ptr failed;
  bool unsettled = false;
  try {
    unsettled = with_snap_retry(a, b, ops, progress, out, errors);
  } catch (const DegenerateContact&) {
    failed = std::current_exception();
  }
  std::vector<BooleanOp> retried;  // unmade, or made from faces still a rounding off coplanar
  for (BooleanOp op : ops)
    if (failed || unsettled || !errors[int(op)].empty()) retried.push_back(op);
  if (retried.empty()) return;
  const std::optional<FaceFrame> frame = largest_faces_frame(a);
  if (!frame) {
    if (failed) std::rethrow_exception(failed);
    return;
  }
  const Mesh fa = into_frame(a, *frame), fb = into_frame(b, *frame);
  std::array<Mesh, 4> beside;
  Targets to{};
  for (BooleanOp op : retried) to[int(op)] = &beside[int(op)];
  Errors again;
  bool unsettled_there = false;
  try {
    unsettled_there = with_snap_retry(fa, fb, retried, progress, to, again);
  } catch (const DegenerateContact&) {
    if (failed) std::rethrow_exception(failed);
    return;  // the first's results and reasons stand
  }
  const double tolerance = rounding_tolerance(fa, fb);
  for (BooleanOp op : retried) {
    const int k = int(op);
    const bool made_before = !failed && errors[k].empty();
    if (again[k].empty() && !(made_before && unsettled_there)) {
      out_of_frame(beside[k], *frame, a, b, tolerance);
      *out[k] = beside[k];
      errors[k].clear();
    } else if (failed) {
      errors[k] = again[k];
    }
  }
}

}  // namespace

BooleanResults boolean_all(const Mesh& a, const Mesh& b, BooleanProgress* progress) {
  BooleanResults r;
  with_retry(a, b, kBooleanOps, progress, {&r.union_of, &r.intersection, &r.a_minus_b, &r.b_minus_a}, r.errors);
  return r;
}

Mesh boolean(const Mesh& a, const Mesh& b, BooleanOp op, BooleanProgress* progress) {
  const BooleanOp ops[] = {op};
  Mesh out;
  Targets to{};
  to[int(op)] = &out;
  Errors errors;
  with_retry(a, b, ops, progress, to, errors);
  if (!errors[int(op)].empty()) throw DegenerateContact(errors[int(op)]);
  return out;
}

}  // namespace airclay
