#include "modelling/subdivision.hpp"

#include <opensubdiv/far/primvarRefiner.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/mesh_build.hpp"
#include "modelling/opensubdiv_refiner.hpp"

namespace airclay {
namespace {

namespace Far = OpenSubdiv::Far;

using Point = OsdPoint;

}  // namespace

Mesh subdivide_catmull_clark(const Mesh& mesh, const SubdivisionOptions& options) {
  if (options.levels < 1 || options.levels > kMaxSubdivisionLevels)
    throw std::invalid_argument("subdivision levels must be 1 to " + std::to_string(kMaxSubdivisionLevels));
  CatmarkTopology topology;
  topology.vertices = int(mesh.n_vertices());
  for (auto f : mesh.faces()) {
    topology.per_face.push_back(int(mesh.valence(f)));
    for (auto v : mesh.fv_range(f)) topology.indices.push_back(v.idx());
  }
  if (options.crease_angle_deg >= 0) {
    const double limit = options.crease_angle_deg * M_PI / 180.0;
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e)) continue;
      const auto h = mesh.halfedge_handle(e, 0);
      const Vec3 n0 = mesh.calc_face_normal(mesh.face_handle(h)), n1 = mesh.calc_face_normal(mesh.opposite_face_handle(h));
      const double c = std::max(-1.0, std::min(1.0, OpenMesh::dot(n0, n1) / std::max(n0.norm() * n1.norm(), 1e-300)));
      if (std::acos(c) > limit) {
        topology.crease_pairs.push_back(mesh.from_vertex_handle(h).idx());
        topology.crease_pairs.push_back(mesh.to_vertex_handle(h).idx());
      }
    }
  }
  const std::unique_ptr<Far::TopologyRefiner> refiner = catmark_refiner(topology);
  if (!refiner) throw std::invalid_argument("OpenSubdiv refused the mesh's topology (non-manifold?)");
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(options.levels));

  std::vector<Point> points(std::size_t(refiner->GetNumVerticesTotal()));
  for (auto v : mesh.vertices())
    for (int k = 0; k < 3; ++k) points[v.idx()].p[k] = mesh.point(v)[k];
  Far::PrimvarRefinerReal<double> primvar(*refiner);
  Point* src = points.data();
  for (int level = 1; level <= options.levels; ++level) {
    Point* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
    primvar.Interpolate(level, src, dst);
    src = dst;
  }
  const Far::TopologyLevel& last = refiner->GetLevel(options.levels);
  // The refined faces in one pass (core/mesh_build): five levels of a small mesh are a million quads.
  Mesh out;
  PolygonFaces faces;
  faces.reserve(std::size_t(last.GetNumFaces()), std::size_t(last.GetNumFaceVertices()));
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fv = last.GetFaceVertices(f);
    faces.add(std::span<const int>(&fv[0], std::size_t(fv.size())));
  }
  reserve_vertices_on_huge_pages(out, std::size_t(last.GetNumVertices()));
  for (int i = 0; i < last.GetNumVertices(); ++i) out.add_vertex(Vec3(src[i].p[0], src[i].p[1], src[i].p[2]));
  if (add_polygon_faces(out, std::move(faces)) == FacesAdded::SomeRefused)
    throw std::invalid_argument("the subdivided faces do not join into a mesh (non-manifold input?)");
  return out;
}

}  // namespace airclay
