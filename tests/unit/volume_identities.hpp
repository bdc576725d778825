// Issue 5's volume identities on a Boolean's four results from closed inputs: A u B + A n B = A + B,
// A \ B = A - A n B, B \ A = B - A n B, within 1e-9 of the larger input's volume (in size).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/mesh_checks.hpp"
#include "modelling/boolean.hpp"

namespace airclay::test {

inline void expect_volume_identities(const BooleanResults& r, const Mesh& a, const Mesh& b) {
  const double va = mesh_stats(a).volume, vb = mesh_stats(b).volume;
  const double vi = mesh_stats(r.intersection).volume, scale = std::max(std::abs(va), std::abs(vb));
  EXPECT_NEAR((mesh_stats(r.union_of).volume + vi) / scale, (va + vb) / scale, 1e-9);
  EXPECT_NEAR(mesh_stats(r.a_minus_b).volume / scale, (va - vi) / scale, 1e-9);
  EXPECT_NEAR(mesh_stats(r.b_minus_a).volume / scale, (vb - vi) / scale, 1e-9);
}

}  // namespace airclay::test
