// The ground grid of the thesis (figure 3.10): the horizontal plane in red and the front plane in
// white. In a modelling scene it spans the hand sensor's working volume (400 x 450 x 400 mm, 20 mm
// squares); for a model of another size it scales to a round spacing around the model.
#pragma once

#include <vector>

#include "core/mesh_checks.hpp"

namespace airclay {

struct GridLines {
  std::vector<float> horizontal;  // line list, xyz per vertex
  std::vector<float> front;
  std::vector<float> side;  // the left wall, drawn in the orthogonal-view cue mode only
  double spacing = 20;
  double floor_y = 0;  // the horizontal plane
  double back_z = -200;  // the front plane (behind the scene, facing the viewer)
  double side_x = -200;  // the side plane (left)
  double center_x = 0, center_z = 0, half = 200, height = 450;
};

GridLines build_grid(const Bounds& scene);

}  // namespace airclay

namespace airclay {
// The box the grid of this scene occupies, joined with the scene's own bounds: what a camera must keep
// between its near and far planes.
Bounds visible_bounds(const Bounds& scene);
// The same for a grid already built for this scene.
Bounds visible_bounds(const Bounds& scene, const GridLines& grid);
}  // namespace airclay
