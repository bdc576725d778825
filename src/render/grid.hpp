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
  double spacing = 20;
  double floor_y = 0;
};

GridLines build_grid(const Bounds& scene);

}  // namespace airclay

namespace airclay {
// The box the grid of this scene occupies, joined with the scene's own bounds: what a camera must keep
// between its near and far planes.
Bounds visible_bounds(const Bounds& scene);
}  // namespace airclay
