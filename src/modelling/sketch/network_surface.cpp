#include "modelling/sketch/network_surface.hpp"

#include <opensubdiv/far/primvarRefiner.h>

#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "core/error.hpp"
#include "modelling/opensubdiv_refiner.hpp"
#include "modelling/sketch/base_mesh.hpp"
#include "modelling/sketch/polyline.hpp"

namespace airclay {
namespace {

namespace Far = OpenSubdiv::Far;

using Point = OsdPoint;

// A refined edge lying on a network curve, between two distances along it.
struct CurveEdge {
  int curve;
  double from, to;
  int from_vertex;  // the edge's vertex at `from`
};

// Checks that the faces make a manifold: each curve walked at most once each way.
void check_manifold(const std::vector<NetworkFace>& faces) {
  std::map<std::pair<int, bool>, int> walked;
  for (const NetworkFace& f : faces)
    for (const FaceSide& s : f.sides)
      if (++walked[{s.curve, s.reversed}] > 1)
        throw InputError("the network's faces do not make a manifold surface: curve " + std::to_string(s.curve) +
                         " borders more than two faces");
}

Mesh to_mesh(const std::vector<glm::dvec3>& positions, const std::vector<std::vector<int>>& faces) {
  Mesh mesh;
  std::vector<Mesh::VertexHandle> v;
  for (const glm::dvec3& p : positions) v.push_back(mesh.add_vertex(Vec3(p.x, p.y, p.z)));
  std::vector<Mesh::VertexHandle> corners;
  for (const auto& f : faces) {
    corners.clear();
    for (int i : f) corners.push_back(v[std::size_t(i)]);
    mesh.add_face(corners);
  }
  mesh.update_normals();
  return mesh;
}

}  // namespace

SketchSurface surface_network(const CurveNetwork& network, const SurfaceOptions& options) {
  if (options.levels < 0 || options.levels > kMaxSurfaceLevels)
    throw InputError("surface levels must be 0 to " + std::to_string(kMaxSurfaceLevels) + ", not " + std::to_string(options.levels));
  SketchSurface out;
  out.faces = find_faces(network);
  if (out.faces.faces.empty()) throw InputError("the curve network has no faces (no closed cycle of curves)");
  check_manifold(out.faces.faces);
  BaseMesh base = build_base_mesh(network, out.faces.faces, options.segments);
  if (options.smoother == SurfaceSmoother::Diffusion) relax_base_mesh(base, network);
  out.base = to_mesh(base.positions, base.faces);

  // OpenSubdiv's topology, with the sharp curves' edges as creases.
  CatmarkTopology topology;
  topology.vertices = int(base.positions.size());
  topology.corners_sharp = true;
  for (const auto& f : base.faces) {
    topology.per_face.push_back(int(f.size()));
    topology.indices.insert(topology.indices.end(), f.begin(), f.end());
  }
  for (std::size_t c = 0; c < base.curves.size(); ++c) {
    const CurveSamples& s = base.curves[c];
    if (s.vertices.empty() || !network.curve(int(c)).sharp) continue;
    for (std::size_t k = 0; k + 1 < s.vertices.size(); ++k)
      topology.crease_pairs.push_back(s.vertices[k]), topology.crease_pairs.push_back(s.vertices[k + 1]);
  }
  const std::unique_ptr<Far::TopologyRefiner> refiner = catmark_refiner(topology);
  if (!refiner) throw InputError("OpenSubdiv refused the network's base mesh (non-manifold faces?)");
  Far::TopologyRefiner::UniformOptions uniform(options.levels);
  uniform.fullTopologyInLastLevel = true;  // the last level's edges are read back
  refiner->RefineUniform(uniform);

  // Where the vertices on curves belong, level by level: a curve vertex's child stays, a curve
  // edge's child goes to the middle of the edge's stretch of curve.
  const Far::TopologyLevel& level0 = refiner->GetLevel(0);
  std::vector<std::optional<glm::dvec3>> target(base.positions.size());
  std::map<int, CurveEdge> edges;
  for (std::size_t c = 0; c < base.curves.size(); ++c) {
    const CurveSamples& s = base.curves[c];
    for (std::size_t k = 0; k < s.vertices.size(); ++k) target[std::size_t(s.vertices[k])] = base.positions[std::size_t(s.vertices[k])];
    for (std::size_t k = 0; k + 1 < s.vertices.size(); ++k)
      edges[level0.FindEdge(s.vertices[k], s.vertices[k + 1])] = {int(c), s.along[k], s.along[k + 1], s.vertices[k]};
  }
  std::vector<Point> points(std::size_t(refiner->GetNumVerticesTotal()));
  for (std::size_t v = 0; v < base.positions.size(); ++v)
    points[v] = {{base.positions[v].x, base.positions[v].y, base.positions[v].z}};
  Far::PrimvarRefinerReal<double> primvar(*refiner);
  Point* src = points.data();
  for (int level = 1; level <= options.levels; ++level) {
    const Far::TopologyLevel& parent = refiner->GetLevel(level - 1);
    const Far::TopologyLevel& child = refiner->GetLevel(level);
    Point* dst = src + parent.GetNumVertices();
    primvar.Interpolate(level, src, dst);
    std::vector<std::optional<glm::dvec3>> child_target(std::size_t(child.GetNumVertices()));
    for (std::size_t v = 0; v < target.size(); ++v)
      if (target[v]) child_target[std::size_t(parent.GetVertexChildVertex(int(v)))] = target[v];
    std::map<int, CurveEdge> child_edges;
    for (const auto& [e, ce] : edges) {
      const double middle = 0.5 * (ce.from + ce.to);
      const int mid_vertex = parent.GetEdgeChildVertex(e);
      child_target[std::size_t(mid_vertex)] = polyline_point(network.curve(ce.curve).points, middle);
      const int first_child = parent.GetVertexChildVertex(ce.from_vertex);
      for (int ch : parent.GetEdgeChildEdges(e)) {
        const Far::ConstIndexArray ev = child.GetEdgeVertices(ch);
        const bool first = ev[0] == first_child || ev[1] == first_child;
        child_edges[ch] = first ? CurveEdge{ce.curve, ce.from, middle, first_child} : CurveEdge{ce.curve, middle, ce.to, mid_vertex};
      }
    }
    for (std::size_t v = 0; v < child_target.size(); ++v)
      if (child_target[v]) dst[v] = {{child_target[v]->x, child_target[v]->y, child_target[v]->z}};
    target = std::move(child_target);
    edges = std::move(child_edges);
    src = dst;
  }
  const Far::TopologyLevel& last = refiner->GetLevel(options.levels);
  std::vector<glm::dvec3> positions;
  for (int v = 0; v < last.GetNumVertices(); ++v) positions.push_back({src[v].p[0], src[v].p[1], src[v].p[2]});
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fv = last.GetFaceVertices(f);
    faces.emplace_back(fv.begin(), fv.end());
  }
  out.surface = to_mesh(positions, faces);

  // Interpolation error: each curve point against the surface edge over its stretch of curve.
  double sum2 = 0;
  std::size_t count = 0;
  for (const auto& [e, ce] : edges) {
    const NetworkCurve& curve = network.curve(ce.curve);
    if (curve.sharp) ++out.crease_edges;
    const Far::ConstIndexArray ev = last.GetEdgeVertices(e);
    const glm::dvec3 a = positions[std::size_t(ev[0])], b = positions[std::size_t(ev[1])];
    double along = 0;
    for (std::size_t i = 0; i < curve.points.size(); ++i) {
      if (i > 0) along += glm::length(curve.points[i] - curve.points[i - 1]);
      if (along < ce.from || along > ce.to) continue;
      const glm::dvec3 d = b - a;
      const double t = glm::dot(d, d) > 0 ? std::clamp(glm::dot(curve.points[i] - a, d) / glm::dot(d, d), 0.0, 1.0) : 0.0;
      const double error = glm::length(curve.points[i] - (a + d * t));
      out.max_interpolation_error_mm = std::max(out.max_interpolation_error_mm, error);
      sum2 += error * error, ++count;
    }
  }
  out.rms_interpolation_error_mm = count ? std::sqrt(sum2 / double(count)) : 0.0;
  return out;
}

}  // namespace airclay
