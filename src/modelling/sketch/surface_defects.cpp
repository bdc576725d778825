#include "modelling/sketch/surface_defects.hpp"

#include <cstdio>

#include "core/mesh_checks.hpp"
#include "core/polygon.hpp"
#include "modelling/self_intersection.hpp"

namespace airclay {
namespace {

glm::dvec3 face_centre(const Mesh& mesh, Mesh::FaceHandle f) {
  glm::dvec3 c(0.0);
  int n = 0;
  for (auto v : mesh.fv_range(f)) c += to_glm(mesh.point(v)), ++n;
  return n ? c / double(n) : c;
}

}  // namespace

std::vector<SurfaceDefect> surface_defects(const CurveNetwork& network, const SketchSurface& surface, double tolerance_mm) {
  std::vector<SurfaceDefect> out;
  for (const NetworkFace& f : surface.faces.faces)
    if (f.sides.size() < 3)
      out.push_back({std::to_string(f.sides.size()) + "-sided face", network.nodes()[std::size_t(f.corners.front())]});
  const Mesh& mesh = surface.surface;
  const Bounds box = mesh_stats(mesh).bbox;
  const double size = box.empty ? 1.0 : box.size().max();
  for (auto f : mesh.faces()) {
    double area = 0;
    for_each_surface_triangle(mesh, f, [&](const Vec3& a, const Vec3& b, const Vec3& c) { area += 0.5 * OpenMesh::cross(b - a, c - a).norm(); });
    if (area < 1e-12 * size * size) {
      out.push_back({"face without area", face_centre(mesh, f)});
      break;  // one says enough: they come in rows
    }
  }
  if (const auto crossing = find_self_intersection(mesh))
    out.push_back({"surface crosses itself", face_centre(mesh, Mesh::FaceHandle(crossing->first))});
  if (surface.max_interpolation_error_mm > tolerance_mm) {
    char what[96];
    std::snprintf(what, sizeof what, "curve missed by %.1f mm (more than %.1f)", surface.max_interpolation_error_mm, tolerance_mm);
    out.push_back({what, surface.worst_interpolated_point});
  }
  return out;
}

std::string describe_defects(const std::vector<SurfaceDefect>& defects) {
  if (defects.empty()) return "";
  char at[96];
  const glm::dvec3& p = defects.front().where;
  std::snprintf(at, sizeof at, " at (%.0f, %.0f, %.0f) mm", p.x, p.y, p.z);
  std::string line = defects.front().what + at;
  if (defects.size() > 1) line += " and " + std::to_string(defects.size() - 1) + " more (" + defects[1].what + (defects.size() > 2 ? ", ..." : "") + ")";
  return line;
}

}  // namespace airclay
