// A mesh's frame from its flat faces (modelling/face_frame.hpp), and Booleans decided in it.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <map>
#include <set>
#include <thread>

#include "core/mesh_checks.hpp"
#include "modelling/boolean.hpp"
#include "modelling/face_frame.hpp"
#include "modelling/rounding_snap.hpp"
#include "unit/test_meshes.hpp"

namespace airclay {
namespace {

const glm::dmat4 kTurn = glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, -2, 1)));

TEST(FaceFrame, ATurnedCubesFrameIsItsOwnAxes) {
  const Mesh cube = test::transformed(test::unit_cube(), kTurn);
  const std::optional<FaceFrame> frame = largest_faces_frame(cube);
  ASSERT_TRUE(frame);
  for (const Vec3& axis : frame->axis) {  // each a turned coordinate axis, up to sign
    double best = 0;
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 e(0.0);
      e[k] = 1;
      const glm::dvec3 t = glm::dmat3(kTurn) * e;
      best = std::max(best, std::abs(OpenMesh::dot(axis, Vec3(t.x, t.y, t.z))));
    }
    EXPECT_NEAR(best, 1.0, 1e-14);
  }
  EXPECT_NEAR(OpenMesh::dot(OpenMesh::cross(frame->axis[0], frame->axis[1]), frame->axis[2]), 1.0, 1e-14) << "right-handed";
  EXPECT_FALSE(largest_faces_frame(test::unit_cube())) << "an axis-aligned cube is in its frame already";
  EXPECT_FALSE(largest_faces_frame(Mesh())) << "no faces, no frame";
}

TEST(FaceFrame, WhatComesBackHasTheInputsCoordinatesToTheBit) {
  const Mesh a = test::transformed(test::unit_cube(), kTurn);
  const Mesh b = test::transformed(test::unit_cube(glm::dvec3(0.5, 1.0, 0.0)), kTurn);
  const FaceFrame frame = *largest_faces_frame(a);
  Mesh in = into_frame(a, frame);
  out_of_frame(in, frame, a, b, rounding_tolerance(a, b));
  for (auto v : a.vertices()) EXPECT_EQ(in.point(v), a.point(v));
  Mesh lone;  // a point that is no input vertex is turned back
  const Vec3 p(0.3, 0.2, 0.1);
  lone.add_vertex(frame.into(p));
  out_of_frame(lone, frame, a, b, rounding_tolerance(a, b));
  EXPECT_LT((lone.point(Mesh::VertexHandle(0)) - p).max_abs(), 1e-15);
}

// The set of a mesh's vertex positions.
std::set<std::array<double, 3>> positions(const Mesh& m) {
  std::set<std::array<double, 3>> out;
  for (auto v : m.vertices()) out.insert({m.point(v)[0], m.point(v)[1], m.point(v)[2]});
  return out;
}

TEST(FaceFrame, BoxesFlushAndTurnedTogetherGiveThePureUnionWithTheirOwnCorners) {
  // Two of BooleanVsCgal.BoxesSideBySideTurnedTogetherAreRightOrRefused's placements whose union was
  // refused in world coordinates, where the shared faces are a rounding off coplanar and no snap along
  // the world's axes finds them: a face against a face ("lie in one plane where one of them is not
  // planar") and against half a face ("faces meet at a touching contact"). Decided in A's face frame:
  // the pure union, and every corner of it is a corner of one of the inputs, to the bit.
  const auto placements = test::flush_turned_placements(60, 1.0);
  for (int pair : {27, 4}) {
    SCOPED_TRACE("pair " + std::to_string(pair));
    const auto& [offset, angle, axis] = placements[std::size_t(pair)];
    const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), angle, axis);
    const Mesh a = test::transformed(test::unit_cube(), turn), b = test::transformed(test::unit_cube(offset), turn);
    const BooleanResults r = boolean_all(a, b);
    ASSERT_TRUE(r.made(BooleanOp::Union)) << r.errors[0];
    const MeshStats u = mesh_stats(r.union_of);
    EXPECT_TRUE(u.closed && u.manifold);
    EXPECT_NEAR(u.volume, 2.0, 1e-12);
    auto inputs = positions(a);
    inputs.merge(positions(b));
    for (const auto& p : positions(r.union_of))
      EXPECT_TRUE(inputs.count(p)) << p[0] << " " << p[1] << " " << p[2] << " is no input corner";
    for (BooleanOp op : {BooleanOp::AMinusB, BooleanOp::BMinusA})
      if (r.made(op)) {
        EXPECT_NEAR(mesh_stats(r.get(op)).volume, 1.0, 1e-12) << to_string(op);
      }
  }
}

TEST(FaceFrame, ACubeTwistedOnAnothersTopAndBothTurnedGiveThePureUnion) {
  // Turned separately: B twisted about the vertical on A's top, then both turned in the air, as files
  // would bring them. Only the contact's normal has to be one of A's face frame's axes.
  for (double twist : {0.3, 0.5236, 1.1}) {
    SCOPED_TRACE("twist " + std::to_string(twist));
    const glm::dmat4 on_top = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 0.5, 1.0)) *
                              glm::rotate(glm::dmat4(1.0), twist, glm::dvec3(0, 0, 1)) *
                              glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5, -0.5, 0.0));
    const Mesh a = test::transformed(test::unit_cube(), kTurn), b = test::transformed(test::unit_cube(), kTurn * on_top);
    const BooleanResults r = boolean_all(a, b);
    ASSERT_TRUE(r.made(BooleanOp::Union)) << r.errors[0];
    const MeshStats u = mesh_stats(r.union_of);
    EXPECT_TRUE(u.closed && u.manifold);
    EXPECT_NEAR(u.volume, 2.0, 1e-12);
    EXPECT_EQ(u.faces, 5u + 5u + 4u + 4u) << "five sides each, the four corners of A's top and of B's bottom";
    ASSERT_TRUE(r.made(BooleanOp::AMinusB)) << r.errors[2];
    EXPECT_NEAR(mesh_stats(r.a_minus_b).volume, 1.0, 1e-12);
  }
}

// A second, far-off cube whose sides are n x n grids of quads, added to m: it meets nothing, but
// makes each try of a Boolean last long enough to watch.
void add_far_grid_cube(Mesh& m, int n) {
  std::map<std::array<int, 3>, Mesh::VertexHandle> at;
  auto grid_point = [&](int axis, int high, int i, int j) {
    std::array<int, 3> g{};
    g[axis] = high * n, g[(axis + 1) % 3] = i, g[(axis + 2) % 3] = j;
    auto [it, fresh] = at.emplace(g, Mesh::VertexHandle());
    if (fresh) it->second = m.add_vertex(Vec3(g[0], g[1], g[2]) / double(n) + Vec3(-1.5, 0, 0));
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int high = 0; high < 2; ++high)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::vector<Mesh::VertexHandle> quad{grid_point(axis, high, i, j), grid_point(axis, high, i + 1, j),
                                               grid_point(axis, high, i + 1, j + 1), grid_point(axis, high, i, j + 1)};
          if (!high) std::reverse(quad.begin(), quad.end());  // outward
          m.add_face(quad);
        }
  m.update_normals();
}

TEST(FaceFrame, TheRetryInTheFrameCarriesTheProgressOn) {
  // Pair 4's union is refused in world coordinates (the other results made): tried again in the face
  // frame once the first try has ended. Watched from another thread the bar never runs back (it
  // did: from 0.96 to 0). Each try takes milliseconds (the far cube): run several, each watched from
  // before it starts.
  const auto placements = test::flush_turned_placements(60, 1.0);
  const auto& [offset, angle, axis] = placements[4];
  const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), angle, axis);
  Mesh b = test::unit_cube(offset);
  add_far_grid_cube(b, 20);
  b = test::transformed(b, turn);
  const Mesh a = test::transformed(test::unit_cube(), turn);
  int ran_back = 0;
  for (int run = 0; run < 5; ++run) {
    BooleanProgress progress;
    std::atomic<bool> watching{false}, finished{false}, back{false};
    std::thread watch([&] {
      double last = 0;
      watching = true;
      while (!finished) {
        const double now = progress.fraction.load();
        if (now < last) back = true;
        last = now;
      }
    });
    while (!watching) std::this_thread::yield();
    const BooleanResults r = boolean_all(a, b, &progress);
    finished = true;
    watch.join();
    ASSERT_TRUE(r.made(BooleanOp::Union)) << r.errors[0];
    EXPECT_EQ(progress.fraction.load(), 1.0);
    ran_back += back;
  }
  EXPECT_EQ(ran_back, 0) << "of 5 runs";
}

}  // namespace
}  // namespace airclay
