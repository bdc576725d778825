#include "modelling/sketch/network_faces.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

#include "modelling/sketch/polyline.hpp"

namespace airclay {
namespace {

struct End {
  int curve = -1;
  bool at_start = true;
  glm::dvec3 tangent{0.0};  // unit, leaving the node
};

glm::dvec3 leaving_direction(const NetworkCurve& curve, bool at_start) {
  const double length = polyline_length(curve.points);
  const double probe = std::min(0.3 * length, 15.0);
  const glm::dvec3 node = at_start ? curve.points.front() : curve.points.back();
  const glm::dvec3 p = polyline_point(curve.points, at_start ? probe : length - probe);
  const glm::dvec3 d = p - node;
  return glm::length(d) > 1e-12 ? glm::normalize(d) : glm::dvec3(0.0);
}

// Turns v as the curve's direction turns along it, segment by segment (minimal rotations), from
// its start to its end or back.
glm::dvec3 transport(const std::vector<glm::dvec3>& points, glm::dvec3 v, bool forward) {
  std::vector<glm::dvec3> directions;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const glm::dvec3 d = points[i] - points[i - 1];
    if (glm::length(d) > 1e-12) directions.push_back(glm::normalize(d));
  }
  if (!forward) std::reverse(directions.begin(), directions.end());
  for (std::size_t i = 1; i < directions.size(); ++i) {
    const glm::dvec3 a = directions[i - 1], b = directions[i];
    const glm::dvec3 axis = glm::cross(a, b);
    const double s = glm::length(axis), c = glm::dot(a, b);
    if (s < 1e-12) continue;
    const glm::dvec3 k = axis / s;
    v = v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1 - c);  // Rodrigues
  }
  return v;
}

struct NodeNormal {
  glm::dvec3 normal{0.0};  // an axis until its sign is settled
  bool defined = false;    // false where the ends are collinear
  // Ends spread in three dimensions: their mean points inwards at a convex corner (a box's),
  // outwards at a concave one; how strongly they spread.
  double hint = 0;
};

NodeNormal estimate_normal(const std::vector<End>& ends) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  glm::dvec3 sum(0.0);
  for (const End& e : ends) {
    const Eigen::Vector3d t(e.tangent.x, e.tangent.y, e.tangent.z);
    m += t * t.transpose();
    sum += e.tangent;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
  const Eigen::Vector3d l = eigen.eigenvalues();
  NodeNormal out;
  if (l(1) < 1e-6 * std::max(1.0, l(2))) return out;  // collinear: no plane
  out.defined = true;
  if (l(0) < 0.25 * l(1) || glm::length(sum) < 1e-6) {
    const Eigen::Vector3d e0 = eigen.eigenvectors().col(0);
    out.normal = {e0(0), e0(1), e0(2)};
  } else {
    out.normal = -glm::normalize(sum);
    out.hint = glm::length(sum) / double(ends.size());
  }
  return out;
}

}  // namespace

std::vector<int> NetworkFace::curve_set() const {
  std::vector<int> out;
  for (const FaceSide& s : sides) out.push_back(s.curve);
  std::sort(out.begin(), out.end());
  return out;
}

NetworkFaces find_faces(const CurveNetwork& network) {
  const std::size_t node_count = network.nodes().size(), curve_count = network.curves().size();
  NetworkFaces result;
  // Prune curves with an end nothing continues from.
  std::vector<char> active(curve_count, 1);
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> degree(node_count, 0);
    for (std::size_t c = 0; c < curve_count; ++c)
      if (active[c]) ++degree[std::size_t(network.curves()[c].from)], ++degree[std::size_t(network.curves()[c].to)];
    for (std::size_t c = 0; c < curve_count; ++c) {
      const NetworkCurve& curve = network.curves()[c];
      if (active[c] && (degree[std::size_t(curve.from)] < 2 || degree[std::size_t(curve.to)] < 2)) {
        active[c] = 0, changed = true;
        result.dangling.push_back(int(c));
      }
    }
  }
  std::sort(result.dangling.begin(), result.dangling.end());

  std::vector<std::vector<End>> ends(node_count);
  for (std::size_t c = 0; c < curve_count; ++c) {
    if (!active[c]) continue;
    const NetworkCurve& curve = network.curves()[c];
    ends[std::size_t(curve.from)].push_back({int(c), true, leaving_direction(curve, true)});
    ends[std::size_t(curve.to)].push_back({int(c), false, leaving_direction(curve, false)});
  }

  // Normals: an axis per node. Corners spread like a box's (a strong hint) keep the sign their ends'
  // mean gives; the other signs are passed along the curves (turned with them), the most certain
  // passes first (where the carried normal and the node's axis are most nearly parallel). A part
  // without such corners is turned outwards by a vote: how far its normals point away from its
  // centroid. (A concave corner's hint is wrong; weaker than a box corner's, it is not trusted.)
  constexpr double kCertainHint = 0.45;    // a box corner's is 1/sqrt(3)
  constexpr double kUncertainPass = 0.3;   // |cos| of the angle between the carried normal and the axis
  std::vector<NodeNormal> normals(node_count);
  for (std::size_t n = 0; n < node_count; ++n) normals[n] = estimate_normal(ends[n]);
  std::vector<char> placed(node_count, 0);
  struct Pass {
    double certainty;
    int to;
    glm::dvec3 carried;
    bool operator<(const Pass& o) const { return certainty < o.certainty; }
  };
  auto spread = [&](std::vector<int> seeds) {
    std::priority_queue<Pass> passes;
    auto offer = [&](int n) {
      for (const End& e : ends[std::size_t(n)]) {
        const NetworkCurve& curve = network.curve(e.curve);
        const int other = e.at_start ? curve.to : curve.from;
        if (placed[std::size_t(other)]) continue;
        const glm::dvec3 carried = transport(curve.points, normals[std::size_t(n)].normal, e.at_start);
        const NodeNormal& o = normals[std::size_t(other)];
        passes.push({o.defined ? std::abs(glm::dot(o.normal, carried)) : 0.0, other, carried});
      }
    };
    std::vector<int> part;
    for (int s : seeds) placed[std::size_t(s)] = 1, part.push_back(s);
    for (int s : seeds) offer(s);
    while (!passes.empty()) {
      const Pass pass = passes.top();
      passes.pop();
      if (placed[std::size_t(pass.to)]) continue;
      NodeNormal& o = normals[std::size_t(pass.to)];
      // A pass across nearly a right angle says little: a corner keeps its hint's sign then.
      if (!o.defined) o.normal = pass.carried, o.defined = true;
      else if (glm::dot(o.normal, pass.carried) < 0 && (o.hint == 0 || pass.certainty > kUncertainPass)) o.normal = -o.normal;
      placed[std::size_t(pass.to)] = 1;
      part.push_back(pass.to);
      offer(pass.to);
    }
    return part;
  };
  std::vector<int> certain;
  for (std::size_t n = 0; n < node_count; ++n)
    if (normals[n].hint >= kCertainHint) certain.push_back(int(n));
  if (!certain.empty()) spread(certain);
  for (;;) {
    int seed = -1;
    for (std::size_t n = 0; n < node_count && seed < 0; ++n)
      if (!placed[n] && !ends[n].empty() && normals[n].defined) seed = int(n);
    if (seed < 0) break;
    const std::vector<int> part = spread({seed});
    glm::dvec3 centroid(0.0);
    for (int n : part) centroid += network.nodes()[std::size_t(n)];
    centroid /= double(part.size());
    double vote = 0;
    for (int n : part) {
      const glm::dvec3 away = network.nodes()[std::size_t(n)] - centroid;
      if (glm::length(away) > 1e-9) vote += glm::dot(normals[std::size_t(n)].normal, away) / glm::length(away);
    }
    if (vote < 0)
      for (int n : part) normals[std::size_t(n)].normal = -normals[std::size_t(n)].normal;
  }
  for (const NodeNormal& n : normals) result.node_normals.push_back(n.normal);

  // Counter-clockwise order of the ends around each normal.
  for (std::size_t n = 0; n < node_count; ++n) {
    std::vector<End>& at = ends[n];
    if (at.size() < 2) continue;
    const glm::dvec3 normal = normals[n].normal;
    auto flat = [&](const glm::dvec3& t) { return t - normal * glm::dot(normal, t); };
    const glm::dvec3 reference = flat(at[0].tangent);
    auto angle = [&](const End& e) {
      const glm::dvec3 t = flat(e.tangent);
      return std::atan2(glm::dot(normal, glm::cross(reference, t)), glm::dot(reference, t));
    };
    std::stable_sort(at.begin(), at.end(), [&](const End& a, const End& b) { return angle(a) < angle(b); });
  }

  // Half-edge 2c walks curve c forwards, 2c + 1 backwards. Arriving at a node, a face turns to the
  // end just clockwise of the one it came in by.
  auto end_index = [&](int node, int curve, bool at_start) {
    const auto& at = ends[std::size_t(node)];
    for (std::size_t k = 0; k < at.size(); ++k)
      if (at[k].curve == curve && at[k].at_start == at_start) return int(k);
    return -1;
  };
  auto trace = [&] {
    std::vector<char> used(2 * curve_count, 0);
    std::vector<NetworkFace> traced;
    for (std::size_t start = 0; start < 2 * curve_count; ++start) {
      if (!active[start / 2] || used[start]) continue;
      NetworkFace face;
      for (std::size_t h = start; !used[h];) {
        used[h] = 1;
        const int c = int(h / 2);
        const bool reversed = h % 2 == 1;
        const NetworkCurve& curve = network.curve(c);
        face.sides.push_back({c, reversed});
        face.corners.push_back(reversed ? curve.to : curve.from);
        const int node = reversed ? curve.from : curve.to;
        const auto& at = ends[std::size_t(node)];
        const int k = end_index(node, c, reversed);  // arriving backwards means at the curve's start
        const End& next = at[std::size_t((k - 1 + int(at.size())) % int(at.size()))];
        h = 2 * std::size_t(next.curve) + (next.at_start ? 0 : 1);
      }
      traced.push_back(std::move(face));
    }
    return traced;
  };
  // A sign passed between corners whose normals differ by nearly a right angle (a truncated box's)
  // can come out wrong; a wrong node merges the faces around it. The drawing is taken to be the
  // embedding with the most faces (genus 0 where closed): nodes are turned over while that adds faces.
  std::vector<NetworkFace> traced = trace();
  for (bool better = true; better;) {
    better = false;
    for (std::size_t n = 0; n < node_count; ++n) {
      if (ends[n].size() < 3) continue;
      std::reverse(ends[n].begin(), ends[n].end());
      std::vector<NetworkFace> flipped = trace();
      if (flipped.size() > traced.size()) {
        traced = std::move(flipped);
        normals[n].normal = -normals[n].normal;
        better = true;
      } else {
        std::reverse(ends[n].begin(), ends[n].end());
      }
    }
  }
  result.node_normals.clear();
  for (const NodeNormal& n : normals) result.node_normals.push_back(n.normal);

  // Leave out holes; of two faces on the same curves keep the one turning around the normals.
  auto turning = [&](const NetworkFace& f) {
    glm::dvec3 area(0.0), normal(0.0);
    std::vector<glm::dvec3> loop;
    for (const FaceSide& s : f.sides) {
      std::vector<glm::dvec3> points = network.curve(s.curve).points;
      if (s.reversed) std::reverse(points.begin(), points.end());
      loop.insert(loop.end(), points.begin(), points.end() - 1);
    }
    for (std::size_t i = 0; i < loop.size(); ++i) area += glm::cross(loop[i], loop[(i + 1) % loop.size()]);
    for (int n : f.corners) normal += normals[std::size_t(n)].normal;
    return glm::dot(area, normal);
  };
  std::map<std::vector<int>, std::size_t> by_curves;
  for (NetworkFace& f : traced) {
    const std::vector<int> key = f.curve_set();
    if (std::find(network.holes().begin(), network.holes().end(), key) != network.holes().end()) continue;
    const auto it = by_curves.find(key);
    if (it == by_curves.end()) {
      by_curves[key] = result.faces.size();
      result.faces.push_back(std::move(f));
    } else if (turning(f) > turning(result.faces[it->second])) {
      result.faces[it->second] = std::move(f);
    }
  }
  return result;
}

}  // namespace airclay
