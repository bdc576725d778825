// Cells as wide as a tolerance: two points within it of each other (in every coordinate) lie in
// neighbouring cells. Shared by the searches for points a rounding apart.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/mesh.hpp"

namespace airclay {

using GridCell = std::array<std::int64_t, 3>;

// The tolerances used are 16 eps of the largest coordinate, so an index fits 2^48.
inline GridCell grid_cell(const Vec3& p, double width) {
  return {std::int64_t(std::floor(p[0] / width)), std::int64_t(std::floor(p[1] / width)), std::int64_t(std::floor(p[2] / width))};
}

struct GridCellHash {
  std::size_t operator()(const GridCell& c) const {
    // In unsigned arithmetic: the products of large cells wrap, which for signed ones is undefined.
    return std::size_t(std::uint64_t(c[0]) * 73856093u) ^ std::size_t(std::uint64_t(c[1]) * 19349663u) ^
           std::size_t(std::uint64_t(c[2]) * 83492791u);
  }
};

// Calls visit(cell) for the cell and its 26 neighbours.
template <class Visit>
void for_each_neighbour_cell(const GridCell& c, Visit&& visit) {
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz) visit(GridCell{c[0] + dx, c[1] + dy, c[2] + dz});
}

}  // namespace airclay
