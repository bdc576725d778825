// Drawn strokes for the sketching tests and benchmark: straight lines and arcs sampled as a pen
// would (every 1 mm), optionally with tremor (a smooth wobble) and noise.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "core/math.hpp"

namespace airclay::test {

struct Tremor {
  double amplitude_mm = 0;  // wobble across the stroke
  double noise_mm = 0;      // per sample
  unsigned seed = 1;
};

inline std::vector<glm::dvec3> drawn(const std::vector<glm::dvec3>& exact, const Tremor& tremor) {
  std::mt19937 rng(tremor.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> phase(0.0, 6.283);
  const double p1 = phase(rng), p2 = phase(rng), p3 = phase(rng);
  std::vector<glm::dvec3> out;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double t = double(i) * 0.15;
    glm::dvec3 p = exact[i] + tremor.amplitude_mm * glm::dvec3(std::sin(t + p1), std::sin(1.3 * t + p2), std::sin(0.7 * t + p3));
    p += tremor.noise_mm * glm::dvec3(noise(rng), noise(rng), noise(rng));
    out.push_back(p);
  }
  return out;
}

inline std::vector<glm::dvec3> line_stroke(const glm::dvec3& a, const glm::dvec3& b, const Tremor& tremor = {}) {
  const int n = std::max(2, int(glm::length(b - a)));
  std::vector<glm::dvec3> exact;
  for (int i = 0; i <= n; ++i) exact.push_back(a + (b - a) * (double(i) / n));
  return drawn(exact, tremor);
}

// An arc of a circle about `centre` in the plane spanned by unit vectors u, v, from angle a0 to a1.
inline std::vector<glm::dvec3> arc_stroke(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& v, double radius,
                                          double a0, double a1, const Tremor& tremor = {}) {
  const int n = std::max(4, int(std::abs(a1 - a0) * radius));
  std::vector<glm::dvec3> exact;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    exact.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return drawn(exact, tremor);
}

// The twelve edges of an axis-aligned box from `lo` to `hi`, each drawn 3 mm past or short of its
// corners at random so the ends must snap.
inline std::vector<std::vector<glm::dvec3>> box_edges(const glm::dvec3& lo, const glm::dvec3& hi, const Tremor& tremor = {}) {
  std::vector<std::vector<glm::dvec3>> out;
  std::mt19937 rng(tremor.seed + 7);
  std::uniform_real_distribution<double> miss(-3.0, 3.0);
  auto corner = [&](int i) { return glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
  unsigned seed = tremor.seed;
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (a & bit) continue;
      const glm::dvec3 p = corner(a), q = corner(a | bit), d = glm::normalize(q - p);
      Tremor t = tremor;
      t.seed = ++seed;
      out.push_back(line_stroke(p - d * miss(rng), q + d * miss(rng), t));
    }
  return out;
}

// A globe: `meridians` half circles from the south pole to the north (y up) and `rings` circles of
// latitude between, radius r about the origin. 6 and 4 give 54 curves and 30 faces.
inline std::vector<std::vector<glm::dvec3>> globe_strokes(double r, int meridians, int rings) {
  std::vector<std::vector<glm::dvec3>> out;
  for (int m = 0; m < meridians; ++m) {
    const double a = 2 * M_PI * m / meridians;
    out.push_back(arc_stroke({0, 0, 0}, {0, -1, 0}, {std::cos(a), 0, std::sin(a)}, r, 0, M_PI));
  }
  for (int k = 1; k <= rings; ++k) {
    const double lat = -M_PI / 2 + M_PI * k / (rings + 1);
    out.push_back(arc_stroke({0, r * std::sin(lat), 0}, {1, 0, 0}, {0, 0, 1}, r * std::cos(lat), 0.1, 0.1 + 2 * M_PI));
  }
  return out;
}

// `count` scribbles: smooth random strokes 60 to 200 mm long, each a wandering arc through a
// 200 mm box, sampled every millimetre. Hundreds of them cross everywhere, as no model is drawn.
inline std::vector<std::vector<glm::dvec3>> scribble_strokes(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> in_box(-100.0, 100.0), unit(-1.0, 1.0), length(60.0, 200.0);
  std::vector<std::vector<glm::dvec3>> out;
  for (int s = 0; s < count; ++s) {
    glm::dvec3 p(in_box(rng), in_box(rng), in_box(rng));
    glm::dvec3 heading = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)) + glm::dvec3(1e-3));
    const glm::dvec3 bend = 0.02 * glm::dvec3(unit(rng), unit(rng), unit(rng));
    std::vector<glm::dvec3> stroke{p};
    for (int i = 0, n = int(length(rng)); i < n; ++i) stroke.push_back(p += (heading = glm::normalize(heading + bend)));
    out.push_back(std::move(stroke));
  }
  return out;
}

// A torus about the y axis (radii `major` and `minor`): `meridians` circles round the tube, each
// started 0.2 rad round and drawn 0.1 rad past its start, and `rings` circles round the axis, each
// drawn 0.05 rad past its start, with the hand's tremor.
inline std::vector<std::vector<glm::dvec3>> torus_strokes(double major, double minor, int meridians, int rings, const Tremor& tremor) {
  std::vector<std::vector<glm::dvec3>> out;
  for (int m = 0; m < meridians; ++m) {
    const double a = 2 * M_PI * m / meridians;
    const glm::dvec3 radial(std::cos(a), 0, std::sin(a));
    out.push_back(drawn(arc_stroke(major * radial, radial, {0, 1, 0}, minor, 0.2, 0.2 + 2 * M_PI + 0.1), tremor));
  }
  for (int k = 0; k < rings; ++k) {
    const double b = 2 * M_PI * k / rings + 0.3;
    out.push_back(drawn(arc_stroke({0, minor * std::sin(b), 0}, {1, 0, 0}, {0, 0, 1}, major + minor * std::cos(b), 0.05,
                                   0.05 + 2 * M_PI + 0.05),
                        tremor));
  }
  return out;
}

}  // namespace airclay::test
