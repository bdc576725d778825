#include "render/grid.hpp"

#include <algorithm>
#include <cmath>

namespace airclay {
namespace {
void line(std::vector<float>& out, double x0, double y0, double z0, double x1, double y1, double z1) {
  out.insert(out.end(), {float(x0), float(y0), float(z0), float(x1), float(y1), float(z1)});
}
// 1, 2 or 5 times a power of ten, at least x.
double round_up(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= x) return m * p;
  return 10 * p;
}
}  // namespace

GridLines build_grid(const Bounds& scene) {
  GridLines g;
  double half = 200, height = 450, cx = 0, cz = 0;
  g.floor_y = 0;
  const double size = scene.empty ? 0 : std::max({scene.size()[0], scene.size()[1], scene.size()[2]});
  const bool working_volume_scale = scene.empty || (size > 40 && size < 600 && scene.min[1] > -300);
  if (working_volume_scale) {
    g.spacing = 20;
    g.floor_y = scene.empty ? 0 : std::min(0.0, scene.min[1]);
  } else {
    g.spacing = round_up(size / 10);
    half = g.spacing * 10;
    height = half * 2;
    cx = std::round(scene.center()[0] / g.spacing) * g.spacing;
    cz = std::round(scene.center()[2] / g.spacing) * g.spacing;
    g.floor_y = scene.min[1];
  }
  const int n = int(std::round(half / g.spacing));
  const double back = cz - half;
  for (int i = -n; i <= n; ++i) {
    const double o = i * g.spacing;
    line(g.horizontal, cx + o, g.floor_y, cz - half, cx + o, g.floor_y, cz + half);
    line(g.horizontal, cx - half, g.floor_y, cz + o, cx + half, g.floor_y, cz + o);
    line(g.front, cx + o, g.floor_y, back, cx + o, g.floor_y + height, back);
  }
  const int rows = int(std::round(height / g.spacing));
  for (int j = 0; j <= rows; ++j)
    line(g.front, cx - half, g.floor_y + j * g.spacing, back, cx + half, g.floor_y + j * g.spacing, back);
  const double side = cx - half;
  for (int i = -n; i <= n; ++i)
    line(g.side, side, g.floor_y, cz + i * g.spacing, side, g.floor_y + height, cz + i * g.spacing);
  for (int j = 0; j <= rows; ++j)
    line(g.side, side, g.floor_y + j * g.spacing, cz - half, side, g.floor_y + j * g.spacing, cz + half);
  g.back_z = back;
  g.side_x = side;
  g.center_x = cx;
  g.center_z = cz;
  g.half = half;
  g.height = height;
  return g;
}

}  // namespace airclay

namespace airclay {
Bounds visible_bounds(const Bounds& scene) { return visible_bounds(scene, build_grid(scene)); }

Bounds visible_bounds(const Bounds& scene, const GridLines& g) {
  Bounds out = scene;
  for (const auto* lines : {&g.horizontal, &g.front})
    for (size_t i = 0; i + 2 < lines->size(); i += 3) out.extend(Vec3((*lines)[i], (*lines)[i + 1], (*lines)[i + 2]));
  return out;
}
}  // namespace airclay
