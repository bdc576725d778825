// The orthogonal-view cue layout through lavapipe: disks, fingertip marks and highlights are where
// the geometry says, in every orthographic pane.
#include <gtest/gtest.h>

#include "core/deformation_files.hpp"
#include "core/mesh_io.hpp"
#include "input/hand_recording.hpp"
#include "input/working_volume.hpp"
#include "render/frame.hpp"
#include "render/image_compare.hpp"
#include "render/render_fixture.hpp"
#include "scene/scene_file.hpp"
#include "scene/edit_commands.hpp"
#include "scene/systems.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

constexpr uint32_t kWidth = 960, kHeight = 720;

class CueLayout : public test::RenderFixture<kWidth, kHeight> {};

ViewSettings cue_layout() {
  ViewSettings v;
  v.layout = Layout::OrthoCues;
  return v;
}

RenderOptions cues_only() {
  RenderOptions o;
  o.background = {0, 0, 0};
  o.grid = false;
  o.meshes = false;
  return o;
}

Scene one_cube(glm::dvec3 at) {
  Scene scene;
  auto a = std::make_shared<MeshAsset>();
  a->mesh = read_mesh(test::asset("cube.obj"));
  Transform t;
  t.translation = at;
  assign_object(scene.registry, scene.registry.create(), ObjectSpec{"cube", a, t, {0.8f, 0.8f, 0.8f}, false});
  // A second, far object so the working volume's grid planes stay where the scene puts them.
  return scene;
}

glm::dvec2 to_pixels(const Pane& pane, const glm::dvec3& p) {
  const glm::dvec4 c = pane.view.view_projection() * glm::dvec4(p, 1.0);
  const glm::dvec2 ndc = glm::dvec2(c) / c.w;
  return {pane.area.offset.x + (ndc.x * 0.5 + 0.5) * pane.area.extent.width,
          pane.area.offset.y + (ndc.y * 0.5 + 0.5) * pane.area.extent.height};
}

struct Blob {
  glm::dvec2 centroid{0.0};
  double weight = 0;
  size_t pixels = 0;
};

template <class Pred>
Blob blob(const RgbaImage& img, const VkRect2D& area, Pred&& pred) {
  Blob b;
  glm::dvec2 sum(0.0);
  for (uint32_t y = uint32_t(area.offset.y); y < area.offset.y + area.extent.height; ++y)
    for (uint32_t x = uint32_t(area.offset.x); x < area.offset.x + area.extent.width; ++x) {
      const uint8_t* p = img.at(x, y);
      if (!pred(p)) continue;
      const double w = double(p[0]) + p[1] + p[2];
      sum += w * glm::dvec2(x + 0.5, y + 0.5);
      b.weight += w;
      ++b.pixels;
    }
  if (b.weight > 0) b.centroid = sum / b.weight;
  return b;
}

bool lit(const uint8_t* p) { return (p[0] | p[1] | p[2]) != 0; }
bool yellow(const uint8_t* p) { return p[0] > 150 && p[1] > 120 && p[2] < 90; }

TEST_F(CueLayout, EachOrthoViewShowsTheCaptureDiskWhereTheCentreProjects) {
  const Scene scene = one_cube({40, 0, -30});
  const CameraState camera = default_camera(scene, double(kWidth) / kHeight);
  const RgbaImage img = renderer_->render(scene, camera, cues_only(), cue_layout());
  write_png(img, test::output_dir("cue_disks") / "disks.png");
  const FrameInfo& f = renderer_->last_frame();
  ASSERT_EQ(f.panes.size(), 4u);
  ASSERT_EQ(f.cues.spheres.size(), 1u);
  const glm::dvec3 centre = f.cues.spheres[0].center;
  for (int i = 0; i < 3; ++i) {
    const Pane& pane = f.panes[i];
    const Blob b = blob(img, pane.area, lit);
    ASSERT_GT(b.pixels, 200u) << "pane " << i;
    const glm::dvec2 expected = to_pixels(pane, centre);
    EXPECT_NEAR(b.centroid.x, expected.x, 1.0) << "pane " << i;
    EXPECT_NEAR(b.centroid.y, expected.y, 1.0) << "pane " << i;
  }
}

HandFrame one_tip(const glm::dvec3& scene_tip) {
  HandFrame frame;
  Hand h;
  h.palm_position = scene_tip + glm::dvec3(0, 200 + 20, 80);  // device space: 200 mm higher
  Finger f;
  f.type = FingerType::Index;
  f.tip = scene_tip + glm::dvec3(0, kDeviceShiftDown, 0);
  h.fingers.push_back(f);
  frame.hands.push_back(h);
  return frame;
}

TEST_F(CueLayout, FingertipMarkAndLineAreWhereTheTipProjects) {
  const Scene scene = one_cube({150, 0, 150});  // out of the tip's way
  const CameraState camera = default_camera(scene, double(kWidth) / kHeight);
  const glm::dvec3 tip(-60, 140, 20);
  const HandFrame hands = one_tip(tip);
  RenderOptions o = cues_only();
  const RgbaImage img = renderer_->render(scene, camera, o, cue_layout(), &hands);
  write_png(img, test::output_dir("cue_tip") / "tip.png");
  const FrameInfo& f = renderer_->last_frame();
  const GridLines grid = build_grid(scene_bounds(scene));
  for (int i = 0; i < 3; ++i) {
    const Pane& pane = f.panes[i];
    // The mark on the plane this view faces is centred on the tip's projection.
    const glm::dvec2 at = to_pixels(pane, tip);
    bool found = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) found |= yellow(img.at(uint32_t(at.x + dx), uint32_t(at.y + dy)));
    EXPECT_TRUE(found) << "pane " << i << " at " << at.x << "," << at.y;
  }
  // In the front view the line to the floor runs straight down from the tip to the floor plane.
  const Pane& front = f.panes[0];
  const glm::dvec2 top = to_pixels(front, tip), bottom = to_pixels(front, {tip.x, grid.floor_y, tip.z});
  int yellow_rows = 0, rows = 0;
  for (int y = int(top.y) + 6; y < int(bottom.y) - 6; ++y, ++rows) {
    bool row = false;
    for (int dx = -1; dx <= 1; ++dx) row |= yellow(img.at(uint32_t(top.x + dx), uint32_t(y)));
    yellow_rows += row;
  }
  EXPECT_GT(rows, 20);
  EXPECT_EQ(yellow_rows, rows) << "the yellow line joins the tip and its floor projection";
}

TEST_F(CueLayout, DiskHighlightsExactlyWhenTheTipIsInsideTheCaptureSphere) {
  const Scene scene = one_cube({0, 0, 0});
  const CameraState camera = default_camera(scene, double(kWidth) / kHeight);
  const CaptureSphere sphere = capture_sphere(scene.registry, scene.objects()[0]);
  const glm::dvec3 dir = glm::normalize(glm::dvec3(1, 0.3, 0.5));
  const Pane* top_pane = nullptr;
  Blob outside, inside;
  for (double k : {1.02, 0.98}) {
    const HandFrame hands = one_tip(sphere.center + dir * (sphere.radius * k));
    const RgbaImage img = renderer_->render(scene, camera, cues_only(), cue_layout(), &hands);
    write_png(img, test::output_dir(std::string("cue_highlight_") + (k < 1 ? "inside" : "outside")) / "cues.png");
    const FrameInfo& f = renderer_->last_frame();
    ASSERT_EQ(f.cues.spheres[0].touched, k < 1) << k;
    top_pane = &f.panes[2];
    // The floor disk's pixels in the top view: a square around its centre, leaving out the tip's
    // yellow mark and lines.
    const glm::dvec2 c = to_pixels(*top_pane, sphere.center);
    const double r_px = glm::length(to_pixels(*top_pane, sphere.center + glm::dvec3(sphere.radius, 0, 0)) - c);
    const int half = int(r_px * 1.4);
    const VkRect2D around{{int32_t(c.x) - half, int32_t(c.y) - half}, {uint32_t(2 * half), uint32_t(2 * half)}};
    // Pixels of exactly the disk's colour (blended over black, sRGB-encoded), not its anti-aliased rim
    // nor the lines over it.
    const glm::vec4 disk = k < 1 ? kTouchedDiskColor : disk_color(scene.registry, scene.objects()[0], 0);
    const int want[3] = {test::srgb8(disk.r * disk.a), test::srgb8(disk.g * disk.a), test::srgb8(disk.b * disk.a)};
    const Blob b = blob(img, around, [&](const uint8_t* p) {
      return std::abs(p[0] - want[0]) <= 3 && std::abs(p[1] - want[1]) <= 3 && std::abs(p[2] - want[2]) <= 3;
    });
    (k > 1 ? outside : inside) = b;
    if (k < 1) {
      const uint8_t* p = img.at(uint32_t(c.x), uint32_t(c.y));
      EXPECT_GT(p[1], p[2]) << "the touched disk is yellow-white, not the object's colour";
    }
  }
  const double area_ratio = double(inside.pixels) / double(outside.pixels);
  EXPECT_NEAR(area_ratio, kTouchedDiskScale * kTouchedDiskScale, 0.05) << "the touched disk is larger";
}

TEST_F(CueLayout, GoldenDefaultSceneWithHands) {
  const Scene scene = load_scene(test::asset("default_scene.json"));
  const HandRecording rec = read_hand_recording(test::asset("hands/reach_cube.jsonl"));
  const CameraState camera = default_camera(scene, double(kWidth) / kHeight);
  for (double t : {0.0, 3.0}) {
    const RgbaImage img = renderer_->render(scene, camera, RenderOptions{}, cue_layout(), rec.at(t));
    EXPECT_EQ(test::check_golden(img, "ortho_cues_t" + std::to_string(int(t))), "");
  }
}

}  // namespace
}  // namespace airclay

#include "interaction/hand_tools.hpp"

namespace airclay {
namespace {

// A replayed grab, frozen mid-move: the held cube's disk is highlighted and the link line runs from
// the palm to the cube.
TEST_F(CueLayout, ReplayedGrabShowsTheLinkLineAndTheHighlightedDisk) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  const HandRecording rec = read_hand_recording(test::asset("sessions/grab_move_release.jsonl"));
  CommandStack commands;
  HandTools grabs;
  const HandFrame* last = nullptr;
  for (const HandFrame& f : rec.frames) {
    if (f.t > 1.3) break;
    grabs.update(f, scene, commands);
    last = &f;
  }
  ASSERT_EQ(grabs.held().size(), 1u);
  const GrabSystem::Held held = grabs.held()[0];
  const CameraState camera = default_camera(scene, double(kWidth) / kHeight);
  const RgbaImage img = renderer_->render(scene, camera, RenderOptions{}, cue_layout(), last, {{held.entity, held.palm}});
  write_png(img, test::output_dir("cue_grab") / "grab.png");
  const FrameInfo& f = renderer_->last_frame();
  const auto sphere = std::find_if(f.cues.spheres.begin(), f.cues.spheres.end(),
                                   [&](const CaptureSphere& s) { return s.entity == held.entity; });
  ASSERT_NE(sphere, f.cues.spheres.end());
  EXPECT_TRUE(sphere->touched) << "a held object's disk is highlighted";
  // In the top view the link runs from the cube's centre towards the palm, in front of the cube.
  const Pane& top = f.panes[2];
  int cyan = 0, samples = 0;
  for (double u = 0.75; u <= 0.96; u += 0.03, ++samples) {
    const glm::dvec2 p = to_pixels(top, sphere->center + u * (held.palm - sphere->center));
    bool hit = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const uint8_t* c = img.at(uint32_t(p.x + dx), uint32_t(p.y + dy));
        hit |= c[0] < 150 && c[1] > 170 && c[2] > 170;
      }
    cyan += hit;
  }
  EXPECT_GE(cyan, samples - 1) << "the link line is drawn";
  // The highlighted floor disk shows beside the cube, on the side away from the link.
  const glm::dvec2 beside = to_pixels(top, {sphere->center.x, 0, sphere->center.z - 0.9 * sphere->radius * kTouchedDiskScale});
  const uint8_t* c = img.at(uint32_t(beside.x), uint32_t(beside.y));
  EXPECT_GT(int(c[1]), int(c[2]) + 30) << "yellow-white, the touched colour";
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// Selected vertices show as yellow dots; the sphere tool as orange circles around the fingertip.
TEST_F(CueLayout, ReplayedSphereSelectionShowsTheSelectedVertices) {
  Scene scene = load_scene(test::asset("local_scene.json"));
  const HandRecording rec = read_hand_recording(test::asset("sessions/select_sphere_split.jsonl"));
  CommandStack commands;
  HandTools tools;
  const HandFrame* last = nullptr;
  for (const HandFrame& f : rec.frames) {
    if (f.t > 1.9) break;  // after the painting, before the split
    update_bounds_system(scene, 0);
    tools.update(f, scene, commands);
    last = &f;
  }
  const Entity ball = scene.objects().front();
  ASSERT_NE(selected_vertices(scene.registry, ball), nullptr);
  const CameraState camera = default_camera(scene, double(kWidth) / kHeight);
  auto yellow_pixels = [&](const RgbaImage& img) {
    std::size_t n = 0;
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x) {
        const uint8_t* c = img.at(x, y);
        n += c[0] > 230 && c[1] > 200 && c[2] < 110;  // sRGB of the linear yellow (1, 0.9, 0.05)
      }
    return n;
  };
  const RgbaImage with = renderer_->render(scene, camera, RenderOptions{}, cue_layout(), last, {}, tools.shapes());
  write_png(with, test::output_dir("cue_selection") / "selection.png");
  EXPECT_EQ(renderer_->context().validation_messages(), 0u);
  scene.registry.remove<SelectedVertices>(ball);
  const RgbaImage without = renderer_->render(scene, camera, RenderOptions{}, cue_layout(), last, {}, tools.shapes());
  const std::size_t a = yellow_pixels(with), b = yellow_pixels(without);
  EXPECT_GT(a, b + 100) << "with " << a << " yellow pixels, without " << b;
}

TEST_F(CueLayout, DeformationRegionsShowFixedRedAndHandleBlue) {
  // The survey cylinder lying along x with its .sel regions, as the deformation tool (F10) leaves them.
  Scene scene;
  auto a = std::make_shared<MeshAsset>();
  a->mesh = read_mesh(test::shared("deformation-survey/cylinder.off"));
  Transform t;
  t.scale = glm::dvec3(20.0);
  t.rotation = glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 1, 0));
  t.translation = glm::dvec3(-120, 0, 0);
  const Entity e = scene.registry.create();
  assign_object(scene.registry, e, ObjectSpec{"cylinder", a, t, {0.8f, 0.8f, 0.8f}, false});
  DeformationRegions r;
  const std::vector<int> labels = read_vertex_labels(test::shared("deformation-survey/cylinder.sel"));
  for (std::size_t v = 0; v < labels.size(); ++v)
    if (labels[v] != 1) (labels[v] == 0 ? r.fixed : r.handle).push_back(int(v));
  r.vertex_count = a->mesh.n_vertices();
  update_bounds_system(scene, 0);
  const CameraState camera = default_camera(scene, double(kWidth) / kHeight);
  auto count = [&](const RgbaImage& img, bool red) {
    std::size_t n = 0;
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x) {
        const uint8_t* c = img.at(x, y);
        n += red ? (c[0] > 200 && c[1] < 110 && c[2] < 110) : (c[2] > 200 && c[0] < 110 && c[1] < 170);
      }
    return n;
  };
  // Without: regions with no vertex in them, so the cues (the object's capture disk) are drawn in both.
  scene.registry.emplace(e, DeformationRegions{{}, {}, r.vertex_count});
  const RgbaImage without = renderer_->render(scene, camera, RenderOptions{}, ViewSettings{}, nullptr, {}, {});
  scene.registry.remove<DeformationRegions>(e);
  CommandStack commands;
  commands.execute(std::make_unique<SetDeformationRegionsCommand>(e, r), scene);
  const RgbaImage with = renderer_->render(scene, camera, RenderOptions{}, ViewSettings{}, nullptr, {}, {});
  write_png(with, test::output_dir("cue_deformation_regions") / "regions.png");
  EXPECT_EQ(renderer_->context().validation_messages(), 0u);
  EXPECT_GT(count(with, true), count(without, true) + 200) << "F in red";
  EXPECT_GT(count(with, false), count(without, false) + 200) << "H in blue";
  // F is the end at low z, which the turn puts at low x: the red is left of the blue on screen.
  double red_x = 0, blue_x = 0, reds = 0, blues = 0;
  for (uint32_t y = 0; y < with.height; ++y)
    for (uint32_t x = 0; x < with.width; ++x) {
      const uint8_t* c = with.at(x, y);
      if (c[0] > 200 && c[1] < 110 && c[2] < 110) red_x += x, ++reds;
      if (c[2] > 200 && c[0] < 110 && c[1] < 170) blue_x += x, ++blues;
    }
  EXPECT_LT(red_x / reds, blue_x / blues);
}

}  // namespace
}  // namespace airclay
