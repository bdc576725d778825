#include "modelling/exact_predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace airclay {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_3 p3(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // CGAL's orientation is the sign of det[b - a, c - a, d - a]: positive on the side of the normal.
  return int(CGAL::orientation(p3(a), p3(b), p3(c), p3(d)));
}

int orient2d(const Vec3& a, const Vec3& b, const Vec3& c, int i, int j) {
  return int(CGAL::orientation(Kernel::Point_2(a[i], a[j]), Kernel::Point_2(b[i], b[j]), Kernel::Point_2(c[i], c[j])));
}

bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) { return CGAL::collinear(p3(a), p3(b), p3(c)); }

}  // namespace airclay
