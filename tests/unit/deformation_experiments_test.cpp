// The thesis's deformation experiments (section 4.3, figures 4.5-4.10) on real meshes, with the default
// model (total-curvature energy, detail-preserving constraints, hard positional constraints; the
// bumpy plane and the torus with the thesis's own detail model, rotations and scales): the 300°
// bar twist in 5 steps and the 180° cylinder bend in 3, the survey's bumpy plane bent at both sides, a
// quad torus twisted, a flag waved, CGAL's hand and dino. Each checks what the figure shows: the
// constraints hold, the surface does not pass through itself, details survive better than with linear
// constraints. scripts/deformation-gallery renders the same runs for docs/deformation.md.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <Eigen/SVD>

#include <cmath>

#include "core/deformation_files.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/deformation.hpp"
#include "modelling/deformation_quality.hpp"
#include "modelling/self_intersection.hpp"
#include "modelling/subdivision.hpp"
#include "modelling/vertex_selection.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

struct Experiment {
  Mesh mesh;
  std::vector<int> fixed, handle;
  glm::dmat4 handle_transform{1.0}, fixed_transform{1.0};
  MotionPath handle_path;  // when set: H's way to handle_transform (turns beyond 180 degrees)
};

struct Outcome {
  DeformationQuality quality;
  std::vector<Vec3> moved;
  DeformationReport report;
  bool crosses_itself = false;
};

Outcome run(const Experiment& x, bool detail, int steps = 1, DeformationEnergy energy = DeformationEnergy::Total,
            bool similarity = false) {
  DeformationOptions o{energy};
  o.detail = detail;
  o.similarity = similarity;
  o.steps = steps;
  Outcome out;
  const Deformer d(x.mesh, x.fixed, x.handle, o);
  out.moved = x.handle_path ? d.deform_along(x.handle_path, [&](double f) { return partial_motion(x.fixed_transform, f); }, &out.report)
                            : d.deform(x.handle_transform, &out.report, x.fixed_transform);
  const DeformationTargets targets{x.fixed, x.handle, x.fixed_transform, x.handle_transform};
  out.quality = deformation_quality(x.mesh, out.moved, &targets);
  Mesh result = x.mesh;
  for (auto v : result.vertices()) result.set_point(v, out.moved[std::size_t(v.idx())]);
  const auto crossing = find_self_intersection(result);
  out.crosses_itself = crossing.has_value();
  if (crossing) std::cout << "faces " << crossing->first << " and " << crossing->second << " cross\n";
  return out;
}

double size_of(const Mesh& m) { return glm::length(to_glm(mesh_bounds(m).size())); }

void expect_constraints_hold(const Experiment& x, const Outcome& o) {
  EXPECT_LT(o.quality.fixed_residual, 1e-9 * size_of(x.mesh));
  EXPECT_LT(o.quality.handle_residual, 1e-9 * size_of(x.mesh));
}

std::vector<int> where(const Mesh& m, auto&& keep) {
  std::vector<int> out;
  for (auto v : m.vertices())
    if (keep(m.point(v))) out.push_back(v.idx());
  return out;
}

// The survey's bar and cylinder with their regions, the handle's .def motion taken to `degrees` about
// the same axis and through the same fixed point (the rotation's centre, solved from (I - R) c = t).
Experiment survey_turned(const std::string& name, double degrees) {
  const auto dir = test::shared("deformation-survey");
  Experiment x{read_mesh(dir / (name + ".off"))};
  const std::vector<int> labels = read_vertex_labels(dir / (name + ".sel"));
  for (std::size_t v = 0; v < labels.size(); ++v)
    if (labels[v] != 1) (labels[v] == 0 ? x.fixed : x.handle).push_back(int(v));
  const glm::dmat4 def = read_handle_transform(dir / (name + ".def"));
  const glm::dquat q = glm::quat_cast(glm::dmat3(def));
  const glm::dvec3 axis = glm::normalize(glm::axis(q));
  Eigen::Matrix3d i_minus_r;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) i_minus_r(r, c) = (r == c ? 1.0 : 0.0) - def[c][r];
  const Eigen::Vector3d centre =
      i_minus_r.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV).solve(Eigen::Vector3d(def[3][0], def[3][1], def[3][2]));
  const glm::dvec3 c(centre[0], centre[1], centre[2]);
  x.handle_path = [=](double f) {
    return glm::translate(glm::dmat4(1.0), c) * glm::rotate(glm::dmat4(1.0), glm::radians(f * degrees), axis) *
           glm::translate(glm::dmat4(1.0), -c);
  };
  x.handle_transform = x.handle_path(1.0);
  return x;
}

// How far the bar (axis z through the origin) turned at height z: the mean angle its vertices there
// moved by about the axis, in degrees, unwrapped from the turn below it.
double twist_at(const Experiment& x, const std::vector<Vec3>& moved, double z) {
  double sum = 0;
  int n = 0;
  for (auto v : x.mesh.vertices()) {
    const Vec3 p = x.mesh.point(v), q = moved[std::size_t(v.idx())];
    if (std::abs(p[2] - z) > 1.0 || std::hypot(p[0], p[1]) < 1) continue;
    double a = std::atan2(q[1], q[0]) - std::atan2(p[1], p[0]);
    while (a < -M_PI) a += 2 * M_PI;
    while (a > M_PI) a -= 2 * M_PI;
    sum += a, ++n;
  }
  return glm::degrees(sum / n);
}

TEST(DeformationExperiments, Figure4_5TheBarTwisted300DegreesInFiveSteps) {
  // 300 degrees about the bar's axis (F at z 25-30, H at z 96-100) in five steps of 60, given as a path
  // (a matrix would mean -60): the twist winds evenly through the free region, a quarter, half and three
  // quarters up turned about 75, 150 and 225 degrees (read modulo 360). In one step it is the -60.
  const Experiment x = survey_turned("bar", 300);
  const Outcome stepped = run(x, true, 5), once = run(x, true, 1);
  expect_constraints_hold(x, stepped);
  EXPECT_FALSE(stepped.crosses_itself) << "the bar twists without passing through itself";
  const double quarter = twist_at(x, stepped.moved, 46), middle = twist_at(x, stepped.moved, 63),
               three_quarters = twist_at(x, stepped.moved, 80) + 360;
  std::cout << "bar 300°: turned " << quarter << "°, " << middle << "°, " << three_quarters << "° a quarter, half, three "
            << "quarters up; max strain " << stepped.quality.max_strain << ", " << stepped.report.iterations << " solves\n";
  EXPECT_NEAR(quarter, 75, 20);
  EXPECT_NEAR(middle, 150, 20);
  EXPECT_NEAR(three_quarters, 225, 20);
  EXPECT_LT(stepped.quality.max_strain, 0.5);
  EXPECT_LT(twist_at(x, once.moved, 63), 0) << "one step takes the short way round";
}

TEST(DeformationExperiments, Figure4_5TheCylinderBent180DegreesInThreeSteps) {
  // The survey cylinder (axis z) with its regions, H taken round a half circle whose length is the free
  // region's: it comes back beside F, parallel, at twice the bend radius L / pi (about the .def's own
  // centre, 180 degrees would put H on top of F).
  Experiment x = survey_turned("cylinder", 0);
  x.handle_path = nullptr;  // a half turn about a centre of its own, below
  double f_end = -1e300, h_start = 1e300;
  for (int v : x.fixed) f_end = std::max(f_end, x.mesh.point(Mesh::VertexHandle(v))[2]);
  for (int v : x.handle) h_start = std::min(h_start, x.mesh.point(Mesh::VertexHandle(v))[2]);
  const double length = h_start - f_end, radius = length / M_PI;
  const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), M_PI, glm::dvec3(0, 1, 0));
  const glm::dvec3 arc_end(2 * radius, 0, f_end);  // where H's first ring goes
  x.handle_transform = glm::translate(glm::dmat4(1.0), arc_end) * turn * glm::translate(glm::dmat4(1.0), -glm::dvec3(0, 0, h_start));
  const Outcome stepped = run(x, true, 3), linear = run(x, false);
  expect_constraints_hold(x, stepped);
  EXPECT_FALSE(stepped.crosses_itself);
  EXPECT_LT(stepped.quality.detail_residual, linear.quality.detail_residual);
  EXPECT_LT(stepped.quality.mean_dihedral_change, linear.quality.mean_dihedral_change);
  std::cout << "cylinder 180°: detail residual " << stepped.quality.detail_residual << " (linear "
            << linear.quality.detail_residual << "), max strain " << stepped.quality.max_strain << " (linear "
            << linear.quality.max_strain << ", crosses itself " << linear.crosses_itself << ")\n";
}

TEST(DeformationExperiments, Figure4_6TheBumpyPlaneBentAtBothSides) {
  // The survey's 100 x 100 plane with its bump of height 10 in the middle: both 15-wide side strips
  // turned up 40 degrees about their inner edges, F and H alike; the middle bends and carries the bump.
  // The figure is the thesis's detail model's (rotations and scales): turned in place, the strips
  // stretch the sheet between them, and the default model, which resists stretching, takes the length
  // from the bump (7.7 high, converged).
  Experiment x{read_mesh(test::shared("deformation-survey/plane.off"))};
  x.fixed = where(x.mesh, [](const Vec3& p) { return p[0] < 15; });
  x.handle = where(x.mesh, [](const Vec3& p) { return p[0] > 85; });
  x.fixed_transform = glm::translate(glm::dmat4(1.0), glm::dvec3(15, 0, 0)) *
                      glm::rotate(glm::dmat4(1.0), glm::radians(40.0), glm::dvec3(0, 1, 0)) *
                      glm::translate(glm::dmat4(1.0), glm::dvec3(-15, 0, 0));
  x.handle_transform = glm::translate(glm::dmat4(1.0), glm::dvec3(85, 0, 0)) *
                       glm::rotate(glm::dmat4(1.0), glm::radians(-40.0), glm::dvec3(0, 1, 0)) *
                       glm::translate(glm::dmat4(1.0), glm::dvec3(-85, 0, 0));
  const Outcome detail = run(x, true, 1, DeformationEnergy::Total, true), linear = run(x, false);
  expect_constraints_hold(x, detail);
  EXPECT_FALSE(detail.crosses_itself);
  EXPECT_LT(detail.quality.detail_residual, linear.quality.detail_residual) << "the bump keeps its shape";
  // The bump stands up from the bent sheet: the same deformation of the sheet without its bump gives
  // the base; the bump's top stands 10 above it, along the base's normal there (figure 4.6: with
  // linear constraints bumps shear and shrink, with detail constraints they follow the surface).
  Experiment flat = x;
  for (auto v : flat.mesh.vertices()) flat.mesh.set_point(v, Vec3(x.mesh.point(v)[0], x.mesh.point(v)[1], 0));
  flat.mesh.update_normals();
  const int top = where(x.mesh, [](const Vec3& q) { return std::abs(q[0] - 50) < 1e-9 && std::abs(q[1] - 50) < 1e-9; })[0];
  for (bool with_detail : {true, false}) {
    const Outcome bumpy = with_detail ? detail : linear, base = run(flat, with_detail, 1, DeformationEnergy::Total, with_detail);
    const Vec3 rise = bumpy.moved[std::size_t(top)] - base.moved[std::size_t(top)];
    std::cout << "plane " << (with_detail ? "detail" : "linear") << ": bump " << rise.norm() << " high (rest 10), detail residual "
              << bumpy.quality.detail_residual << "\n";
    if (with_detail) {
      EXPECT_NEAR(rise.norm(), 10.0, 1.5);
    }
  }
}

TEST(DeformationExperiments, AQuadTorusTwisted) {
  // CGAL's 25-quad torus subdivided twice (400 quads): one sector fixed, the opposite one turned 90
  // degrees about the ring's tangent there, in 3 steps. Polygons through their virtual triangulation;
  // faces kept. (Against the rest shape in one go, this fat torus — tube radius 0.27 around a hole of
  // 0.2 — folded the inside of its tube until two faces crossed; each step set up anew on the last
  // result, it does not.) The thesis's detail model: the default's, which resists stretching, keeps
  // the details less well by the measure here (similarities fitted: 0.66, linear 0.59).
  Mesh torus = subdivide_catmull_clark(read_mesh(test::cgal("torus_quad.off")), SubdivisionOptions{2});
  const Bounds b = mesh_bounds(torus);
  const glm::dvec3 centre = 0.5 * (to_glm(b.min) + to_glm(b.max));
  // The axis through the hole: the box's thinnest side.
  const glm::dvec3 size = to_glm(b.size());
  const int up = size.x < size.y ? (size.x < size.z ? 0 : 2) : (size.y < size.z ? 1 : 2);
  const int across = (up + 1) % 3;
  Experiment x{torus};
  x.fixed = where(torus, [&](const Vec3& p) { return p[across] < centre[across] - 0.35 * size[across]; });
  x.handle = where(torus, [&](const Vec3& p) { return p[across] > centre[across] + 0.35 * size[across]; });
  glm::dvec3 handle_centre(0.0), tangent(0.0);
  for (int v : x.handle) handle_centre += to_glm(torus.point(Mesh::VertexHandle(v))) / double(x.handle.size());
  tangent[(up + 2) % 3] = 1;
  x.handle_transform = glm::translate(glm::dmat4(1.0), handle_centre) * glm::rotate(glm::dmat4(1.0), glm::radians(90.0), tangent) *
                       glm::translate(glm::dmat4(1.0), -handle_centre);
  const Outcome detail = run(x, true, 3, DeformationEnergy::Total, true), linear = run(x, false);
  expect_constraints_hold(x, detail);
  EXPECT_FALSE(detail.crosses_itself);
  EXPECT_LT(detail.quality.detail_residual, linear.quality.detail_residual);
  std::cout << "torus twist: detail residual " << detail.quality.detail_residual << " (linear " << linear.quality.detail_residual
            << "), max strain " << detail.quality.max_strain << "\n";
}

TEST(DeformationExperiments, Figure4_8AFlagWavedByMovingOneSide) {
  // CGAL's plane.off (a 29 x 29 grid on the unit square) as a flag: its pole side fixed, the free side
  // moved a third of the width out of the plane: the cloth bends smoothly between, rising from the pole
  // to the free side, nowhere beyond the free side's height.
  Experiment x{read_mesh(test::cgal("plane.off"))};
  const Bounds b = mesh_bounds(x.mesh);
  const double w = b.max[0] - b.min[0];
  x.fixed = where(x.mesh, [&](const Vec3& p) { return p[0] < b.min[0] + 1e-6 * w; });
  x.handle = where(x.mesh, [&](const Vec3& p) { return p[0] > b.max[0] - 1e-6 * w; });
  int normal_axis = 0;
  for (int k = 0; k < 3; ++k)
    if (b.max[k] - b.min[k] < b.max[normal_axis] - b.min[normal_axis]) normal_axis = k;
  glm::dvec3 out(0.0);
  out[normal_axis] = w / 3;
  x.handle_transform = glm::translate(glm::dmat4(1.0), out);
  const Outcome o = run(x, true);
  expect_constraints_hold(x, o);
  EXPECT_FALSE(o.crosses_itself);
  for (auto v : x.mesh.vertices()) {
    const double rise = o.moved[std::size_t(v.idx())][normal_axis] - x.mesh.point(v)[normal_axis];
    EXPECT_GE(rise, -1e-3 * w);
    EXPECT_LE(rise, w / 3 + 1e-3 * w);
  }
}

TEST(DeformationExperiments, Figures4_9And4_10CgalsHandAndDino) {
  // The hand (a fist): its upper half fixed, the thumb's tip (around the lowest vertex) pulled down and
  // out. The dino: body and tail fixed, the head (top 10 % in y) nodded 30 degrees about the x axis.
  Experiment hand{read_mesh(test::cgal("hand.off"))};
  hand.fixed = where(hand.mesh, [](const Vec3& p) { return p[1] > 0; });
  Vec3 lowest = hand.mesh.point(Mesh::VertexHandle(0));
  for (auto v : hand.mesh.vertices())
    if (hand.mesh.point(v)[1] < lowest[1]) lowest = hand.mesh.point(v);
  hand.handle = select_vertices(hand.mesh, glm::dmat4(1.0), SphereRegion{to_glm(lowest), 0.1});
  hand.handle_transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0.05, -0.1, 0.1));

  Experiment dino{read_mesh(test::cgal("dino.off"))};
  const Bounds b = mesh_bounds(dino.mesh);
  const double h = b.max[1] - b.min[1];
  dino.fixed = where(dino.mesh, [&](const Vec3& p) { return p[1] < b.min[1] + 0.6 * h; });
  dino.handle = where(dino.mesh, [&](const Vec3& p) { return p[1] > b.max[1] - 0.1 * h; });
  const glm::dvec3 neck(0, b.max[1] - 0.1 * h, 0);
  dino.handle_transform = glm::translate(glm::dmat4(1.0), neck) * glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(1, 0, 0)) *
                          glm::translate(glm::dmat4(1.0), -neck);
  for (const Experiment* x : {&hand, &dino}) {
    ASSERT_FALSE(x->handle.empty());
    const Outcome detail = run(*x, true), linear = run(*x, false);
    expect_constraints_hold(*x, detail);
    EXPECT_FALSE(detail.crosses_itself);
    EXPECT_LT(detail.quality.detail_residual, linear.quality.detail_residual);
    EXPECT_LT(detail.quality.max_strain, 1.0);
    std::cout << (x == &hand ? "hand" : "dino") << ": detail residual " << detail.quality.detail_residual << " (linear "
              << linear.quality.detail_residual << "), max strain " << detail.quality.max_strain << " (linear "
              << linear.quality.max_strain << ")\n";
  }
}

}  // namespace
}  // namespace airclay
