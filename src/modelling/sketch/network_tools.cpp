#include "modelling/sketch/network_tools.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "core/bvh.hpp"
#include "core/error.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "modelling/sketch/polyline.hpp"

namespace airclay {
namespace {

glm::dvec3 centroid_of(const CurveNetwork& network, const NetworkFace& f) {
  glm::dvec3 c(0.0);
  for (int n : f.corners) c += network.nodes()[std::size_t(n)];
  return c / double(std::max<std::size_t>(1, f.corners.size()));
}

// The direction a counter-clockwise loop looks out of.
glm::dvec3 loop_normal(const std::vector<glm::dvec3>& loop) {
  const glm::dvec3 area = loop_area(loop);
  return glm::length(area) > 0 ? glm::normalize(area) : glm::dvec3(0, 1, 0);
}

std::vector<glm::dvec3> sample(const std::vector<glm::dvec3>& points, double spacing) {
  return polyline_even(points, std::max(2, int(std::ceil(polyline_length(points) / spacing))));
}

glm::dvec3 hermite(const glm::dvec3& a, const glm::dvec3& ta, const glm::dvec3& b, const glm::dvec3& tb, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * a + (t3 - 2 * t2 + t) * ta + (-2 * t3 + 3 * t2) * b + (t3 - t2) * tb;
}

}  // namespace

glm::dvec3 cycle_centre(const CurveNetwork& network, const NetworkFace& cycle) { return centroid_of(network, cycle); }

std::optional<NetworkFace> cycle_along_ray(const CurveNetwork& network, const glm::dvec3& origin, const glm::dvec3& direction) {
  if (glm::length(direction) == 0) return std::nullopt;
  const glm::dvec3 d = glm::normalize(direction);
  const NetworkFaces faces = find_faces(network);
  double best = 1.0;
  std::optional<NetworkFace> out;
  for (const auto* list : {&faces.faces, &faces.holes})
    for (const NetworkFace& f : *list) {
      const glm::dvec3 c = centroid_of(network, f), off = c - origin;
      if (glm::dot(off, d) <= 0 || f.corners.empty()) continue;
      double radius = 0;
      for (int n : f.corners) radius += glm::length(network.nodes()[std::size_t(n)] - c);
      radius /= double(f.corners.size());
      const double ratio = glm::length(off - d * glm::dot(off, d)) / std::max(radius, 1e-9);
      if (ratio < best) best = ratio, out = f;
    }
  return out;
}

NetworkFace cycle_near(const CurveNetwork& network, const glm::dvec3& p, bool holes_too) {
  const NetworkFaces faces = find_faces(network);
  double best = std::numeric_limits<double>::infinity();
  const NetworkFace* out = nullptr;
  auto consider = [&](const std::vector<NetworkFace>& list) {
    for (const NetworkFace& f : list)
      if (const double d = glm::length(centroid_of(network, f) - p); d < best) best = d, out = &f;
  };
  consider(faces.faces);
  if (holes_too) consider(faces.holes);
  if (!out) throw InputError(holes_too ? "the curve network has no face or hole there" : "there is no face to open");
  return *out;
}

std::vector<int> cut_hole(CurveNetwork& network, const std::vector<glm::dvec3>& stroke, const SketchOptions& options,
                          const SketchSurface* given) {
  const StrokeFit fit = fit_stroke(stroke, options.fit);
  std::vector<glm::dvec3> loop = fit.curve.sample(std::max(16, int(fit.length_mm / options.curve_spacing_mm)));
  if (!is_closed_stroke(loop, options.snap_mm))
    throw InputError("a hole needs a closed loop (its ends within " + std::to_string(int(options.snap_mm)) + " mm)");
  loop.pop_back();  // closed: the last point is the first

  // Lay the loop on the surface and find the face under it.
  std::optional<SketchSurface> made;
  if (!given) made = surface_network(network, {2, 4});
  const SketchSurface& surface = given ? *given : *made;
  const FaceBvh bvh(surface.surface);
  std::map<int, int> votes;
  glm::dvec3 normal(0.0);
  for (glm::dvec3& p : loop) {
    const auto hit = bvh.closest_point(to_vec3(p));
    if (!hit || hit->distance > 3 * options.snap_mm) throw InputError("the hole's loop is not on the surface");
    p = to_glm(hit->point);
    ++votes[surface.face_of[std::size_t(hit->face.idx())]];
    normal += to_glm(surface.surface.normal(hit->face));
  }
  if (votes.size() != 1) throw InputError("the hole's loop crosses the border of a face; draw it inside one");
  const NetworkFace face = surface.faces.faces.at(std::size_t(votes.begin()->first));
  normal = glm::normalize(normal);
  if (glm::dot(loop_normal(loop), normal) < 0) std::reverse(loop.begin(), loop.end());

  // A node on the loop for each of the face's corners, in the same turning order, evenly spaced
  // (a tube skinned from the hole keeps its round section), turned to face the corners best.
  glm::dvec3 centre(0.0);
  for (const glm::dvec3& p : loop) centre += p;
  centre /= double(loop.size());
  const glm::dvec3 u = glm::normalize(loop[0] - centre - normal * glm::dot(loop[0] - centre, normal)), v = glm::cross(normal, u);
  auto angle = [&](const glm::dvec3& p) { return std::atan2(glm::dot(p - centre, v), glm::dot(p - centre, u)); };
  const std::size_t k = face.corners.size();
  std::vector<std::size_t> at(k);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t first = 0; first < loop.size(); ++first) {
    double mismatch = 0;
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t j = (first + i * loop.size() / k) % loop.size();
      const double off = std::remainder(angle(loop[j]) - angle(network.nodes()[std::size_t(face.corners[i])]), 2 * M_PI);
      mismatch += off * off;  // squared: the sum of distances is flat between corners, and ties turned the nodes
    }
    if (mismatch < best) {
      best = mismatch;
      for (std::size_t i = 0; i < k; ++i) at[i] = (first + i * loop.size() / k) % loop.size();
    }
  }

  std::vector<int> nodes;
  for (std::size_t i = 0; i < k; ++i) nodes.push_back(network.add_node(loop[at[i]]));
  std::vector<int> arcs;
  for (std::size_t i = 0; i < k; ++i) {
    std::vector<glm::dvec3> arc;
    for (std::size_t j = at[i];; j = (j + 1) % loop.size()) {
      arc.push_back(loop[j]);
      if (j == at[(i + 1) % k] && arc.size() > 1) break;
    }
    arcs.push_back(network.add_curve(nodes[i], nodes[(i + 1) % k], std::move(arc)));
  }
  // Bridges: from each corner straight to its loop node, laid on the surface.
  for (std::size_t i = 0; i < k; ++i) {
    const glm::dvec3 from = network.nodes()[std::size_t(face.corners[i])], to = network.nodes()[std::size_t(nodes[i])];
    std::vector<glm::dvec3> bridge = sample({from, to}, options.curve_spacing_mm);
    for (std::size_t j = 1; j + 1 < bridge.size(); ++j) bridge[j] = to_glm(bvh.closest_point(to_vec3(bridge[j]))->point);
    network.add_curve(face.corners[i], nodes[i], std::move(bridge));
  }
  network.add_hole(arcs);
  return arcs;
}

std::vector<int> skin_loops(CurveNetwork& network, const NetworkFace& a, const NetworkFace& b, const SkinOptions& options) {
  const std::size_t k = a.corners.size();
  if (b.corners.size() != k)
    throw InputError("skinning needs loops with as many nodes: these have " + std::to_string(k) + " and " + std::to_string(b.corners.size()));
  if (a.curve_set() == b.curve_set()) throw InputError("skinning needs two different loops");
  const glm::dvec3 ca = centroid_of(network, a), cb = centroid_of(network, b);
  // A tube leaves a hole outwards and arrives at one inwards; a loop that keeps its face (a cap)
  // is met from the face's far side, along the way from one loop to the other.
  glm::dvec3 na = loop_normal(face_loop(network, a)), nb = loop_normal(face_loop(network, b));
  if (!network.has_hole(a.curve_set()) && glm::dot(na, cb - ca) < 0) na = -na;
  if (!network.has_hole(b.curve_set()) && glm::dot(nb, ca - cb) < 0) nb = -nb;
  const double reach = options.bulge * glm::length(cb - ca);
  std::vector<glm::dvec3> guide;
  std::vector<glm::dmat3> turn;  // carrying the loops' offsets along the guide
  if (!options.guide.empty()) {
    guide = polyline_even(fit_stroke(options.guide).curve.sample(64), 64);
    const glm::dvec3 start = guide.front(), end = guide.back();
    for (std::size_t s = 0; s < guide.size(); ++s) {
      const double t = double(s) / double(guide.size() - 1);
      guide[s] += (1 - t) * (ca - start) + t * (cb - end);  // from centre to centre
    }
    turn = polyline_transport(guide);
  }
  auto node = [&](int n) { return network.nodes()[std::size_t(n)]; };
  auto path = [&](int from, int to, int count) {
    std::vector<glm::dvec3> out;
    for (int s = 0; s <= count; ++s) {
      const double t = double(s) / count;
      if (guide.empty()) {
        out.push_back(hermite(node(from), na * reach, node(to), -nb * reach, t));
      } else {
        // The guide, offset by each loop's offset turned along with it, blended from one to the other.
        const std::size_t g = std::size_t(std::lround(t * double(guide.size() - 1)));
        const double w = t * t * (3 - 2 * t);
        const glm::dvec3 from_a = turn[g] * (node(from) - ca), from_b = turn[g] * glm::transpose(turn.back()) * (node(to) - cb);
        out.push_back(guide[g] + (1 - w) * from_a + w * from_b);
      }
    }
    return out;
  };
  // Orientation: a tube's faces run along a loop's arcs the way its cycle does where the cycle
  // turns counter-clockwise about the direction the tube leaves it by (a hole's face looked into
  // the tube; a cap closes it from the other side). That fixes the direction of the match; of its
  // shifts, see below.
  const glm::dvec3 leave_a = guide.empty() ? na : guide[1] - guide[0];
  const glm::dvec3 leave_b = guide.empty() ? nb : guide[guide.size() - 2] - guide.back();
  const double sa = glm::dot(loop_normal(face_loop(network, a)), leave_a) >= 0 ? 1 : -1;
  const double sb = glm::dot(loop_normal(face_loop(network, b)), leave_b) >= 0 ? 1 : -1;
  const bool best_reversed = sa * sb > 0;
  // Of the shifts, the one whose offsets from the first loop's centre, carried along the way to the
  // second, land nearest the second's (a twisted or flattened tube lands far off).
  std::vector<glm::dvec3> centre_path = guide;
  if (centre_path.empty())
    for (int s = 0; s <= 64; ++s) centre_path.push_back(hermite(ca, na * reach, cb, -nb * reach, s / 64.0));
  const glm::dmat3 carried = polyline_turn(centre_path);
  double best = std::numeric_limits<double>::infinity();
  int best_shift = 0;
  for (std::size_t shift = 0; shift < k; ++shift) {
    double mismatch = 0;
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t j = best_reversed ? (shift + k - i) % k : (shift + i) % k;
      mismatch += glm::length(carried * (node(a.corners[i]) - ca) - (node(b.corners[j]) - cb));
    }
    if (mismatch < best) best = mismatch, best_shift = int(shift);
  }
  // Where a tube meets its loop the surface folds; the nodes there are ordered around the fold's
  // normal: between the loop's outward direction and the tube's (a hole's ring looks out along the
  // tube, a cap away from it).
  auto set_axes = [&](const NetworkFace& loop, const glm::dvec3& centre, glm::dvec3 leave, bool hole) {
    leave = glm::normalize(leave);
    for (int n : loop.corners) {
      glm::dvec3 r = node(n) - centre;
      r -= leave * glm::dot(leave, r);
      if (glm::length(r) > 1e-9) network.set_node_axis(n, glm::normalize(r) + (hole ? leave : -leave));
    }
  };
  set_axes(a, ca, leave_a, network.has_hole(a.curve_set()));
  set_axes(b, cb, leave_b, network.has_hole(b.curve_set()));
  std::vector<int> added;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = best_reversed ? (std::size_t(best_shift) + k - i) % k : (std::size_t(best_shift) + i) % k;
    std::vector<glm::dvec3> coarse = path(a.corners[i], b.corners[j], 64);
    added.push_back(network.add_curve(a.corners[i], b.corners[j], sample(coarse, options.spacing_mm)));
  }
  return added;
}

}  // namespace airclay
