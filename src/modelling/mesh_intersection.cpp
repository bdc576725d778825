#include "modelling/mesh_intersection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <map>
#include <tuple>

#include "core/bvh.hpp"
#include "modelling/coplanar_contact.hpp"
#include "modelling/exact_predicates.hpp"
#include "modelling/intersection_pieces.hpp"

namespace airclay {
namespace {

using namespace intersection;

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

class Intersector {
 public:
  // B's hierarchy is built on a second core while both meshes' tables are made on this one.
  Intersector(const Mesh& a, const Mesh& b, const ProgressTick& tick)
      : input_{&a, &b}, building_bvh_b_(std::async(std::launch::async, [&b] { return FaceBvh(b); })),
        mesh_{prepare(a), prepare(b)}, bvh_b_(building_bvh_b_.get()), tick_(tick) {}

  MeshIntersection run() {
    const Mesh& a = *input_[0];
    for (auto f : a.faces()) {
      if (tick_ && f.idx() % 1024 == 0) tick_(double(f.idx()) / double(a.n_faces()));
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
    for (int side = 0; side < 2; ++side) out_.virtual_edges[side] = virtual_edges_of(mesh_[side], int(input_[side]->n_edges()));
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
      if (touch) throw CoplanarContact("an edge lies in a face (" + where(side, edge, piece) + ")");
      return std::nullopt;
    }
    // Every other contact (a vertex on a face, edges meeting) is decided as if B were moved by an
    // infinitesimal generic vector: the same way in every test, so the curve stays consistent.
    const bool em = side == 1, fm = side == 0;
    const int sp = orient3d_perturbed(b0, b1, b2, p, {fm, fm, fm, em});
    const int sq = orient3d_perturbed(b0, b1, b2, q, {fm, fm, fm, em});
    if (sp == 0 || sq == 0) degenerate("an orientation no perturbation decides", side, edge, piece);
    if (sp == sq) return std::nullopt;
    // The edge's line crosses the plane inside the piece when it passes every triangle side the same way.
    for (const auto& t : pc.triangles) {
      int pos = 0, neg = 0;
      for (int s = 0; s < 3; ++s) {
        const int sign = orient3d_perturbed(p, q, f_mesh.points[pc.corners[t[s]]], f_mesh.points[pc.corners[t[(s + 1) % 3]]],
                                            {em, em, fm, fm});
        if (sign == 0) degenerate("an orientation no perturbation decides", side, edge, piece);
        pos += sign > 0;
        neg += sign < 0;
      }
      if (pos > 0 && neg > 0) continue;  // misses this triangle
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
    if (!A.box.meets(B.box)) return;
    std::vector<int> found;
    for (int e : A.side_edges)
      if (auto i = pierce(0, e, pb)) found.push_back(*i);
    for (int e : B.side_edges)
      if (auto i = pierce(1, e, pa)) found.push_back(*i);
    if (found.empty()) return;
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
  std::future<FaceBvh> building_bvh_b_;  // declared before mesh_ and bvh_b_: started first
  Prepared mesh_[2];
  FaceBvh bvh_b_;
  const ProgressTick& tick_;
  std::map<std::tuple<int, int, int>, std::optional<int>> cache_;
  MeshIntersection out_;
};

}  // namespace

MeshIntersection intersect_meshes(const Mesh& a, const Mesh& b, IntersectionMode mode, const ProgressTick& tick) {
  return mode == IntersectionMode::Contacts ? intersect_with_contacts(a, b, tick) : Intersector(a, b, tick).run();
}

}  // namespace airclay
