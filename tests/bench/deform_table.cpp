// The deformation quality table of docs/deformation.md, beside the named peer (CGAL 5.5's
// Surface_mesh_deformation, ARAP) on CGAL's own meshes: the lowest tenth of the height (y) fixed, the
// highest tenth lifted by a fifth of the height, or turned 75 degrees about the vertical through its
// centre. Each method run to convergence: ours to a largest vertex move of 1e-5 of the size (at most
// 500 alternations), CGAL's to its relative energy change of 1e-6 (at most 500 iterations).
// Run by hand: build/tests/bench/deform_table [--all-energies] > table.md
#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/deformation.hpp"
#include "modelling/deformation_quality.hpp"
#include "modelling/self_intersection.hpp"
#include "peer/cgal_arap.hpp"

namespace airclay {
namespace {

struct Case {
  std::string name;
  Mesh mesh;
  std::vector<int> fixed, handle;
  glm::dmat4 transform{1.0};
};

Case make_case(const std::string& name, bool twist) {
  Case c{name + (twist ? ", twist 75°" : ", lift"), read_mesh(std::string(AIRCLAY_CGAL_DATA) + "/" + name + ".off")};
  const Bounds b = mesh_bounds(c.mesh);
  const double height = b.max[1] - b.min[1];
  glm::dvec3 centre(0.0);
  for (auto v : c.mesh.vertices()) {
    const double y = c.mesh.point(v)[1];
    if (y < b.min[1] + 0.1 * height) c.fixed.push_back(v.idx());
    if (y > b.max[1] - 0.1 * height) c.handle.push_back(v.idx()), centre += to_glm(c.mesh.point(v));
  }
  centre /= double(c.handle.size());
  c.transform = twist ? glm::translate(glm::dmat4(1.0), centre) * glm::rotate(glm::dmat4(1.0), glm::radians(75.0), glm::dvec3(0, 1, 0)) *
                            glm::translate(glm::dmat4(1.0), -centre)
                      : glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.2 * height, 0));
  return c;
}

struct Run {
  std::vector<Vec3> moved;
  double ms = 0;
  int iterations = 0;
  bool converged = true;
};

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

Run cgal_arap(const Case& c) {
  const auto t0 = Clock::now();
  Run r;
  r.moved = peer::cgal_arap(c.mesh, c.fixed, c.handle, c.transform, 500, 1e-6).moved;
  r.ms = ms_since(t0);
  r.iterations = -1;  // CGAL does not say
  return r;
}

Run ours(const Case& c, DeformationEnergy energy, bool similarity) {
  DeformationOptions o{energy};
  o.detail = true;
  o.similarity = similarity;
  o.tolerance = 1e-5;
  o.max_iterations = 500;
  const auto t0 = Clock::now();
  DeformationReport report;
  Run r;
  r.moved = Deformer(c.mesh, c.fixed, c.handle, o).deform(c.transform, &report);
  r.ms = ms_since(t0);
  r.iterations = report.iterations;
  r.converged = report.last_change < o.tolerance;
  return r;
}

void row(const Case& c, const char* method, const Run& r) {
  const DeformationQuality q = deformation_quality(c.mesh, r.moved);
  Mesh result = c.mesh;
  for (auto v : result.vertices()) result.set_point(v, r.moved[std::size_t(v.idx())]);
  const bool crosses = find_self_intersection(result).has_value();
  char iterations[32];
  if (r.iterations < 0) std::snprintf(iterations, sizeof iterations, "-");
  else std::snprintf(iterations, sizeof iterations, "%d%s", r.iterations, r.converged ? "" : " (not converged)");
  std::printf("| %s | %s | %.3f | %.4f | %.3f | %.3f | %.4f | %.4f | %s | %d | %s | %.0f |\n", c.name.c_str(), method, q.volume_ratio,
              q.mean_strain, q.max_strain, q.area_ratio, q.mean_angle_change, q.mean_dihedral_change, crosses ? "yes" : "no",
              q.flipped_faces, iterations, r.ms);
  std::fflush(stdout);
}

}  // namespace
}  // namespace airclay

int main(int argc, char** argv) {
  using namespace airclay;
  const bool all = argc > 1 && std::strcmp(argv[1], "--all-energies") == 0;
  std::printf("| mesh, motion | method | volume ratio | mean strain | max strain | area ratio | mean angle change (rad) | "
              "mean dihedral change (rad) | crosses itself | flipped faces | alternations | ms |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"elephant", "camel", "armadillo", "bunny00", "refined_elephant"})
    for (bool twist : {false, true}) {
      const Case c = make_case(name, twist);
      row(c, "CGAL ARAP", cgal_arap(c));
      row(c, "airclay default (total + detail)", ours(c, DeformationEnergy::Total, false));
      if (!all) continue;
      row(c, "total + thesis's detail (rotations, scales)", ours(c, DeformationEnergy::Total, true));
      row(c, "bending + detail", ours(c, DeformationEnergy::Bending, false));
      row(c, "membrane + detail", ours(c, DeformationEnergy::Membrane, false));
      row(c, "combined + detail", ours(c, DeformationEnergy::Combined, false));
      row(c, "total-thesis + detail", ours(c, DeformationEnergy::TotalThesis, false));
    }
}
