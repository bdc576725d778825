// The actions the keys and the panel share, and the view settings' JSON form.
#include <gtest/gtest.h>

#include <set>

#include "app/view_controls.hpp"
#include "core/error.hpp"
#include "scene/scene_commands.hpp"
#include "scene/scene_file.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

TEST(ViewControls, ConvergenceFocusesOnTheSelectionAndBackToAutomatic) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  const CameraState camera{{0, 150, 600}, {0, 0, 0}, 50};
  ViewSettings view;
  EXPECT_EQ(app::focus_convergence(view, scene, camera), 0.0) << "nothing selected: automatic";
  const Entity cube = scene.objects()[0];
  scene.registry.emplace(cube, Selected{});
  const double d = app::focus_convergence(view, scene, camera);
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  EXPECT_NEAR(d, glm::dot(to_glm(world_bounds(scene.registry, cube).center()) - camera.eye, forward), 1e-9);
  EXPECT_EQ(view.stereo.convergence_mm, d);
  scene.registry.remove<Selected>(cube);
  app::focus_convergence(view, scene, camera);
  EXPECT_EQ(view.stereo.convergence_mm, 0.0);
}

TEST(ViewControls, ModesCycleBothWaysThroughEveryMode) {
  ViewSettings view;
  std::set<int> seen;
  for (size_t i = 0; i < output_mode_names().size(); ++i) {
    seen.insert(int(view.stereo.mode));
    app::cycle_output_mode(view, 1);
  }
  EXPECT_EQ(seen.size(), output_mode_names().size());
  EXPECT_EQ(view.stereo.mode, OutputMode::Mono);
  app::cycle_output_mode(view, -1);
  EXPECT_EQ(view.stereo.mode, OutputMode::Interlaced);
}

TEST(ViewSettingsJson, RoundTripAndBadFields) {
  ViewSettings v;
  v.layout = Layout::OrthoCues;
  v.stereo.mode = OutputMode::AnaglyphDubois;
  v.stereo.method = StereoMethod::ToeIn;
  v.stereo.swap_eyes = true;
  v.stereo.convergence_mm = 700;
  v.stereo.setup.screen_width_mm = 600;
  const ViewSettings back = view_settings_from_json(to_json(v), ViewSettings{}, "test");
  EXPECT_EQ(back.layout, Layout::OrthoCues);
  EXPECT_EQ(back.stereo.mode, OutputMode::AnaglyphDubois);
  EXPECT_EQ(back.stereo.method, StereoMethod::ToeIn);
  EXPECT_TRUE(back.stereo.swap_eyes);
  EXPECT_EQ(back.stereo.convergence_mm, 700);
  EXPECT_EQ(back.stereo.setup.screen_width_mm, 600);
  EXPECT_THROW(view_settings_from_json({{"stereo", {{"mode", "holographic"}}}}, ViewSettings{}, "test"), InputError);
  EXPECT_THROW(view_settings_from_json({{"display", {{"interocular_mm", 0}}}}, ViewSettings{}, "test"), InputError);
  EXPECT_THROW(view_settings_from_json({{"stereo", {{"multiview", "yes"}}}}, ViewSettings{}, "test"), InputError);
}

}  // namespace
}  // namespace airclay
