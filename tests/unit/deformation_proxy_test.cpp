// The live drag's proxy on CGAL's meshes: a decimation that keeps the deformation's regions apart, the
// carrying of a coarse motion to the fine mesh, the proxy's shape against the full solve, and a drag
// that converges the full mesh in the background once the handle holds still.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <thread>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/decimation.hpp"
#include "modelling/deformation_proxy.hpp"
#include "modelling/detail_transfer.hpp"
#include "modelling/live_drag.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

// The lowest tenth of the height fixed (label 0), the highest tenth the handle (2), lifted by a fifth.
struct Lift {
  Mesh mesh;
  std::vector<int> labels, fixed, handle;
  glm::dmat4 transform{1.0};
  double size = 0;
  explicit Lift(const std::string& name) : mesh(read_mesh(test::cgal(name))) {
    const Bounds b = mesh_bounds(mesh);
    const double height = b.max[1] - b.min[1];
    size = glm::length(to_glm(b.size()));
    for (auto v : mesh.vertices()) {
      const double y = mesh.point(v)[1];
      labels.push_back(y < b.min[1] + 0.1 * height ? 0 : y > b.max[1] - 0.1 * height ? 2 : 1);
      if (labels.back() == 0) fixed.push_back(v.idx());
      if (labels.back() == 2) handle.push_back(v.idx());
    }
    transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.2 * height, 0));
  }
  std::vector<Vec3> rest() const {
    std::vector<Vec3> p;
    for (auto v : mesh.vertices()) p.push_back(mesh.point(v));
    return p;
  }
};

double largest_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

double widest_corner(const Mesh& mesh) {
  double widest = 0;
  for (auto f : mesh.faces()) {
    std::vector<Vec3> p;
    for (auto v : mesh.fv_range(f)) p.push_back(mesh.point(v));
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec3 a = p[(k + 1) % p.size()] - p[k], b = p[(k + p.size() - 1) % p.size()] - p[k];
      widest = std::max(widest, std::acos(std::clamp(OpenMesh::dot(a, b) / (a.norm() * b.norm()), -1.0, 1.0)));
    }
  }
  return widest;
}

DeformationOptions converging(double tolerance) {
  DeformationOptions o;
  o.detail = true;
  o.tolerance = tolerance;
  o.max_iterations = 300;
  return o;
}

TEST(Decimation, KeepsTheRegionsOutlinesAndNoSlivers) {
  const Lift lift("armadillo.off");
  const Decimation d = decimate(lift.mesh, lift.labels, 4000);
  const std::size_t n = lift.mesh.n_vertices(), m = d.coarse.n_vertices();
  EXPECT_LE(m, 4100u);
  EXPECT_GE(m, 4000u);
  ASSERT_EQ(d.fine_vertex.size(), m);
  ASSERT_EQ(d.representative.size(), n);
  const MeshStats stats = mesh_stats(d.coarse);
  EXPECT_TRUE(stats.closed) << "a closed mesh stays closed";
  EXPECT_EQ(stats.genus, mesh_stats(lift.mesh).genus);
  std::vector<int> coarse_of(n, -1);
  for (std::size_t c = 0; c < m; ++c) {
    coarse_of[std::size_t(d.fine_vertex[c])] = int(c);
    EXPECT_EQ(d.coarse.point(Mesh::VertexHandle(int(c))), lift.mesh.point(Mesh::VertexHandle(d.fine_vertex[c])));
  }
  for (auto v : lift.mesh.vertices()) {
    const int r = d.representative[std::size_t(v.idx())];
    ASSERT_GE(r, 0);
    EXPECT_EQ(lift.labels[std::size_t(d.fine_vertex[std::size_t(r)])], lift.labels[std::size_t(v.idx())])
        << "collapsed only into its own region";
    bool border = false;
    for (auto w : lift.mesh.vv_range(v)) border |= lift.labels[std::size_t(w.idx())] != lift.labels[std::size_t(v.idx())];
    if (border) {
      EXPECT_EQ(coarse_of[std::size_t(v.idx())], r) << "a region's outline is kept";
    }
  }
  const double widest = widest_corner(d.coarse);
  EXPECT_LT(widest, glm::radians(165.0)) << "no sliver (quadrics alone left 81 corners above 160 degrees); the input's widest: "
                                        << glm::degrees(widest_corner(lift.mesh));
}

TEST(DetailTransfer, CarriesRestToRestAndARigidMotionRigidly) {
  const Lift lift("armadillo.off");
  const Decimation d = decimate(lift.mesh, lift.labels, 3000);
  const std::vector<Vec3> rest = lift.rest();
  const DetailTransfer transfer(rest, d.coarse, d.representative);
  std::vector<Vec3> coarse;
  for (auto v : d.coarse.vertices()) coarse.push_back(d.coarse.point(v));
  EXPECT_LT(largest_distance(transfer.apply(coarse), rest), 1e-12 * lift.size);
  const glm::dmat4 motion = glm::translate(glm::dmat4(1.0), glm::dvec3(10, -20, 30)) *
                            glm::rotate(glm::dmat4(1.0), 1.1, glm::normalize(glm::dvec3(1, 2, 3)));
  auto moved = [&](const Vec3& p) {
    const glm::dvec4 q = motion * glm::dvec4(p[0], p[1], p[2], 1.0);
    return Vec3(q.x, q.y, q.z);
  };
  for (Vec3& p : coarse) p = moved(p);
  std::vector<Vec3> expected;
  for (const Vec3& p : rest) expected.push_back(moved(p));
  EXPECT_LT(largest_distance(transfer.apply(coarse), expected), 1e-9 * lift.size);
}

TEST(ProxyDeformer, ALiftIsWithinAPercentOfTheFullSolve) {
  // CGAL's refined elephant (44k vertices) through a 4 000-vertex proxy, both converged: measured
  // 0.63 % of the size at the worst vertex, 0.13 % on average (1.5 % before the regions' outlines
  // were kept).
  const Lift lift("refined_elephant.off");
  const DeformationOptions o = converging(1e-5);
  const Deformer full(lift.mesh, lift.fixed, lift.handle, o);
  const ProxyDeformer proxy(lift.mesh, lift.fixed, lift.handle, o);
  EXPECT_LE(proxy.coarse_vertex_count(), proxy_vertices(lift.mesh.n_vertices()) + 100);
  DeformationReport full_report, proxy_report;
  const std::vector<Vec3> exact = full.deform(lift.transform, &full_report);
  DeformationDrag drag;
  const std::vector<Vec3> rough = proxy.update(lift.transform, drag, 300, &proxy_report);
  EXPECT_LT(full_report.last_change, o.tolerance);
  EXPECT_LT(proxy_report.last_change, o.tolerance * kProxyTolerance) << proxy_report.iterations << " alternations";
  double sum = 0;
  for (std::size_t v = 0; v < exact.size(); ++v) sum += (exact[v] - rough[v]).norm();
  EXPECT_LT(largest_distance(exact, rough), 0.01 * lift.size);
  EXPECT_LT(sum / double(exact.size()), 0.002 * lift.size);
  const std::vector<Vec3> rest = lift.rest();
  for (int v : lift.fixed) EXPECT_EQ(rough[std::size_t(v)], rest[std::size_t(v)]);
  for (int v : lift.handle) EXPECT_LT((rough[std::size_t(v)] - exact[std::size_t(v)]).norm(), 1e-12 * lift.size);
}

TEST(ProxyDeformer, TwoHandlesEachWithItsMotion) {
  // The armadillo held at its middle (a tenth of the height), its top tenth lifted and its bottom
  // tenth lowered by a tenth of the height: the proxy follows the full solve's grouped update within a
  // percent of the size (measured 0.4 %), each handle exactly on its own target.
  Mesh mesh = read_mesh(test::cgal("armadillo.off"));
  const Bounds b = mesh_bounds(mesh);
  const double height = b.max[1] - b.min[1], size = glm::length(to_glm(b.size()));
  std::vector<int> fixed, handle, group;
  for (auto v : mesh.vertices()) {
    const double y = (mesh.point(v)[1] - b.min[1]) / height;
    if (std::abs(y - 0.5) < 0.05) fixed.push_back(v.idx());
    if (y > 0.9 || y < 0.1) handle.push_back(v.idx()), group.push_back(y > 0.9 ? 0 : 1);
  }
  const glm::dmat4 up = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.1 * height, 0));
  const std::vector<glm::dmat4> motions{up, glm::inverse(up)};
  const DeformationOptions o = converging(1e-5);
  DeformationDrag full_drag, proxy_drag;
  const std::vector<Vec3> exact = Deformer(mesh, fixed, handle, o).update(motions, group, full_drag, 300);
  const std::vector<Vec3> rough = ProxyDeformer(mesh, fixed, handle, o).update(motions, group, proxy_drag, 300);
  EXPECT_LT(largest_distance(exact, rough), 0.01 * size) << largest_distance(exact, rough) / size;
  for (std::size_t k = 0; k < handle.size(); ++k) {
    const Vec3 p = mesh.point(Mesh::VertexHandle(handle[k]));
    const glm::dvec3 target(motions[std::size_t(group[k])] * glm::dvec4(to_glm(p), 1.0));
    EXPECT_LT(glm::length(to_glm(rough[std::size_t(handle[k])]) - target), 1e-9 * size);
    EXPECT_LT(glm::length(to_glm(exact[std::size_t(handle[k])]) - target), 1e-9 * size);
  }
}

TEST(LiveDrag, HoldingStillConvergesTheFullMeshInTheBackground) {
  // A drag of 40 frames through the proxy, then the handle held (trembling): the full solve starts from the
  // proxy's shape on its own thread and its steps are shown, ending where the full solve converges.
  const Lift lift("refined_elephant.off");
  const DeformationOptions o = converging(1e-4);  // the deformation tool's tolerance
  auto full = std::make_shared<const Deformer>(lift.mesh, lift.fixed, lift.handle, o);
  LiveDrag live(std::make_shared<const ProxyDeformer>(lift.mesh, lift.fixed, lift.handle, o), full);
  const MotionPath path = full->matrix_path(lift.transform, lift.handle);
  for (int frame = 1; frame <= 40; ++frame) {
    live.frame(path(frame / 40.0));
    EXPECT_FALSE(live.showing_full()) << "the full solve waits while the handle moves";
  }
  // A hand held still trembles: the handle a few ten-thousandths of the size to and fro.
  auto trembling = [&](int frame) {
    return glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, (frame % 2 ? 2e-4 : -2e-4) * lift.size)) * lift.transform;
  };
  std::vector<Vec3> shown;
  int frames = 0;
  for (; frames < 2000 && !live.showing_full(); ++frames) {
    shown = live.frame(trembling(frames));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(live.showing_full()) << "the full solve's steps reach the screen";
  for (int k = 0; k < 400; ++k) {
    shown = live.frame(trembling(k));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  DeformationOptions tight = converging(1e-6);
  const std::vector<Vec3> exact = Deformer(lift.mesh, lift.fixed, lift.handle, tight).deform(lift.transform);
  EXPECT_LT(largest_distance(shown, exact), 0.006 * lift.size) << "two seconds of steps from the proxy's shape";
  DeformationReport report;
  const std::vector<Vec3> settled = live.converge(lift.transform, 30, &report);
  EXPECT_LT(report.last_change, o.tolerance);
  EXPECT_LT(largest_distance(settled, exact), 0.006 * lift.size);
  // A move drops the full solve's work: the proxy again.
  live.frame(path(0.5));
  EXPECT_FALSE(live.showing_full());
}

}  // namespace
}  // namespace airclay
