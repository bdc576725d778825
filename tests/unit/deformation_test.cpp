// Variational deformation (thesis section 4.3) on the deformation survey's meshes: the cotangent
// Laplacian's identities, hard constraints holding exactly, the membrane solution's maximum principle,
// soft constraints approaching hard ones, and refusals of bad regions.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "core/deformation_files.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/deformation.hpp"
#include "modelling/deformation_quality.hpp"
#include "modelling/laplacian.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

struct Survey {
  Mesh mesh;
  std::vector<int> fixed, handle;
  glm::dmat4 transform;
};

Survey survey(const std::string& name) {
  const auto dir = test::shared("deformation-survey");
  Survey s{read_mesh(dir / (name + ".off")), {}, {}, read_handle_transform(dir / (name + ".def"))};
  const std::vector<int> labels = read_vertex_labels(dir / (name + ".sel"));
  for (std::size_t v = 0; v < labels.size(); ++v) {
    if (labels[v] == 0) s.fixed.push_back(int(v));
    if (labels[v] == 2) s.handle.push_back(int(v));
  }
  return s;
}

TEST(Laplacian, RowsSumToZeroAndTheAreasToTheSurfaceArea) {
  const Mesh bar = survey("bar").mesh;
  const Laplacian l = cotangent_laplacian(bar);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(l.stiffness.cols());
  EXPECT_LT((l.stiffness * ones).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(l.area.sum(), mesh_stats(bar).area, 1e-9 * mesh_stats(bar).area);
  const Eigen::SparseMatrix<double> asymmetry = l.stiffness - Eigen::SparseMatrix<double>(l.stiffness.transpose());
  EXPECT_LT(asymmetry.norm(), 1e-12);
}

TEST(Laplacian, LinearFunctionsAreHarmonicInsideAFlatMesh) {
  // A flat grid of quads, its inner vertices shifted in the plane: the cotangent weights' linear
  // precision makes C x vanish at every inner vertex, quads and all (through their fans).
  Mesh grid;
  const int n = 8;
  std::vector<Mesh::VertexHandle> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      const double dx = inner ? 0.2 * std::sin(3.0 * i + 7.0 * j) : 0, dy = inner ? 0.2 * std::cos(5.0 * i + 2.0 * j) : 0;
      v.push_back(grid.add_vertex(Vec3(i + dx, j + dy, 0.0)));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      grid.add_face(v[j * (n + 1) + i], v[j * (n + 1) + i + 1], v[(j + 1) * (n + 1) + i + 1], v[(j + 1) * (n + 1) + i]);
  const Laplacian l = cotangent_laplacian(grid);
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::VectorXd x(grid.n_vertices());
    for (auto h : grid.vertices()) x[h.idx()] = grid.point(h)[axis];
    const Eigen::VectorXd cx = l.stiffness * x;
    for (auto h : grid.vertices())
      if (!grid.is_boundary(h)) {
        EXPECT_NEAR(cx[h.idx()], 0.0, 1e-12);
      }
  }
  EXPECT_NEAR(l.area.sum(), mesh_stats(grid).area, 1e-12 * mesh_stats(grid).area);
}

TEST(Deformation, TheIdentityChangesNothing) {
  const Survey s = survey("cylinder");
  for (DeformationEnergy e : {DeformationEnergy::Membrane, DeformationEnergy::Bending, DeformationEnergy::Combined}) {
    const std::vector<Vec3> out = Deformer(s.mesh, s.fixed, s.handle, {e}).deform(glm::dmat4(1.0));
    double worst = 0;
    for (auto v : s.mesh.vertices()) worst = std::max(worst, (out[v.idx()] - s.mesh.point(v)).norm());
    EXPECT_LT(worst, 1e-9) << to_string(e);
  }
}

TEST(Deformation, HardConstraintsHoldExactlyOnTheTwistedBar) {
  const Survey s = survey("bar");  // the survey's 135-degree twist
  const std::vector<Vec3> out = Deformer(s.mesh, s.fixed, s.handle, {DeformationEnergy::Bending}).deform(s.transform);
  for (int v : s.fixed) EXPECT_EQ(out[v], s.mesh.point(Mesh::VertexHandle(v)));
  double worst = 0, moved = 0;
  for (int v : s.handle) {
    const Vec3 p = s.mesh.point(Mesh::VertexHandle(v));
    const glm::dvec3 q(s.transform * glm::dvec4(p[0], p[1], p[2], 1.0));
    worst = std::max(worst, (out[v] - Vec3(q.x, q.y, q.z)).norm());
  }
  for (auto v : s.mesh.vertices()) moved = std::max(moved, (out[v.idx()] - s.mesh.point(v)).norm());
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(moved, 5.0) << "the handle did move (mm)";
}

TEST(Deformation, TheMembraneSolutionKeepsBetweenItsConstraints) {
  // Harmonic displacement: a handle moved 10 along z moves every free vertex between 0 and 10 along
  // z, and not at all sideways (the maximum principle of the Laplace equation).
  const Survey s = survey("cylinder");
  const std::vector<Vec3> out = Deformer(s.mesh, s.fixed, s.handle, {DeformationEnergy::Membrane})
                                    .deform(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 10)));
  for (auto v : s.mesh.vertices()) {
    const Vec3 d = out[v.idx()] - s.mesh.point(v);
    EXPECT_GE(d[2], -1e-9);
    EXPECT_LE(d[2], 10 + 1e-9);
    EXPECT_NEAR(d[0], 0, 1e-12);
    EXPECT_NEAR(d[1], 0, 1e-12);
  }
}

TEST(Deformation, SoftConstraintsApproachTheHardOnes) {
  const Survey s = survey("cylinder");
  auto handle_error = [&](double weight) {
    DeformationOptions o{DeformationEnergy::Bending};
    o.soft_weight = weight;
    const std::vector<Vec3> out = Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform);
    double worst = 0;
    for (int v : s.handle) {
      const Vec3 p = s.mesh.point(Mesh::VertexHandle(v));
      const glm::dvec3 q(s.transform * glm::dvec4(p[0], p[1], p[2], 1.0));
      worst = std::max(worst, (out[v] - Vec3(q.x, q.y, q.z)).norm());
    }
    return worst;
  };
  const double loose = handle_error(1.0), firm = handle_error(1e4);
  EXPECT_GT(loose, 10 * firm);
  EXPECT_LT(firm, 0.1);
}

// Mean relative change of the edge lengths.
double edge_strain(const Mesh& rest, const std::vector<Vec3>& moved) {
  double sum = 0;
  for (auto e : rest.edges()) {
    const auto h = rest.halfedge_handle(e, 0);
    const int a = rest.from_vertex_handle(h).idx(), b = rest.to_vertex_handle(h).idx();
    const double l0 = (rest.point(Mesh::VertexHandle(a)) - rest.point(Mesh::VertexHandle(b))).norm();
    sum += std::abs((moved[a] - moved[b]).norm() - l0) / l0;
  }
  return sum / double(rest.n_edges());
}

TEST(Deformation, DetailConstraintsKeepTheTwistedBarsShape) {
  // The survey's 135-degree twist: the linear solution shrinks the bar's middle (its details keep
  // their rest orientation); rotating them with the surface keeps edge lengths and volume far better.
  const Survey s = survey("bar");
  const std::vector<Vec3> linear = Deformer(s.mesh, s.fixed, s.handle, {DeformationEnergy::Bending}).deform(s.transform);
  DeformationOptions o{DeformationEnergy::Bending};
  o.detail = true;
  o.steps = 3;
  DeformationReport report;
  const std::vector<Vec3> detail = Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform, &report);
  EXPECT_GT(report.iterations, 3);
  const double linear_strain = edge_strain(s.mesh, linear), detail_strain = edge_strain(s.mesh, detail);
  EXPECT_LT(detail_strain, 0.7 * linear_strain) << linear_strain << " vs " << detail_strain;  // measured 0.63
  auto volume = [&](const std::vector<Vec3>& p) {
    Mesh m = s.mesh;
    for (auto v : m.vertices()) m.set_point(v, p[v.idx()]);
    return mesh_stats(m).volume;
  };
  const double v0 = mesh_stats(s.mesh).volume;
  EXPECT_LT(std::abs(volume(detail) - v0), 0.5 * std::abs(volume(linear) - v0));
  for (int v : s.fixed) EXPECT_EQ(detail[v], s.mesh.point(Mesh::VertexHandle(v))) << "hard constraints still exact";
  // The quality module agrees: less ARAP energy, strain and bending of the dihedral angles.
  const DeformationQuality ql = deformation_quality(s.mesh, linear), qd = deformation_quality(s.mesh, detail);
  EXPECT_NEAR(ql.mean_strain, linear_strain, 1e-12);
  EXPECT_LT(qd.arap_energy, ql.arap_energy);
  EXPECT_LT(qd.mean_dihedral_change, ql.mean_dihedral_change);
}

TEST(DeformationQuality, NothingForTheRestShapeOrARigidMotion) {
  const Survey s = survey("bar");
  std::vector<Vec3> same, turned;
  const glm::dmat4 motion = glm::translate(glm::dmat4(1.0), glm::dvec3(5, 0, -2)) *
                            glm::rotate(glm::dmat4(1.0), glm::radians(70.0), glm::dvec3(0, 1, 0));
  for (auto v : s.mesh.vertices()) {
    const Vec3 p = s.mesh.point(v);
    same.push_back(p);
    const glm::dvec3 q(motion * glm::dvec4(p[0], p[1], p[2], 1.0));
    turned.push_back(Vec3(q.x, q.y, q.z));
  }
  for (const auto* moved : {&same, &turned}) {
    const DeformationQuality q = deformation_quality(s.mesh, *moved);
    EXPECT_LT(q.arap_energy, 1e-9);
    EXPECT_LT(q.max_strain, 1e-12);
    EXPECT_LT(q.mean_dihedral_change, 1e-6);
    EXPECT_LT(q.detail_residual, 1e-9) << "a rigid motion turns the details, and only that";
    EXPECT_NEAR(q.total_curvature, q.rest_total_curvature, 1e-9 * std::abs(q.rest_total_curvature));
    EXPECT_NEAR(q.volume_ratio, 1.0, 1e-12);
    EXPECT_NEAR(q.area_ratio, 1.0, 1e-12);
    EXPECT_LT(q.mean_angle_change, 1e-9);
    EXPECT_EQ(q.flipped_faces, 0);
  }
}

TEST(DeformationQuality, VolumeAreaAndFlippedFacesOfAClosedMesh) {
  // CGAL's sphere twice as large: 8 times the volume, 4 times the area, the same angles; mirrored
  // through its equator's plane, the faces whose normals point up or down turn over.
  const Mesh sphere = read_mesh(test::cgal("sphere.off"));
  std::vector<Vec3> bigger, mirrored;
  for (auto v : sphere.vertices()) {
    const Vec3 p = sphere.point(v);
    bigger.push_back(p * 2.0), mirrored.push_back(Vec3(p[0], p[1], -p[2]));
  }
  const DeformationQuality q = deformation_quality(sphere, bigger);
  EXPECT_NEAR(q.volume_ratio, 8.0, 1e-9);
  EXPECT_NEAR(q.area_ratio, 4.0, 1e-9);
  EXPECT_LT(q.mean_angle_change, 1e-9);
  EXPECT_EQ(q.flipped_faces, 0);
  const DeformationQuality m = deformation_quality(sphere, mirrored);
  EXPECT_NEAR(m.volume_ratio, -1.0, 1e-9) << "inside out";
  EXPECT_GT(m.flipped_faces, int(sphere.n_faces()) / 2);
}

TEST(DeformationQuality, TheTotalCurvatureOfASphereIsEightPi) {
  // k1 = k2 = 1 / r everywhere: ∫ (k1² + k2²) dA = 2 / r² · 4 π r² = 8 π, whatever the radius.
  Mesh sphere = read_mesh(test::cgal("sphere.off"));
  std::vector<Vec3> bigger;
  for (auto v : sphere.vertices()) bigger.push_back(sphere.point(v) * 3.0);
  const DeformationQuality q = deformation_quality(sphere, bigger);
  EXPECT_NEAR(q.rest_total_curvature, 8 * M_PI, 0.05 * 8 * M_PI);
  EXPECT_NEAR(q.total_curvature, q.rest_total_curvature, 1e-9 * q.rest_total_curvature) << "scale-invariant";
  EXPECT_LT(q.detail_residual, 1e-9) << "a uniform scale is a similarity: the details are kept";
  EXPECT_NEAR(q.max_strain, 2.0, 1e-9);
}

TEST(DeformationQuality, ConstraintResidualsMeasureHowFarTheRegionsAreFromTheirTargets) {
  const Survey s = survey("bar");
  DeformationOptions o{DeformationEnergy::Bending};
  const std::vector<Vec3> moved = Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform);
  const DeformationTargets right{s.fixed, s.handle, glm::dmat4(1.0), s.transform};
  const DeformationQuality q = deformation_quality(s.mesh, moved, &right);
  EXPECT_EQ(q.fixed_residual, 0);
  EXPECT_LT(q.handle_residual, 1e-9);
  const DeformationTargets shifted{s.fixed, s.handle, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 0.25)), glm::dmat4(1.0)};
  const DeformationQuality off = deformation_quality(s.mesh, moved, &shifted);
  EXPECT_NEAR(off.fixed_residual, 0.25, 1e-12);
  EXPECT_GT(off.handle_residual, 0.1) << "the handle is not at rest";
}

TEST(Deformation, LiveUpdatesConvergeToTheOneShotResult) {
  // A drag: CGAL's elephant, its lowest tenth fixed, its highest tenth lifted by a fifth of its height
  // over 60 frames, two alternations a frame, then held there for 30 frames (half a second at 60 Hz):
  // the shape is where deform() puts it in one go, within a thousandth of its size (measured 4e-6; 1 %
  // when it stopped; without the alternation's history kept while the handle holds still, 0.26 %
  // after the 30 frames). (The survey's 120-degree cylinder bend does not converge in one go in 200
  // alternations with the default model.)
  const Mesh mesh = read_mesh(test::cgal("elephant.off"));
  const Bounds b = mesh_bounds(mesh);
  const double height = b.max[1] - b.min[1];
  std::vector<int> fixed, handle;
  for (auto v : mesh.vertices()) {
    if (mesh.point(v)[1] < b.min[1] + 0.1 * height) fixed.push_back(v.idx());
    if (mesh.point(v)[1] > b.max[1] - 0.1 * height) handle.push_back(v.idx());
  }
  const glm::dmat4 lift = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.2 * height, 0));
  DeformationOptions o{DeformationEnergy::Total};
  o.detail = true;
  o.tolerance = 1e-6;
  o.max_iterations = 200;
  const Deformer d(mesh, fixed, handle, o);
  DeformationReport once_report;
  const std::vector<Vec3> once = d.deform(lift, &once_report);
  EXPECT_LT(once_report.last_change, 1e-6) << "the one shot converged: " << once_report.iterations << " alternations";
  DeformationDrag drag;
  std::vector<Vec3> live;
  const MotionPath path = d.matrix_path(lift, handle);
  for (int frame = 1; frame <= 60; ++frame) live = d.update(path(frame / 60.0), drag, kLiveAlternations);
  for (int frame = 0; frame < 30; ++frame) live = d.update(lift, drag, kLiveAlternations);
  const double size = glm::length(to_glm(b.size()));
  double worst = 0;
  for (std::size_t v = 0; v < once.size(); ++v) worst = std::max(worst, (live[v] - once[v]).norm());
  EXPECT_LT(worst, 1e-3 * size);
  for (int v : handle) {
    const Vec3 p = mesh.point(Mesh::VertexHandle(v));
    const glm::dvec3 q(lift * glm::dvec4(p[0], p[1], p[2], 1.0));
    EXPECT_LT((live[v] - Vec3(q.x, q.y, q.z)).norm(), 1e-9) << "hard constraints hold at every frame";
  }
}

TEST(Deformation, TheShapeDoesNotDependOnTheMeshsUnits) {
  // The survey's cylinder and the same in units a hundred times smaller (x100), the handle's motion
  // scaled alike: every energy and soft constraints give the same shape, scaled (the combined energy's
  // and the soft constraints' weights were per unit before: x100 gave another shape).
  const Survey s = survey("cylinder");
  Mesh big = s.mesh;
  for (auto v : big.vertices()) big.set_point(v, big.point(v) * 100.0);
  const glm::dmat4 scale = glm::scale(glm::dmat4(1.0), glm::dvec3(100.0));
  const glm::dmat4 big_transform = scale * s.transform * glm::inverse(scale);
  const double size = glm::length(to_glm(mesh_bounds(s.mesh).size()));
  for (DeformationEnergy e : {DeformationEnergy::Total, DeformationEnergy::Combined, DeformationEnergy::Bending})
    for (double soft : {0.0, 10.0}) {
      DeformationOptions o{e};
      o.detail = true;
      o.soft_weight = soft;
      o.tolerance = 1e-9;
      o.max_iterations = 20;  // the same alternations on both: converging is not the point here
      const std::vector<Vec3> small_out = Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform);
      const std::vector<Vec3> big_out = Deformer(big, s.fixed, s.handle, o).deform(big_transform);
      double worst = 0;
      for (std::size_t v = 0; v < small_out.size(); ++v) worst = std::max(worst, (big_out[v] / 100.0 - small_out[v]).norm());
      EXPECT_LT(worst, 1e-8 * size) << to_string(e) << (soft > 0 ? " soft" : " hard");
    }
}

TEST(Deformation, IterativeSolvesAgreeWithTheDirectSolution) {
  // Conjugate gradients (BiCGSTAB for the thesis's total) run to a relative residual of 1e-10: at the
  // thesis's 1e-4 a fourth-order system's conditioning left the bending solution 1.5e-2 of the size
  // off (the camel: half its size). Now within 1e-6 of the size, on the survey's bar and cylinder.
  for (const char* name : {"bar", "cylinder"}) {
    const Survey s = survey(name);
    const double size = glm::length(to_glm(mesh_bounds(s.mesh).size()));
    for (DeformationEnergy e : {DeformationEnergy::Membrane, DeformationEnergy::Bending, DeformationEnergy::Total}) {
      DeformationOptions o{e};
      const std::vector<Vec3> direct = Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform);
      o.solver = DeformationSolver::ConjugateGradient;
      DeformationReport r;
      const std::vector<Vec3> cg = Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform, &r);
      EXPECT_GT(r.cg_iterations, 0) << name << " " << to_string(e);
      EXPECT_LE(r.cg_residual, 1e-10) << name << " " << to_string(e);
      double worst = 0;
      for (std::size_t v = 0; v < cg.size(); ++v) worst = std::max(worst, (cg[v] - direct[v]).norm());
      EXPECT_LT(worst, 1e-6 * size) << name << " " << to_string(e);
    }
  }
}

TEST(Deformation, TheTotalCurvatureEnergyIsTheBendingOneWhereTheSurfaceIsFlat) {
  // G = H² − K vanishes on a flat sheet: E_T's matrix is the bending one there.
  Mesh grid;
  const int n = 10;
  std::vector<Mesh::VertexHandle> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(grid.add_vertex(Vec3(i, j, 0.0)));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      grid.add_face(v[j * (n + 1) + i], v[j * (n + 1) + i + 1], v[(j + 1) * (n + 1) + i + 1], v[(j + 1) * (n + 1) + i]);
  std::vector<int> fixed, handle;
  for (int j = 0; j <= n; ++j) fixed.push_back(j * (n + 1)), handle.push_back(j * (n + 1) + n);
  const glm::dmat4 lift = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 3));
  const auto total = Deformer(grid, fixed, handle, {DeformationEnergy::Total}).deform(lift);
  const auto bending = Deformer(grid, fixed, handle, {DeformationEnergy::Bending}).deform(lift);
  double worst = 0, lifted = 0;
  for (std::size_t k = 0; k < total.size(); ++k) worst = std::max(worst, (total[k] - bending[k]).norm()), lifted = std::max(lifted, total[k][2]);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(lifted, 3.0, 1e-9);
}

// How evenly a bend of the survey cylinder (axis z, 0 to 12) is spread over its free region: the free
// vertices in 16 slices by rest z, the deformed slices' centroids, the angles the polyline turns by at
// each inner centroid; their mean (the bend) and coefficient of variation (0: a circular arc).
struct Bend {
  double mean_turn = 0, variation = 0;
};
Bend bend_of(const Survey& s, const std::vector<Vec3>& out) {
  std::vector<bool> constrained(s.mesh.n_vertices(), false);
  for (int v : s.fixed) constrained[std::size_t(v)] = true;
  for (int v : s.handle) constrained[std::size_t(v)] = true;
  double lo = 1e300, hi = -1e300;
  for (auto v : s.mesh.vertices())
    if (!constrained[std::size_t(v.idx())]) lo = std::min(lo, s.mesh.point(v)[2]), hi = std::max(hi, s.mesh.point(v)[2]);
  constexpr int kSlices = 16;
  std::vector<Vec3> sum(kSlices, Vec3(0, 0, 0));
  std::vector<int> count(kSlices, 0);
  for (auto v : s.mesh.vertices()) {
    if (constrained[std::size_t(v.idx())]) continue;
    const int k = std::min(kSlices - 1, int((s.mesh.point(v)[2] - lo) / (hi - lo) * kSlices));
    sum[std::size_t(k)] += out[std::size_t(v.idx())];
    ++count[std::size_t(k)];
  }
  std::vector<double> turns;
  for (int k = 1; k + 1 < kSlices; ++k) {
    const Vec3 a = sum[k - 1] / count[k - 1], b = sum[k] / count[k], c = sum[k + 1] / count[k + 1];
    const Vec3 u = (b - a).normalized(), w = (c - b).normalized();
    turns.push_back(std::acos(std::clamp(OpenMesh::dot(u, w), -1.0, 1.0)));
  }
  Bend b;
  for (double t : turns) b.mean_turn += t / double(turns.size());
  double var = 0;
  for (double t : turns) var += (t - b.mean_turn) * (t - b.mean_turn) / double(turns.size());
  b.variation = b.mean_turn > 0 ? std::sqrt(var) / b.mean_turn : 0;
  return b;
}

TEST(Deformation, TheTotalCurvatureEnergyWithDetailsBendsTheCylinderEvenly) {
  // The survey's 120-degree bend (figure 4.4): with the thesis's detail model (rotations and scales)
  // the free region becomes close to a circular arc; the linear membrane solution hardly bends it at
  // all (it interpolates the positions and leaves the turn to the ends). The default model resists
  // stretching and bends the tube less evenly (variation 1.4: like CGAL's ARAP, 1.2 here, it turns
  // most near the ends).
  const Survey s = survey("cylinder");
  auto run = [&](DeformationEnergy e, bool detail) {
    DeformationOptions o{e};
    o.detail = detail;
    o.similarity = true;
    const Bend b = bend_of(s, Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform));
    std::cout << to_string(e) << (detail ? " + detail" : " linear") << ": mean turn " << b.mean_turn << " rad, variation "
              << b.variation << "\n";
    return b;
  };
  const Bend total = run(DeformationEnergy::Total, true), membrane = run(DeformationEnergy::Membrane, false);
  run(DeformationEnergy::Bending, true), run(DeformationEnergy::Bending, false), run(DeformationEnergy::Total, false);
  run(DeformationEnergy::TotalThesis, true), run(DeformationEnergy::Membrane, true);
  EXPECT_LT(total.variation, 0.3);
  EXPECT_GT(total.mean_turn, 0.05) << "the bend goes through the free region";
  EXPECT_LT(membrane.mean_turn, 0.2 * total.mean_turn) << "the membrane's free region stays nearly straight";
}

TEST(Deformation, TheTotalCurvatureEnergyWithDetailsBendsTheCylinder) {
  // The survey's 120-degree bend: E_T adds 2 G times the membrane term where the surface curves
  // unevenly (G = H² − K = 1/4 on a unit cylinder), so it differs from the bending energy; constraints
  // stay exact and the detail alternation converges. The thesis's detail model (rotations and scales):
  // the default's, which resists stretching too, is 1.4e-3 of the size from converged after 50
  // alternations of this bend in one go.
  const Survey s = survey("cylinder");
  DeformationOptions o;  // the defaults: total curvature, detail constraints off here, then on
  ASSERT_EQ(o.energy, DeformationEnergy::Total);
  o.detail = true;
  o.similarity = true;
  DeformationReport report;
  const std::vector<Vec3> total = Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform, &report);
  o.energy = DeformationEnergy::Bending;
  const std::vector<Vec3> bending = Deformer(s.mesh, s.fixed, s.handle, o).deform(s.transform);
  EXPECT_LT(report.last_change, 1e-4) << "converged in " << report.iterations;
  double apart = 0;
  for (std::size_t k = 0; k < total.size(); ++k) apart = std::max(apart, (total[k] - bending[k]).norm());
  EXPECT_GT(apart, 0.05);
  for (int v : s.fixed) EXPECT_EQ(total[v], s.mesh.point(Mesh::VertexHandle(v)));
  for (int v : s.handle) {
    const Vec3 p = s.mesh.point(Mesh::VertexHandle(v));
    const glm::dvec3 q(s.transform * glm::dvec4(p[0], p[1], p[2], 1.0));
    EXPECT_LT((total[v] - Vec3(q.x, q.y, q.z)).norm(), 1e-9);
  }
}

TEST(Deformation, ARigidMotionOfBothRegionsMovesTheWholeMeshRigidlyWithDetailConstraints) {
  // Turned 40 degrees and shifted, F and H alike: the details turn with the surface, so with the
  // bending and the (symmetrised) total energy the free region follows as a rigid body (the linear
  // solution shears it). The total-curvature energy as table 4.1 linearises it is not invariant under
  // rigid motions (its G term acts on the displacement itself): it stays 0.26 off rigid on this
  // 12-long cylinder, still far closer than its linear solution — why it is not the default.
  const Survey s = survey("cylinder");
  const glm::dmat4 motion = glm::translate(glm::dmat4(1.0), glm::dvec3(2, -1, 3)) *
                            glm::rotate(glm::dmat4(1.0), glm::radians(40.0), glm::normalize(glm::dvec3(1, 2, 0.5)));
  auto off_rigid = [&](const std::vector<Vec3>& out) {
    double worst = 0;
    for (auto v : s.mesh.vertices()) {
      const Vec3 p = s.mesh.point(v);
      const glm::dvec3 q(motion * glm::dvec4(p[0], p[1], p[2], 1.0));
      worst = std::max(worst, (out[v.idx()] - Vec3(q.x, q.y, q.z)).norm());
    }
    return worst;
  };
  for (DeformationEnergy e : {DeformationEnergy::Bending, DeformationEnergy::Total, DeformationEnergy::TotalThesis}) {
    DeformationOptions o{e};
    const double linear = off_rigid(Deformer(s.mesh, s.fixed, s.handle, o).deform(motion, nullptr, motion));
    o.detail = true;
    o.tolerance = 1e-7;
    o.max_iterations = 200;
    DeformationReport report;
    const double detail = off_rigid(Deformer(s.mesh, s.fixed, s.handle, o).deform(motion, &report, motion));
    EXPECT_GT(linear, 0.05) << to_string(e) << ": the linear solution is not rigid";
    if (e != DeformationEnergy::TotalThesis) {
      EXPECT_LT(detail, 1e-3) << to_string(e) << " after " << report.iterations << " iterations";
    } else {
      EXPECT_LT(detail, 0.5 * linear) << "total-thesis: " << detail << " vs linear " << linear;
      EXPECT_GT(detail, 0.05) << "the thesis's linearisation turned rigid-invariant: revisit docs/architecture.md";
    }
  }
}

TEST(Deformation, BadRegionsAreRefused) {
  const Survey s = survey("cylinder");
  EXPECT_THROW(Deformer(s.mesh, {}, s.handle, {}), DeformationError);
  EXPECT_THROW(Deformer(s.mesh, s.fixed, {int(s.mesh.n_vertices())}, {}), DeformationError);
  EXPECT_THROW(Deformer(s.mesh, s.fixed, {s.fixed[0]}, {}), DeformationError);
}

}  // namespace
}  // namespace airclay
