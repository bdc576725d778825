#include "modelling/sketch/network_surface.hpp"

#include <opensubdiv/far/primvarRefiner.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "core/error.hpp"
#include "core/mesh_build.hpp"
#include "modelling/opensubdiv_refiner.hpp"
#include "modelling/sketch/base_mesh.hpp"
#include "modelling/sketch/polyline.hpp"

namespace airclay {
namespace {

// How far the fit of the curves carries the control net beside them (rings at the last level but
// one; the base's curves have 4 segments, so 8 rings there is a base edge and a half at level 3;
// docs/sketching.md has the bends it gives).
constexpr int kSpreadRings = 8;

namespace Far = OpenSubdiv::Far;

// An edge lying on a network curve: its vertices (a at `from`) and the stretch of curve it spans.
struct CurveEdge {
  int a, b;
  int curve;
  double from, to;
};

// A quad mesh whose vertices on curves know their places on them.
struct TaggedMesh {
  std::vector<glm::dvec3> positions;
  std::vector<std::vector<int>> faces;
  std::vector<std::optional<glm::dvec3>> on_curve;  // the vertex's place on its curve
  std::vector<CurveEdge> curve_edges;
  std::vector<int> face_of;  // the network face each quad fills
  std::vector<std::pair<int, double>> curve_at;  // a curve vertex's curve (a node's: the least hash) and mm along it
  // The refiner whose last level this mesh is, when it came from one (its limit masks are ready).
  std::shared_ptr<const Far::TopologyRefiner> refiner;
};

// Checks that the faces make a manifold: each curve walked at most once each way.
void check_manifold(const std::vector<NetworkFace>& faces) {
  std::map<std::pair<int, bool>, int> walked;
  for (const NetworkFace& f : faces)
    for (const FaceSide& s : f.sides)
      if (++walked[{s.curve, s.reversed}] > 1)
        throw InputError("the network's faces do not make a manifold surface: curve " + std::to_string(s.curve) +
                         " borders more than two faces");
  // A face through a node twice is no polygon (the face search could not untangle the network there).
  for (const NetworkFace& f : faces)
    if (const int twice = f.repeated_corner(); twice >= 0)
      throw InputError("a face of the network runs through node " + std::to_string(twice) +
                       " twice; draw a curve across it or open it");
}

CatmarkTopology topology_of(const TaggedMesh& mesh, const CurveNetwork& network) {
  CatmarkTopology t;
  t.vertices = int(mesh.positions.size());
  t.corners_sharp = true;
  for (const auto& f : mesh.faces) {
    t.per_face.push_back(int(f.size()));
    t.indices.insert(t.indices.end(), f.begin(), f.end());
  }
  for (const CurveEdge& e : mesh.curve_edges)
    if (network.curve(e.curve).sharp) t.crease_pairs.push_back(e.a), t.crease_pairs.push_back(e.b);
  return t;
}

std::unique_ptr<Far::TopologyRefiner> new_refiner(const TaggedMesh& mesh, const CurveNetwork& network) {
  std::unique_ptr<Far::TopologyRefiner> refiner = catmark_refiner(topology_of(mesh, network));
  if (!refiner) throw InputError("OpenSubdiv refused the network's base mesh (non-manifold faces?)");
  return refiner;
}

std::vector<OsdPoint> osd_points(const std::vector<glm::dvec3>& positions, std::size_t size) {
  std::vector<OsdPoint> out(size);
  for (std::size_t v = 0; v < positions.size(); ++v) out[v] = {{positions[v].x, positions[v].y, positions[v].z}};
  return out;
}

// Catmull-Clark, `levels` steps. A curve vertex's child keeps its place; a curve edge's child
// vertex takes the middle of the edge's stretch of curve.
TaggedMesh refine(const TaggedMesh& mesh, const CurveNetwork& network, int levels) {
  if (levels == 0) return mesh;
  std::shared_ptr<Far::TopologyRefiner> refiner = new_refiner(mesh, network);
  Far::TopologyRefiner::UniformOptions uniform(levels);
  uniform.fullTopologyInLastLevel = true;
  refiner->RefineUniform(uniform);
  std::vector<OsdPoint> points = osd_points(mesh.positions, std::size_t(refiner->GetNumVerticesTotal()));
  const Far::PrimvarRefinerReal<double> primvar(*refiner);
  OsdPoint* src = points.data();
  std::vector<std::optional<glm::dvec3>> on_curve = mesh.on_curve;
  std::vector<std::pair<int, double>> curve_at = mesh.curve_at;
  std::vector<CurveEdge> edges = mesh.curve_edges;
  for (int level = 1; level <= levels; ++level) {
    const Far::TopologyLevel& parent = refiner->GetLevel(level - 1);
    OsdPoint* dst = src + parent.GetNumVertices();
    primvar.Interpolate(level, src, dst);
    std::vector<std::optional<glm::dvec3>> child_on_curve(std::size_t(refiner->GetLevel(level).GetNumVertices()));
    std::vector<std::pair<int, double>> child_curve_at(child_on_curve.size(), {-1, 0.0});
    for (std::size_t v = 0; v < on_curve.size(); ++v)
      if (on_curve[v]) {
        child_on_curve[std::size_t(parent.GetVertexChildVertex(int(v)))] = on_curve[v];
        child_curve_at[std::size_t(parent.GetVertexChildVertex(int(v)))] = curve_at[v];
      }
    std::vector<CurveEdge> child_edges;
    for (const CurveEdge& e : edges) {
      const double middle = 0.5 * (e.from + e.to);
      const int mid = parent.GetEdgeChildVertex(parent.FindEdge(e.a, e.b));
      child_on_curve[std::size_t(mid)] = polyline_point(network.curve(e.curve).points, middle);
      child_curve_at[std::size_t(mid)] = {e.curve, middle};
      child_edges.push_back({parent.GetVertexChildVertex(e.a), mid, e.curve, e.from, middle});
      child_edges.push_back({mid, parent.GetVertexChildVertex(e.b), e.curve, middle, e.to});
    }
    on_curve = std::move(child_on_curve);
    curve_at = std::move(child_curve_at);
    edges = std::move(child_edges);
    src = dst;
  }
  const Far::TopologyLevel& last = refiner->GetLevel(levels);
  TaggedMesh out;
  for (int v = 0; v < last.GetNumVertices(); ++v) out.positions.push_back({src[v].p[0], src[v].p[1], src[v].p[2]});
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fv = last.GetFaceVertices(f);
    out.faces.emplace_back(fv.begin(), fv.end());
  }
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    int parent = f;
    for (int level = levels; level > 0; --level) parent = refiner->GetLevel(level).GetFaceParentFace(parent);
    out.face_of.push_back(mesh.face_of[std::size_t(parent)]);
  }
  out.on_curve = std::move(on_curve);
  out.curve_at = std::move(curve_at);
  out.curve_edges = std::move(edges);
  out.refiner = std::move(refiner);
  return out;
}

std::shared_ptr<const Far::TopologyRefiner> refiner_of(TaggedMesh& mesh, const CurveNetwork& network) {
  if (!mesh.refiner) mesh.refiner = new_refiner(mesh, network);
  return mesh.refiner;
}

// The fit of the curve vertices carrying the control net beside them: each off-curve control point
// within `spread` rings of a curve moves as the curve points nearest it do, in full beside the curve
// and fading out (a half cosine), so the limit stays smooth across a curve. Moving the curve's
// control points alone raised a ridge along it, higher at each level; a move that fades from the
// curve itself (a tent) still left one. Within `spread` rings of a node (a curve vertex with other
// than two curve neighbours) the carry goes from half at the node to full: near a corner the
// curves' moves are large and pull every way, and carried in full they folded a rounded box's
// corner. The moves are a function of the curve points' alone, so an unchanged part whose curve
// points are frozen comes out the same.
class CarryBesideCurves {
 public:
  CarryBesideCurves(const TaggedMesh& mesh, int spread) : spread_(spread), inward_(mesh.positions.size()), by_ring_(std::size_t(spread) + 1),
                                                          near_node_(mesh.positions.size(), 1.0), moved_(mesh.positions.size()) {
    const std::size_t n = mesh.positions.size();
    std::vector<std::vector<int>> neighbours(n);
    for (const auto& f : mesh.faces)
      for (std::size_t k = 0; k < f.size(); ++k) {
        const int a = f[k], b = f[(k + 1) % f.size()];
        neighbours[std::size_t(a)].push_back(b), neighbours[std::size_t(b)].push_back(a);
      }
    // Off-curve vertices by rings out from the curves, each with its neighbours one ring in.
    std::vector<int> ring(n, -1);
    for (std::size_t v = 0; v < n; ++v)
      if (mesh.on_curve[v]) ring[v] = 0, by_ring_[0].push_back(int(v));
    for (int r = 1; r <= spread; ++r)
      for (int u : by_ring_[std::size_t(r - 1)])
        for (int w : neighbours[std::size_t(u)]) {
          if (ring[std::size_t(w)] < 0) ring[std::size_t(w)] = r, by_ring_[std::size_t(r)].push_back(w);
          std::vector<int>& in = inward_[std::size_t(w)];
          if (ring[std::size_t(w)] == r && std::find(in.begin(), in.end(), u) == in.end()) in.push_back(u);
        }
    // Rings from the nodes.
    std::vector<int> hops(n, -1), frontier;
    for (std::size_t v = 0; v < n; ++v) {
      if (!mesh.on_curve[v]) continue;
      std::vector<int> on;
      for (int w : neighbours[v])
        if (mesh.on_curve[std::size_t(w)] && std::find(on.begin(), on.end(), w) == on.end()) on.push_back(w);
      if (on.size() != 2) hops[v] = 0, frontier.push_back(int(v));
    }
    for (int h = 1; h <= spread && !frontier.empty(); ++h) {
      std::vector<int> next;
      for (int u : frontier)
        for (int w : neighbours[std::size_t(u)])
          if (hops[std::size_t(w)] < 0) hops[std::size_t(w)] = h, next.push_back(w);
      frontier.swap(next);
    }
    for (std::size_t v = 0; v < n; ++v) near_node_[v] = hops[v] < 0 ? 1.0 : std::max(0.5, double(hops[v]) / spread);
  }

  // The off-curve control points moved as the curve points' controls (against `rest`) say.
  void apply(std::vector<OsdPoint>& control, const std::vector<glm::dvec3>& rest) {
    for (int v : by_ring_[0])
      moved_[std::size_t(v)] = glm::dvec3(control[std::size_t(v)].p[0], control[std::size_t(v)].p[1], control[std::size_t(v)].p[2]) - rest[std::size_t(v)];
    for (int r = 1; r <= spread_; ++r) {
      const double fade = 0.5 * (1 + std::cos(M_PI * (r - 1) / spread_));
      for (int v : by_ring_[std::size_t(r)]) {
        glm::dvec3 sum(0.0);
        for (int u : inward_[std::size_t(v)]) sum += moved_[std::size_t(u)];
        moved_[std::size_t(v)] = sum / double(inward_[std::size_t(v)].size());  // unfaded, for the next ring
        const double w = fade * near_node_[std::size_t(v)];
        for (int k = 0; k < 3; ++k) control[std::size_t(v)].p[k] = rest[std::size_t(v)][k] + w * moved_[std::size_t(v)][k];
      }
    }
  }

 private:
  int spread_;
  std::vector<std::vector<int>> inward_, by_ring_;
  std::vector<double> near_node_;
  std::vector<glm::dvec3> moved_;
};

// The control points of the vertices on curves moved until the limit surface passes through their
// places (progressive iterative approximation: each step adds the residual; it converges because a
// limit point weighs its own control point most). Returns the limit positions.
// Control points given in `frozen` stay as given (an unchanged part's, from the last update); with
// `spread` > 0 the fit carries the control net beside the curves that many rings (above).
std::vector<glm::dvec3> fit_limit(TaggedMesh& mesh, const CurveNetwork& network, bool all_vertices,
                                  const std::vector<std::optional<glm::dvec3>>& frozen = {}, int spread = 0) {
  const std::shared_ptr<const Far::TopologyRefiner> refiner = refiner_of(mesh, network);
  const Far::PrimvarRefinerReal<double> primvar(*refiner);
  std::vector<OsdPoint> control = osd_points(mesh.positions, mesh.positions.size()), limit(mesh.positions.size());
  const std::vector<glm::dvec3> target = mesh.positions;
  for (std::size_t v = 0; v < frozen.size(); ++v)
    if (frozen[v]) control[v] = {{frozen[v]->x, frozen[v]->y, frozen[v]->z}};
  std::optional<CarryBesideCurves> carry;
  if (spread > 0) carry.emplace(mesh, spread);
  for (int iteration = 0; iteration < 50; ++iteration) {
    if (carry) carry->apply(control, target);
    primvar.Limit(control, limit);
    double worst = 0;
    for (std::size_t v = 0; v < control.size(); ++v) {
      if ((!mesh.on_curve[v] && !all_vertices) || (v < frozen.size() && frozen[v])) continue;
      const glm::dvec3 goal = mesh.on_curve[v] ? *mesh.on_curve[v] : target[v];
      for (int k = 0; k < 3; ++k) {
        const double r = goal[k] - limit[v].p[k];
        control[v].p[k] += r;
        worst = std::max(worst, std::abs(r));
      }
    }
    if (worst < 1e-3) break;  // a micrometre
  }
  if (carry) carry->apply(control, target);
  primvar.Limit(control, limit);
  std::vector<glm::dvec3> out;
  for (std::size_t v = 0; v < control.size(); ++v) {
    mesh.positions[v] = {control[v].p[0], control[v].p[1], control[v].p[2]};
    out.push_back({limit[v].p[0], limit[v].p[1], limit[v].p[2]});
  }
  return out;
}

std::vector<glm::dvec3> limit_of(TaggedMesh& mesh, const CurveNetwork& network) {
  const std::shared_ptr<const Far::TopologyRefiner> refiner = refiner_of(mesh, network);
  const Far::PrimvarRefinerReal<double> primvar(*refiner);
  std::vector<OsdPoint> control = osd_points(mesh.positions, mesh.positions.size()), limit(mesh.positions.size());
  primvar.Limit(control, limit);
  std::vector<glm::dvec3> out;
  for (const OsdPoint& p : limit) out.push_back({p.p[0], p.p[1], p.p[2]});
  return out;
}

// Into `mesh` (empty): OpenMesh's meshes copy when assigned. The faces in one pass (core/mesh_build):
// add_face one by one, even reserved, was half of a level-3 update.
void to_mesh(const std::vector<glm::dvec3>& positions, const std::vector<std::vector<int>>& faces, Mesh& mesh) {
  PolygonFaces polygons;
  std::size_t corners_total = 0;
  for (const auto& f : faces) corners_total += f.size();
  polygons.reserve(faces.size(), corners_total);
  for (const auto& f : faces) polygons.add(f);
  mesh.reserve(positions.size(), corners_total / 2 + positions.size() / 8 + 8, faces.size());
  for (const glm::dvec3& p : positions) mesh.add_vertex(Vec3(p.x, p.y, p.z));
  if (add_polygon_faces(mesh, polygons) == FacesAdded::SomeRefused)
    throw InputError("the surface could not be built: a face would not join its neighbours");
}

TaggedMesh tagged_base(const BaseMesh& base, const std::vector<std::uint64_t>& hashes) {
  TaggedMesh mesh{base.positions, base.faces, std::vector<std::optional<glm::dvec3>>(base.positions.size()), {}, base.face_of_quad,
                  std::vector<std::pair<int, double>>(base.positions.size(), {-1, 0.0}), nullptr};
  for (std::size_t c = 0; c < base.curves.size(); ++c) {
    const CurveSamples& s = base.curves[c];
    for (std::size_t k = 0; k < s.vertices.size(); ++k) {
      auto& at = mesh.curve_at[std::size_t(s.vertices[k])];
      if (at.first < 0 || hashes[c] < hashes[std::size_t(at.first)]) at = {int(c), s.along[k]};
    }
    for (int v : s.vertices) mesh.on_curve[std::size_t(v)] = base.positions[std::size_t(v)];
    for (std::size_t k = 0; k + 1 < s.vertices.size(); ++k) mesh.curve_edges.push_back({s.vertices[k], s.vertices[k + 1], int(c), s.along[k], s.along[k + 1]});
  }
  return mesh;
}

// A curve's content: its points and sharp mark.
std::uint64_t curve_hash(const NetworkCurve& curve) {
  std::uint64_t h = curve.sharp ? 0x9e3779b97f4a7c15ull : 0x2545f4914f6cdd1dull;
  for (const glm::dvec3& p : curve.points)
    for (int k = 0; k < 3; ++k) h = (h ^ std::hash<double>{}(p[k])) * 0x100000001b3ull;
  return h;
}

// A face starts at its side whose curve hashes least, so the same face is built in the same order
// whatever the curves' indices.
std::uint64_t canonical_face(NetworkFace& face, const std::vector<std::uint64_t>& hashes) {
  std::size_t first = 0;
  for (std::size_t s = 1; s < face.sides.size(); ++s)
    if (hashes[std::size_t(face.sides[s].curve)] < hashes[std::size_t(face.sides[first].curve)]) first = s;
  std::rotate(face.sides.begin(), face.sides.begin() + long(first), face.sides.end());
  std::rotate(face.corners.begin(), face.corners.begin() + long(first), face.corners.end());
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const FaceSide& s : face.sides) h = (h ^ hashes[std::size_t(s.curve)] ^ (s.reversed ? 0x5bd1e995ull : 0)) * 0x100000001b3ull;
  return h;
}

}  // namespace

SketchSurface surface_network(const CurveNetwork& network, const SurfaceOptions& options) {
  SurfaceBuilder builder;
  return builder.update(network, options);
}

SketchSurface SurfaceBuilder::update(const CurveNetwork& network, const SurfaceOptions& options) {
  if (options.levels < 0 || options.levels > kMaxSurfaceLevels)
    throw InputError("surface levels must be 0 to " + std::to_string(kMaxSurfaceLevels) + ", not " + std::to_string(options.levels));
  SketchSurface out;
  out.faces = find_faces(network);
  if (out.faces.faces.empty()) throw InputError("the curve network has no faces (no closed cycle of curves)");
  check_manifold(out.faces.faces);
  std::vector<std::uint64_t> hashes;
  for (const NetworkCurve& curve : network.curves()) hashes.push_back(curve_hash(curve));
  std::vector<std::uint64_t> signature;
  for (NetworkFace& f : out.faces.faces) signature.push_back(canonical_face(f, hashes));
  BaseMesh base = build_base_mesh(network, out.faces.faces, options.segments);

  // Faces whose curves are new, and their neighbours, are rebuilt; the others keep their points.
  const bool same_options = options.segments == segments_ && options.smoother == smoother_;
  const std::size_t face_count = out.faces.faces.size();
  std::vector<char> rebuild(face_count, 0);
  for (std::size_t f = 0; f < face_count; ++f) {
    const auto it = faces_.find(signature[f]);
    const auto [first, end] = base.face_vertices[f];
    rebuild[f] = !same_options || it == faces_.end() || it->second.relaxed.size() != std::size_t(end - first);
  }
  std::vector<char> region = rebuild;
  for (std::size_t f = 0; f < face_count; ++f) {
    if (!rebuild[f]) continue;
    for (std::size_t g = 0; g < face_count; ++g)
      if (!region[g])
        for (const FaceSide& a : out.faces.faces[f].sides)
          for (const FaceSide& b : out.faces.faces[g].sides) region[g] = region[g] || a.curve == b.curve;
  }
  std::vector<char> movable(base.positions.size(), 0);
  faces_rebuilt_ = 0;
  for (std::size_t f = 0; f < face_count; ++f) {
    const auto [first, end] = base.face_vertices[f];
    if (region[f]) {
      ++faces_rebuilt_;
      for (int v = first; v < end; ++v) movable[std::size_t(v)] = 1;
    } else {
      const std::vector<glm::dvec3>& kept = faces_.at(signature[f]).relaxed;
      for (int v = first; v < end; ++v) base.positions[std::size_t(v)] = kept[std::size_t(v - first)];
    }
  }
  if (options.smoother == SurfaceSmoother::Diffusion)
    relax_base_mesh(base, network, faces_rebuilt_ == face_count ? std::vector<char>{} : movable);
  std::map<std::uint64_t, FaceCache> faces;
  for (std::size_t f = 0; f < face_count; ++f) {
    const auto [first, end] = base.face_vertices[f];
    faces[signature[f]].relaxed.assign(base.positions.begin() + first, base.positions.begin() + end);
  }
  segments_ = options.segments;
  smoother_ = options.smoother;
  to_mesh(base.positions, base.faces, out.base);

  // The whole base mesh fitted so the limit surface passes through it (its curve vertices on the
  // curves, the rest on the diffused surface), refined to one level short of the last, its curve
  // vertices fitted again so the limit passes through those too, refined once more and put on the
  // limit surface. Fitting every vertex of the last level instead would interpolate the curves
  // more closely but leaves a ripple beside each curve (the neighbours do not follow).
  // Outside the faces a change reached, the control points are the last update's (so the surface
  // there stays exactly as it was): the base's, and the curve vertices' one level before the last.
  const bool same_levels = same_options && options.levels == levels_;
  std::vector<char> region_curve(network.curves().size(), 0), region_vertex(base.positions.size(), 0);
  for (std::size_t f = 0; f < face_count; ++f) {
    if (!region[f]) continue;
    for (const FaceSide& s : out.faces.faces[f].sides) {
      region_curve[std::size_t(s.curve)] = 1;
      for (int v : base.curves[std::size_t(s.curve)].vertices) region_vertex[std::size_t(v)] = 1;
    }
    for (int v = base.face_vertices[f].first; v < base.face_vertices[f].second; ++v) region_vertex[std::size_t(v)] = 1;
  }
  std::vector<char> region_node(network.nodes().size(), 0);
  for (std::size_t c = 0; c < network.curves().size(); ++c)
    if (region_curve[c]) region_node[std::size_t(network.curve(int(c)).from)] = region_node[std::size_t(network.curve(int(c)).to)] = 1;
  TaggedMesh mesh = tagged_base(base, hashes);
  auto key = [&](const std::pair<int, double>& at) { return std::make_pair(hashes[std::size_t(at.first)], at.second); };
  std::vector<std::optional<glm::dvec3>> frozen(base.positions.size());
  if (same_levels)
    for (std::size_t f = 0; f < face_count; ++f) {
      if (region[f]) continue;
      const auto [first, end] = base.face_vertices[f];
      const auto it = faces_.find(signature[f]);
      if (it != faces_.end() && it->second.control.size() == std::size_t(end - first))
        for (int v = first; v < end; ++v) frozen[std::size_t(v)] = it->second.control[std::size_t(v - first)];
      for (const FaceSide& s : out.faces.faces[f].sides)
        for (int v : base.curves[std::size_t(s.curve)].vertices)
          if (!region_vertex[std::size_t(v)])
            if (const auto c = curve_control_.find(key(mesh.curve_at[std::size_t(v)])); c != curve_control_.end()) frozen[std::size_t(v)] = c->second;
    }
  std::vector<glm::dvec3> positions = fit_limit(mesh, network, true, frozen);
  curve_control_.clear();
  for (std::size_t f = 0; f < face_count; ++f) {
    const auto [first, end] = base.face_vertices[f];
    faces[signature[f]].control.assign(mesh.positions.begin() + first, mesh.positions.begin() + end);
  }
  faces_ = std::move(faces);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (mesh.curve_at[v].first >= 0) curve_control_[key(mesh.curve_at[v])] = mesh.positions[v];
  if (!same_levels) level_control_.clear();
  if (options.levels > 0) {
    mesh = refine(mesh, network, options.levels - 1);
    std::vector<std::optional<glm::dvec3>> level_frozen(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const auto [c, along] = mesh.curve_at[v];
      if (c < 0 || region_curve[std::size_t(c)]) continue;
      const NetworkCurve& curve = network.curve(c);
      const bool at_from = along == 0, at_to = along == base.curves[std::size_t(c)].along.back();  // as sampled
      if ((at_from && region_node[std::size_t(curve.from)]) || (at_to && region_node[std::size_t(curve.to)])) continue;
      if (const auto it = level_control_.find(key(mesh.curve_at[v])); it != level_control_.end()) level_frozen[v] = it->second;
    }
    fit_limit(mesh, network, false, level_frozen, kSpreadRings);
    level_control_.clear();
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
      if (mesh.curve_at[v].first >= 0) level_control_[key(mesh.curve_at[v])] = mesh.positions[v];
    mesh = refine(mesh, network, 1);
    positions = limit_of(mesh, network);
  }
  levels_ = options.levels;
  to_mesh(positions, mesh.faces, out.surface);
  out.face_of = mesh.face_of;

  // Interpolation error: each curve point against the surface edge over its stretch of curve (the
  // points' distances along their curve summed once a curve).
  std::vector<std::vector<double>> along(network.curves().size());
  double sum2 = 0;
  std::size_t count = 0;
  for (const CurveEdge& e : mesh.curve_edges) {
    const NetworkCurve& curve = network.curve(e.curve);
    if (curve.sharp) ++out.crease_edges;
    out.curve_edges.push_back({e.a, e.b, e.curve});
    std::vector<double>& s = along[std::size_t(e.curve)];
    if (s.empty()) {
      s.push_back(0);
      for (std::size_t i = 1; i < curve.points.size(); ++i) s.push_back(s.back() + glm::length(curve.points[i] - curve.points[i - 1]));
    }
    const glm::dvec3 a = positions[std::size_t(e.a)], d = positions[std::size_t(e.b)] - a;
    for (auto i = std::size_t(std::lower_bound(s.begin(), s.end(), e.from) - s.begin()); i < s.size() && s[i] <= e.to; ++i) {
      const double t = glm::dot(d, d) > 0 ? std::clamp(glm::dot(curve.points[i] - a, d) / glm::dot(d, d), 0.0, 1.0) : 0.0;
      const double error = glm::length(curve.points[i] - (a + d * t));
      if (error > out.max_interpolation_error_mm) {
        out.max_interpolation_error_mm = error;
        out.worst_interpolated_point = curve.points[i];
      }
      sum2 += error * error, ++count;
    }
  }
  out.rms_interpolation_error_mm = count ? std::sqrt(sum2 / double(count)) : 0.0;
  return out;
}

}  // namespace airclay
