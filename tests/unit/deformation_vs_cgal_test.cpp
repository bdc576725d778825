// The deformation against the named peer, CGAL 5.5's Surface_mesh_deformation (ARAP and SRE-ARAP,
// cotangent weights), on the same meshes, regions and handle motions: every result measured by one
// module (modelling/deformation_quality). Prints the table docs/benchmarks.md keeps and writes it to
// test-output/deformation_vs_cgal.md.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/deformation_files.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/deformation.hpp"
#include "modelling/deformation_quality.hpp"
#include "peer/cgal_arap.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

struct Case {
  std::string name;
  Mesh mesh;
  std::vector<int> fixed, handle;
  glm::dmat4 transform{1.0};
  double size = 1;
};

Case survey(const std::string& name) {
  Case c{name, read_mesh(test::shared("deformation-survey/" + name + ".off"))};
  const std::vector<int> labels = read_vertex_labels(test::shared("deformation-survey/" + name + ".sel"));
  for (std::size_t v = 0; v < labels.size(); ++v)
    if (labels[v] != 1) (labels[v] == 0 ? c.fixed : c.handle).push_back(int(v));
  c.transform = read_handle_transform(test::shared("deformation-survey/" + name + ".def"));
  const Bounds b = mesh_bounds(c.mesh);
  c.size = glm::length(to_glm(b.size()));
  return c;
}

Case dino() {  // the 15 % lowest in x fixed, the 15 % highest the handle, lifted a tenth of the length
  Case c{"dino", read_mesh(test::cgal("dino.off"))};
  const Bounds b = mesh_bounds(c.mesh);
  const double w = b.max[0] - b.min[0];
  for (auto v : c.mesh.vertices()) {
    const double x = c.mesh.point(v)[0];
    if (x < b.min[0] + 0.15 * w) c.fixed.push_back(v.idx());
    if (x > b.max[0] - 0.15 * w) c.handle.push_back(v.idx());
  }
  c.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.1 * w, 0));
  c.size = glm::length(to_glm(b.size()));
  return c;
}

template <CGAL::Deformation_algorithm_tag Tag>
std::vector<Vec3> cgal_deform(const Case& c) {
  peer::CgalArapResult r = peer::cgal_arap<Tag>(c.mesh, c.fixed, c.handle, c.transform, 50, 1e-4);
  EXPECT_TRUE(r.preprocessed) << c.name;
  return std::move(r.moved);
}

std::vector<Vec3> ours(const Case& c, DeformationEnergy energy, bool detail) {
  DeformationOptions o{energy};
  o.detail = detail;
  return Deformer(c.mesh, c.fixed, c.handle, o).deform(c.transform);
}

struct Row {
  std::string method;
  DeformationQuality q;
};

std::string table_row(const std::string& mesh, const Row& r, double size) {
  char line[320];
  std::snprintf(line, sizeof line, "| %s | %s | %.4g | %.4f | %.3f | %.4f | %.3f | %.4g | %.2g |", mesh.c_str(), r.method.c_str(),
                r.q.arap_energy, r.q.mean_strain, r.q.max_strain, r.q.mean_dihedral_change, r.q.detail_residual,
                r.q.total_curvature, r.q.handle_residual / size);
  return line;
}

TEST(DeformationVsCgal, QualityMeasuresSideBySide) {
  std::ostringstream table;
  table << "| mesh | method | ARAP energy | mean strain | max strain | mean dihedral change (rad) | detail residual | "
           "total curvature ∫(k1²+k2²) | handle residual / size |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Case& c : {survey("bar"), survey("cylinder"), survey("cactus"), dino()}) {
    const DeformationTargets targets{c.fixed, c.handle, glm::dmat4(1.0), c.transform};
    std::vector<Row> rows;
    auto measure = [&](const std::string& method, const std::vector<Vec3>& moved) {
      rows.push_back({method, deformation_quality(c.mesh, moved, &targets)});
      return rows.back().q;
    };
    const DeformationQuality total = measure("airclay total + detail (default)", ours(c, DeformationEnergy::Total, true));
    measure("airclay total (thesis's L² − 2LG) + detail", ours(c, DeformationEnergy::TotalThesis, true));
    const DeformationQuality bending = measure("airclay bending + detail", ours(c, DeformationEnergy::Bending, true));
    const DeformationQuality membrane = measure("airclay membrane + detail", ours(c, DeformationEnergy::Membrane, true));
    const DeformationQuality linear = measure("airclay bending, linear", ours(c, DeformationEnergy::Bending, false));
    const DeformationQuality arap = measure("CGAL ARAP", cgal_deform<CGAL::ORIGINAL_ARAP>(c));
    const DeformationQuality sre = measure("CGAL SRE-ARAP", cgal_deform<CGAL::SRE_ARAP>(c));
    for (const Row& r : rows) table << table_row(c.name, r, c.size) << '\n';
    table << "| rest | | | | | | | " << rows[0].q.rest_total_curvature << " | |\n";

    for (const DeformationQuality* q : {&total, &bending, &membrane, &linear}) {
      EXPECT_EQ(q->fixed_residual, 0) << c.name << ": hard constraints keep F exactly";
      EXPECT_LT(q->handle_residual, 1e-9 * c.size) << c.name;
    }
    EXPECT_LT(arap.handle_residual, 1e-6 * c.size) << c.name;
    EXPECT_LT(sre.handle_residual, 1e-6 * c.size) << c.name;
    // What each method minimises, it wins on: CGAL's ARAP fits rotations only, so it keeps edge
    // lengths best (its ARAP energy and strain are the lowest); the default model fits rotations and
    // isotropic scales to the differential coordinates and bends like a plate, so it keeps the details
    // (detail residual) and the surface's local bending (dihedral angles) better than both of CGAL's.
    EXPECT_LT(total.detail_residual, linear.detail_residual) << c.name;
    EXPECT_LT(total.detail_residual, arap.detail_residual) << c.name;
    EXPECT_LT(total.detail_residual, sre.detail_residual) << c.name;
    EXPECT_LT(total.mean_dihedral_change, arap.mean_dihedral_change) << c.name;
    EXPECT_LT(arap.arap_energy, membrane.arap_energy) << c.name;
  }
  std::cout << table.str();
  std::ofstream(std::filesystem::path(AIRCLAY_TEST_OUTPUT) / "deformation_vs_cgal.md") << table.str();
}

}  // namespace
}  // namespace airclay
