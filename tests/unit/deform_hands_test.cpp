// The deformation tool (F10) through the simulated hand, as a user without a sensor drives it: the
// survey cylinder's fixed and handle regions made from vertex selections (R, Enter), a fist drags the
// handle, the mesh follows live, opening the hand commits one undoable step, a second drag goes on from
// where the first left the handle.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/deformation_files.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include <glm/gtc/matrix_transform.hpp>
#include "input/simulated_hand.hpp"
#include "interaction/hand_tools.hpp"
#include "unit/replay_helpers.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

constexpr double kScale = 30;  // the unit cylinder shown 30 times its size (mm)

struct Session : test::SimulatedSession {
  Entity cylinder = kNoEntity;
  std::vector<int> fixed, handle, free;  // the survey's labels 0, 2, 1
  double scale = kScale;

  Session()
      : Session(read_mesh(test::shared("deformation-survey/cylinder.off")),
                read_vertex_labels(test::shared("deformation-survey/cylinder.sel")), kScale) {}
  // Any mesh, its vertices labelled 0 (fixed), 1 (free), 2 (handle), shown `scale` times its size.
  Session(Mesh mesh, const std::vector<int>& labels, double shown_scale) : scale(shown_scale) {
    auto asset = std::make_shared<MeshAsset>();
    asset->mesh = std::move(mesh);
    for (std::size_t v = 0; v < labels.size(); ++v) (labels[v] == 0 ? fixed : labels[v] == 2 ? handle : free).push_back(int(v));
    ObjectSpec spec{"cylinder", asset, Transform{}, {0.8f, 0.8f, 0.8f}, false};
    spec.transform.translation = glm::dvec3(0, 50, -40);
    spec.transform.scale = glm::dvec3(scale);
    cylinder = scene.registry.create();
    assign_object(scene.registry, cylinder, spec);
  }

  void press(const std::string& key) {
    hand.keys = {key};
    play(1.0 / 60);
  }
  void select(const std::vector<int>& vertices) {  // what F3 / F4 would leave
    commands.execute(std::make_unique<SetVertexSelectionCommand>(cylinder, vertices), scene);
  }
  const Mesh& mesh() const { return scene.registry.get<MeshComponent>(cylinder)->asset->mesh; }
  // A fist, held until the tool has set up the system and started the drag, then moved by `by` (mm,
  // device = scene axes at the default yaw) in half a second, then opened.
  void drag(const glm::dvec3& by) {
    hand.pose = HandPose::Fist;
    // The system is factorised on a thread while the hand waits (real time: the frames here are faster).
    for (int i = 0; i < 1000 * test::slowdown() && tools.deform().status().find("dragging") == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      play(1.0 / 60);
    }
    play(0.2);
    const glm::dvec3 from = hand.tip;
    for (int i = 1; i <= 30; ++i) {
      hand.tip = from + by * (i / 30.0);
      play(1.0 / 60);
    }
    play(0.1);
    hand.pose = HandPose::Pointing;
    play(0.3);
  }
  Vec3 world_shift(int v, const Mesh& rest) const {
    return (mesh().point(Mesh::VertexHandle(v)) - rest.point(Mesh::VertexHandle(v))) * scale;
  }
};

TEST(DeformHands, RegionsFromSelectionsFistDragsTheHandleUndoable) {
  Session s;
  const Mesh rest = s.mesh();
  s.press("f10");
  ASSERT_EQ(s.tools.tool(), Tool::Deform);
  s.press("r");  // nothing selected yet: told, nothing set
  EXPECT_FALSE(s.tools.take_notices().empty());
  EXPECT_EQ(deformation_regions(s.scene.registry, s.cylinder), nullptr);

  s.select(s.fixed);
  s.press(kFixedRegionKey);
  s.select(s.handle);
  s.press(kSelectKey);
  const DeformationRegions* regions = deformation_regions(s.scene.registry, s.cylinder);
  ASSERT_NE(regions, nullptr);
  EXPECT_EQ(regions->fixed, s.fixed);
  EXPECT_EQ(regions->handle, s.handle);
  EXPECT_EQ(selected_vertices(s.scene.registry, s.cylinder), nullptr) << "each region takes the selection";
  const std::size_t before = s.commands.size();

  s.drag({0, 40, 0});  // the handle 40 mm up
  for (auto& n : s.tools.take_notices()) ADD_FAILURE() << n;
  EXPECT_EQ(s.commands.size(), before + 1) << "one drag, one undo step";
  EXPECT_NE(s.tools.deform().status().find("deformed"), std::string::npos) << s.tools.deform().status();
  EXPECT_EQ(s.tools.deform().status().find("not converged"), std::string::npos) << "the release converges: " << s.tools.deform().status();
  EXPECT_EQ(s.commands.undo_name(), "deform");
  double worst_fixed = 0, least_handle = 1e9, most_handle = 0, moved_free = 0;
  for (int v : s.fixed) worst_fixed = std::max(worst_fixed, s.world_shift(v, rest).norm());
  for (int v : s.handle) {
    const double up = s.world_shift(v, rest)[1];
    least_handle = std::min(least_handle, up), most_handle = std::max(most_handle, up);
  }
  for (int v : s.free) moved_free = std::max(moved_free, s.world_shift(v, rest).norm());
  EXPECT_EQ(worst_fixed, 0) << "F stays exactly";
  EXPECT_NEAR(least_handle, 40, 0.5) << "H moved with the palm";
  EXPECT_NEAR(most_handle, 40, 0.5);
  EXPECT_GT(moved_free, 5) << "the free region follows";
  EXPECT_LT(moved_free, 41);

  s.drag({0, 40, 0});  // goes on from where the first drag left H
  for (int v : s.handle) EXPECT_NEAR(s.world_shift(v, rest)[1], 80, 1.0);
  EXPECT_EQ(s.commands.size(), before + 2);

  ASSERT_TRUE(s.commands.undo(s.scene));
  ASSERT_TRUE(s.commands.undo(s.scene));
  for (auto v : rest.vertices()) ASSERT_EQ(s.mesh().point(v), rest.point(v)) << "undo puts back the very mesh";
  EXPECT_TRUE(s.tools.take_notices().empty());
}

TEST(DeformHands, ALargeMeshDragsThroughItsProxyAndCommitsTheFullSolve) {
  // CGAL's armadillo (26k vertices, above kProxyAbove), shown at its size (mm): the lowest tenth of the
  // height fixed, the highest the handle, lifted 20 mm by the fist. The frames run on the proxy; the
  // release commits the full mesh's solve, which is where the full system alone takes it.
  Mesh mesh = read_mesh(test::cgal("armadillo.off"));
  const Bounds b = mesh_bounds(mesh);
  const double height = b.max[1] - b.min[1], size = glm::length(to_glm(b.size()));
  std::vector<int> labels;
  for (auto v : mesh.vertices()) {
    const double y = mesh.point(v)[1];
    labels.push_back(y < b.min[1] + 0.1 * height ? 0 : y > b.max[1] - 0.1 * height ? 2 : 1);
  }
  ASSERT_GT(mesh.n_vertices(), kProxyAbove);
  Session s(mesh, labels, 1.0);
  const Mesh rest = s.mesh();
  s.press("f10");
  s.select(s.fixed);
  s.press(kFixedRegionKey);
  s.select(s.handle);
  s.press(kSelectKey);
  s.drag({0, 20, 0});
  for (auto& n : s.tools.take_notices()) ADD_FAILURE() << n;
  EXPECT_NE(s.tools.deform().status().find("proxy"), std::string::npos) << s.tools.deform().status();
  EXPECT_EQ(s.tools.deform().status().find("not converged"), std::string::npos) << s.tools.deform().status();
  EXPECT_EQ(s.commands.undo_name(), "deform");
  DeformationOptions o;
  o.detail = true;
  const std::vector<Vec3> expected = Deformer(rest, s.fixed, s.handle, o).deform(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 20, 0)));
  double worst = 0;
  for (auto v : rest.vertices()) worst = std::max(worst, (s.mesh().point(v) - expected[std::size_t(v.idx())]).norm());
  EXPECT_LT(worst, 0.01 * size) << "the committed shape is the full solve's, to the tool's tolerance";
  for (int v : s.fixed) EXPECT_EQ(s.mesh().point(Mesh::VertexHandle(v)), rest.point(Mesh::VertexHandle(v)));
  for (int v : s.handle) EXPECT_NEAR(s.world_shift(v, rest)[1], 20, 0.2);
}

TEST(DeformHands, TwoHandlesEachDraggedOnItsOwn) {
  // The cylinder's handle split in two by x: Enter makes the first half the handle, Shift+Enter the
  // second half another; a fist near each half drags that half only, the other staying where it was.
  Session s;
  const Mesh rest = s.mesh();
  double middle = 0;
  for (int v : s.handle) middle += rest.point(Mesh::VertexHandle(v))[0] / double(s.handle.size());
  std::vector<int> left, right;
  for (int v : s.handle) (rest.point(Mesh::VertexHandle(v))[0] < middle ? left : right).push_back(v);
  ASSERT_FALSE(left.empty());
  ASSERT_FALSE(right.empty());
  s.press("f10");
  s.select(s.fixed);
  s.press(kFixedRegionKey);
  s.select(left);
  s.press(kSelectKey);
  s.select(right);
  s.press(kAddHandleKey);
  const DeformationRegions* regions = deformation_regions(s.scene.registry, s.cylinder);
  ASSERT_NE(regions, nullptr);
  EXPECT_EQ(regions->handle_count(), 2);
  EXPECT_EQ(regions->handle.size(), s.handle.size());
  EXPECT_NE(s.tools.deform().status().find("handle 2"), std::string::npos) << s.tools.deform().status();
  auto centre_x = [&](const std::vector<int>& vs) {  // world
    double x = 0;
    for (int v : vs) x += (s.mesh().point(Mesh::VertexHandle(v))[0] * s.scale) / double(vs.size());
    return x;
  };
  s.hand.tip.x = centre_x(left) - 20;  // nearer the left half
  s.drag({0, 30, 0});
  for (int v : left) EXPECT_NEAR(s.world_shift(v, rest)[1], 30, 0.5);
  for (int v : right) EXPECT_LT(s.world_shift(v, rest).norm(), 1e-9) << "the other handle stays";
  s.hand.tip = glm::dvec3(centre_x(right) + 20, 250, 0);
  s.drag({0, 0, 25});
  for (int v : left) EXPECT_NEAR(s.world_shift(v, rest)[1], 30, 0.5) << "the first handle stays where it was left";
  for (int v : right) {
    EXPECT_NEAR(s.world_shift(v, rest)[2], 25, 0.5);
    EXPECT_NEAR(s.world_shift(v, rest)[1], 0, 0.5);
  }
  for (int v : s.fixed) EXPECT_EQ(s.world_shift(v, rest).norm(), 0);
  EXPECT_EQ(s.commands.undo_name(), "deform");
  for (auto& n : s.tools.take_notices()) ADD_FAILURE() << n;
}

TEST(DeformHands, TheRecordedSessionBendsTheBallsTopSideways) {
  // assets/sessions/deform_ball.jsonl: below y = 20 fixed, above y = 80 the handle, a fist 40 mm right.
  // Replayed faster than real time, so the fist opens before the system is ready: the drag still
  // lands (the tool waits for it when the hand lets go), and ends where the hand took H.
  const Scene original = load_scene(test::asset("local_scene.json"));
  test::Replayed r;
  test::replay(r, "deform_ball.jsonl", "local_scene.json");
  const Entity ball = test::named(r.scene, "ball");
  const Mesh& before = original.registry.get<MeshComponent>(test::named(original, "ball"))->asset->mesh;
  const Mesh& after = r.scene.registry.get<MeshComponent>(ball)->asset->mesh;
  EXPECT_EQ(r.commands.undo_name(), "deform");
  EXPECT_EQ(r.commands.size(), 5u) << "two selections, two regions, one deformation";
  std::size_t fixed = 0, handle = 0, bent = 0;
  for (auto v : before.vertices()) {
    const Vec3 p = before.point(v), q = after.point(v);
    if (p[1] <= 20) {
      EXPECT_EQ(q, p);
      ++fixed;
    } else if (p[1] >= 80) {
      EXPECT_NEAR((q - p - Vec3(40, 0, 0)).norm(), 0, 1e-6);
      ++handle;
    } else if ((q - p).norm() > 1) {
      ++bent;
    }
  }
  EXPECT_GT(fixed, 100u);
  EXPECT_GT(handle, 100u);
  EXPECT_GT(bent, 200u) << "the free band follows";
  for (auto& n : r.tools.take_notices()) ADD_FAILURE() << n;
  r.commands.undo(r.scene);
  EXPECT_EQ(r.scene.registry.get<MeshComponent>(ball)->asset->mesh.point(Mesh::VertexHandle(0)), before.point(Mesh::VertexHandle(0)));
}

TEST(DeformHands, FistWithoutRegionsSaysWhatToDo) {
  Session s;
  s.press("f10");
  s.tools.take_notices();
  s.hand.pose = HandPose::Fist;
  s.play(0.5);
  const auto notices = s.tools.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("regions"), std::string::npos) << notices[0];
  s.hand.pose = HandPose::Pointing;
  s.play(0.3);
  EXPECT_EQ(s.commands.size(), 0u);
}

TEST(DeformHands, EnergyAndConstraintKeysShowInTheStatus) {
  Session s;
  s.press("f10");
  EXPECT_NE(s.tools.deform().status().find("energy total, detail-preserving"), std::string::npos);
  s.press(kNextEnergyKey);
  s.press(kDetailKey);
  EXPECT_NE(s.tools.deform().status().find("energy membrane, linear"), std::string::npos) << s.tools.deform().status();
}

}  // namespace
}  // namespace airclay
