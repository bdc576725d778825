#include "modelling/rounding_snap.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <vector>

#include "core/mesh_checks.hpp"
#include "modelling/tolerance_grid.hpp"

namespace airclay {
namespace {

// Mantissa bits a value needs: fewer is rounder (0 needs none; 0.5 and 1.5 one or two; 1.1e-16 as
// computed fifty).
int mantissa_bits(double v) {
  if (v == 0) return 0;
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const std::uint64_t mantissa = bits & ((std::uint64_t(1) << 52) - 1);
  return mantissa == 0 ? 1 : 53 - std::countr_zero(mantissa);
}

// The decimal of the fewest significant digits (at most nine) within [lo, hi], if there is one: a
// model built on a grid and turned arrives with -0.99999999999999989 where its file said -1.
std::optional<double> shortest_decimal(double lo, double hi) {
  if (lo <= 0 && 0 <= hi) return 0.0;
  // The interval is symmetric about its middle, so of the decimals with a given number of digits
  // only the nearest to the middle can lie in it. Powers of ten up to 1e22 are exact, so the quotient
  // (or product) is the double a file's decimal parses to.
  static const double kPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const double mid = lo / 2 + hi / 2;
  const int exponent = int(std::floor(std::log10(std::abs(mid))));
  for (int digits = 1; digits <= 9; ++digits) {
    const int k = digits - 1 - exponent;  // decimal places
    if (k > 22 || k < -22) return std::nullopt;
    const double candidate =
        k >= 0 ? std::nearbyint(mid * kPowers[k]) / kPowers[k] : std::nearbyint(mid / kPowers[-k]) * kPowers[-k];
    if (lo <= candidate && candidate <= hi) return candidate;
  }
  return std::nullopt;
}

// One coordinate of one vertex near the other mesh: its value, the mesh and the vertex.
struct Coordinate {
  double value;
  std::uint32_t mesh_and_vertex;  // mesh in the top bit
};

// The vertices of the faces whose box meets the box around the other mesh: only there can a
// contact be, so only they move (the rest of the mesh stays as given, to the bit).
std::vector<char> near_vertices(const Mesh& m, const Bounds& other) {
  std::vector<char> near(m.n_vertices(), 0);
  for (auto f : m.faces()) {
    Bounds box;
    for (auto v : m.fv_range(f)) box.extend(m.point(v));
    if (box.meets(other))
      for (auto v : m.fv_range(f)) near[v.idx()] = 1;
  }
  return near;
}

// Writes each run's value into `points` (per mesh); returns how many coordinates changed.
std::size_t snap_axis(std::vector<Coordinate>& c, int axis, double tolerance, std::vector<Vec3> (&points)[2]) {
  std::sort(c.begin(), c.end(), [](const Coordinate& x, const Coordinate& y) { return x.value < y.value; });
  std::size_t changed = 0;
  for (std::size_t first = 0; first < c.size();) {
    std::size_t last = first + 1;  // a run spans at most the tolerance, from its first value
    while (last < c.size() && c[last].value - c[first].value <= tolerance) ++last;
    const bool one_value = c[last - 1].value == c[first].value;
    std::optional<double> target = shortest_decimal(c[last - 1].value - tolerance, c[first].value + tolerance);
    if (!target && !one_value) {
      target = c[first].value;
      for (std::size_t k = first + 1; k < last; ++k)
        if (mantissa_bits(c[k].value) < mantissa_bits(*target)) target = c[k].value;
    }
    if (target)
      for (std::size_t k = first; k < last; ++k)
        if (c[k].value != *target) {
          points[c[k].mesh_and_vertex >> 31][c[k].mesh_and_vertex & 0x7fffffffu][axis] = *target;
          ++changed;
        }
    first = last;
  }
  return changed;
}

bool collapses_an_edge(const Mesh& m, const std::vector<Vec3>& points) {
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    if (points[m.from_vertex_handle(h).idx()] == points[m.to_vertex_handle(h).idx()]) return true;
  }
  return false;
}

double rounding_tolerance(const Bounds (&box)[2]) {
  double largest = 0;
  for (const Bounds& q : box)
    if (!q.empty)
      for (int k = 0; k < 3; ++k) largest = std::max({largest, std::abs(q.min[k]), std::abs(q.max[k])});
  return std::isfinite(largest) ? 16 * std::numeric_limits<double>::epsilon() * largest : 0.0;
}

}  // namespace

double rounding_tolerance(const Mesh& a, const Mesh& b) {
  const Bounds box[2] = {mesh_bounds(a), mesh_bounds(b)};
  return rounding_tolerance(box);
}

bool points_a_rounding_apart(const std::vector<Vec3>& points, double tolerance) {
  if (tolerance <= 0) return false;
  // Cells as wide as the tolerance (sorting along one axis would be quadratic for a contact in a
  // plane x = const, all of whose points share x).
  std::unordered_map<GridCell, std::vector<std::size_t>, GridCellHash> cells;
  cells.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const GridCell c = grid_cell(points[i], tolerance);
    bool near = false;
    for_each_neighbour_cell(c, [&](const GridCell& n) {
      auto it = cells.find(n);
      if (it == cells.end()) return;
      for (std::size_t j : it->second) near = near || (points[j] - points[i]).max_abs() <= tolerance;
    });
    if (near) return true;
    cells[c].push_back(i);
  }
  return false;
}

std::optional<RoundingSnap> snap_rounding_apart(const Mesh& a, const Mesh& b) {
  const Mesh* mesh[2] = {&a, &b};
  const Bounds box[2] = {mesh_bounds(a), mesh_bounds(b)};
  const double tolerance = rounding_tolerance(box);
  if (tolerance == 0 || a.n_vertices() >= (1u << 31) || b.n_vertices() >= (1u << 31)) return std::nullopt;
  Bounds around[2];  // each mesh's box, grown by the tolerance
  for (int s = 0; s < 2; ++s)
    for (const Vec3& corner : {box[s].min, box[s].max})
      for (double d : {-tolerance, tolerance}) around[s].extend(corner + Vec3(d, d, d));
  std::vector<Vec3> points[2];
  std::vector<Coordinate> coordinates[3];
  for (int s = 0; s < 2; ++s) {
    const std::vector<char> near = near_vertices(*mesh[s], around[1 - s]);
    points[s].reserve(mesh[s]->n_vertices());
    for (auto v : mesh[s]->vertices()) {
      points[s].push_back(mesh[s]->point(v));
      if (near[v.idx()])
        for (int k = 0; k < 3; ++k)
          coordinates[k].push_back({points[s].back()[k], std::uint32_t(s) << 31 | std::uint32_t(v.idx())});
    }
  }
  std::size_t changed = 0;
  for (int k = 0; k < 3; ++k) changed += snap_axis(coordinates[k], k, tolerance, points);
  if (changed == 0) return std::nullopt;
  // Built in place: OpenMesh's meshes have no move, so returning a RoundingSnap would copy both.
  std::optional<RoundingSnap> out(std::in_place);
  RoundingSnap& snap = *out;
  snap.tolerance = tolerance;
  for (int s = 0; s < 2; ++s) {
    Mesh& m = s == 0 ? snap.a : snap.b;
    m = *mesh[s];
    std::size_t moved = 0;
    for (auto v : m.vertices())
      for (int k = 0; k < 3; ++k) moved += points[s][v.idx()][k] != m.point(v)[k];
    if (moved == 0 || collapses_an_edge(*mesh[s], points[s])) continue;  // left as given
    for (auto v : m.vertices()) m.set_point(v, points[s][v.idx()]);
    snap.moved += moved;
  }
  if (snap.moved == 0) return std::nullopt;
  return out;
}

}  // namespace airclay
