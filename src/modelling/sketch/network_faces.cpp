#include "modelling/sketch/network_faces.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "core/polygon.hpp"
#include "modelling/sketch/polyline.hpp"
#include "modelling/sketch/rotation_system.hpp"

namespace airclay {
namespace {

// Turns v as the curve's direction turns along it, from its start to its end or back.
glm::dvec3 transport(std::vector<glm::dvec3> points, const glm::dvec3& v, bool forward) {
  if (!forward) std::reverse(points.begin(), points.end());
  return polyline_turn(points) * v;
}

struct NodeNormal {
  glm::dvec3 normal{0.0};  // an axis until its sign is settled
  bool defined = false;    // false where the ends are collinear
  // Ends spread in three dimensions: their mean points inwards at a convex corner (a box's),
  // outwards at a concave one; how strongly they spread.
  double hint = 0;
};

// The smallest angle between neighbouring ends seen along an axis (how well it orders them); zero
// when an end points nearly along it.
double smallest_gap(const std::vector<NodeEnd>& ends, const glm::dvec3& axis) {
  const glm::dvec3 u = glm::normalize(std::abs(axis.x) < 0.9 ? glm::cross(axis, glm::dvec3(1, 0, 0)) : glm::cross(axis, glm::dvec3(0, 1, 0)));
  const glm::dvec3 v = glm::cross(axis, u);
  std::vector<double> angles;
  for (const NodeEnd& e : ends) {
    const glm::dvec3 flat = e.tangent - axis * glm::dot(axis, e.tangent);
    if (glm::length(flat) < 0.5) return 0;  // within 30 degrees of the axis: its place is a guess
    angles.push_back(std::atan2(glm::dot(flat, v), glm::dot(flat, u)));
  }
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * M_PI - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k) gap = std::min(gap, angles[k] - angles[k - 1]);
  return gap;
}

// The axis to order the ends around: the normal of the plane they lie nearest (a crossing, a T),
// or their mean direction (a box's corner, a tube rising from a hole), whichever sees them best
// spread.
NodeNormal estimate_normal(const std::vector<NodeEnd>& ends) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  glm::dvec3 sum(0.0);
  for (const NodeEnd& e : ends) {
    const Eigen::Vector3d t(e.tangent.x, e.tangent.y, e.tangent.z);
    m += t * t.transpose();
    sum += e.tangent;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
  const Eigen::Vector3d l = eigen.eigenvalues();
  NodeNormal out;
  if (l(1) < 1e-6 * std::max(1.0, l(2))) return out;  // collinear: no plane
  out.defined = true;
  const Eigen::Vector3d e0 = eigen.eigenvectors().col(0);
  out.normal = {e0(0), e0(1), e0(2)};
  // Ends that lie near a plane (its least eigenvalue small: a crossing on a gently curved surface)
  // are ordered around its normal: a tilted axis could spread uneven gaps more evenly, and win.
  const bool planar = l(0) < 0.05 * l(2);
  if (!planar && glm::length(sum) > 1e-6 && ends.size() >= 3) {
    const glm::dvec3 mean = -glm::normalize(sum);
    // Ties go to the mean: at a box's corner the plane's normal is any direction at all.
    if (smallest_gap(ends, mean) >= smallest_gap(ends, out.normal) - 1e-3) {
      out.normal = mean;
      out.hint = glm::length(sum) / double(ends.size());
    }
  }
  return out;
}

// The volume a closed part of the traced faces encloses, signed: positive when they look
// outwards. Each face's loop fanned from its centroid.
double enclosed_volume(const CurveNetwork& network, const std::vector<const NetworkFace*>& faces) {
  double six = 0;
  for (const NetworkFace* f : faces) {
    const std::vector<glm::dvec3> loop = face_loop(network, *f);
    glm::dvec3 c(0.0);
    for (const glm::dvec3& p : loop) c += p;
    c /= double(loop.size());
    for (std::size_t i = 0; i < loop.size(); ++i) six += glm::dot(c, glm::cross(loop[i], loop[(i + 1) % loop.size()]));
  }
  return six / 6;
}

// The search may leave a part mirrored (every order reversed: the same faces looking inwards); such
// a part is turned back, so its faces look outwards. Parts enclosing no volume (an open patch's two
// sides) keep their orders.
std::vector<NetworkFace> enclosing_outwards(RotationSystem& rotation, std::vector<NetworkFace> traced) {
  const CurveNetwork& network = rotation.network();
  std::vector<std::vector<NodeEnd>>& ends = rotation.ends();
  int parts = 0;
  const std::vector<int> part = rotation.parts(&parts);
  bool turned = false;
  for (int p = 0; p < parts; ++p) {
    std::vector<const NetworkFace*> faces;
    Bounds box;
    for (const NetworkFace& f : traced)
      if (part[std::size_t(f.corners[0])] == p) faces.push_back(&f);
    for (std::size_t n = 0; n < ends.size(); ++n)
      if (part[n] == p) box.extend(to_vec3(network.nodes()[n]));
    const double size = box.size().max();
    if (enclosed_volume(network, faces) >= -1e-6 * size * size * size) continue;
    for (std::size_t n = 0; n < ends.size(); ++n)
      if (part[n] == p) std::reverse(ends[n].begin(), ends[n].end());
    turned = true;
  }
  return turned ? rotation.trace() : traced;
}

// An open sheet of several faces is traced as a sphere: its border is a face too, the sheet's far
// side, folded back onto the others along every curve of it. Such a face is found by its folds: where
// two faces share a curve, each reaches away from it on its own side, unless one is folded back onto
// the other (both reach the same way). A face folded back along every side is the border of an open
// sheet, not a face to fill.
// How much of the faces across it a border spans (by the fans of their loops from their centroids):
// 1.0 for every open sheet tried, 0.46 for the lower face of a handle leaving a box at a shallow angle.
constexpr double kBorderShare = 0.7;
std::vector<char> folded_back(const CurveNetwork& network, const std::vector<NetworkFace>& faces) {
  std::vector<std::vector<glm::dvec3>> loops;
  std::vector<glm::dvec3> centroid;
  for (const NetworkFace& f : faces) {
    loops.push_back(face_loop(network, f));
    glm::dvec3 c(0.0);
    for (const glm::dvec3& p : loops.back()) c += p;
    centroid.push_back(c / double(std::max<std::size_t>(1, loops.back().size())));
  }
  std::map<int, std::vector<std::size_t>> faces_of;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (const FaceSide& s : faces[f].sides) faces_of[s.curve].push_back(f);
  // Which way a face reaches from the middle of one of its curves: towards its centroid, across the curve.
  auto reach = [&](std::size_t f, int curve) {
    const std::vector<glm::dvec3>& p = network.curve(curve).points;
    const glm::dvec3 middle = polyline_point(p, 0.5 * polyline_length(p));
    const glm::dvec3 along = glm::normalize(p.back() - p.front() + glm::dvec3(1e-12));
    glm::dvec3 towards = centroid[f] - middle;
    towards -= along * glm::dot(towards, along);
    return glm::length(towards) > 1e-9 ? glm::normalize(towards) : glm::dvec3(0.0);
  };
  std::vector<char> folded(faces.size(), 0);
  std::vector<std::vector<std::size_t>> across(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    bool all = faces[f].sides.size() >= 2;
    for (const FaceSide& s : faces[f].sides) {
      const std::vector<std::size_t>& both = faces_of[s.curve];
      if (both.size() != 2 || both[0] == both[1]) {
        all = false;
        break;
      }
      const std::size_t other = both[0] == f ? both[1] : both[0];
      across[f].push_back(other);
      all = all && glm::dot(reach(f, s.curve), reach(other, s.curve)) > std::cos(glm::radians(45.0));
    }
    folded[f] = all;
  }
  // The border is folded onto faces that are not borders themselves: a single loop's two sides are
  // each folded onto the other, and stay (one of them is kept as the patch). And it spans the sheet:
  // its area is about that of all the faces across it together, where a handle's face that leaves
  // its body at a shallow angle (folded by the centroids' test at every side, as an arched face
  // misleads it) is a small part of its neighbours'.
  std::vector<double> area(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::vector<glm::dvec3>& loop = loops[f];
    for (std::size_t i = 0; i < loop.size(); ++i)
      area[f] += 0.5 * glm::length(glm::cross(loop[i] - centroid[f], loop[(i + 1) % loop.size()] - centroid[f]));
  }
  std::vector<char> out(faces.size(), 0);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    std::vector<std::size_t> distinct = across[f];
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    double neighbours = 0;
    for (std::size_t g : distinct) neighbours += area[g];
    out[f] = folded[f] && std::none_of(across[f].begin(), across[f].end(), [&](std::size_t g) { return folded[g] != 0; }) &&
             area[f] >= kBorderShare * neighbours;
  }
  return out;
}

}  // namespace

std::vector<glm::dvec3> face_loop(const CurveNetwork& network, const NetworkFace& face) {
  std::vector<glm::dvec3> out;
  for (const FaceSide& s : face.sides) {
    std::vector<glm::dvec3> p = network.curve(s.curve).points;
    if (s.reversed) std::reverse(p.begin(), p.end());
    out.insert(out.end(), p.begin(), p.end() - 1);
  }
  return out;
}

glm::dvec3 loop_area(const std::vector<glm::dvec3>& loop) {
  std::vector<Vec3> corners;
  for (const glm::dvec3& p : loop) corners.push_back(to_vec3(p));
  return to_glm(newell_normal(corners));
}

int NetworkFace::repeated_corner() const {
  if (corners.size() <= 16) {  // the usual face: no allocation (the face search asks for every trial)
    int least = -1;
    for (std::size_t i = 0; i < corners.size(); ++i)
      for (std::size_t j = i + 1; j < corners.size(); ++j)
        if (corners[i] == corners[j] && (least < 0 || corners[i] < least)) least = corners[i];
    return least;
  }
  std::vector<int> sorted = corners;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  return twice == sorted.end() ? -1 : *twice;
}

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

  RotationSystem rotation(network, active);
  std::vector<std::vector<NodeEnd>>& ends = rotation.ends();

  // Normals: an axis per node. Corners spread like a box's (a strong hint) keep the sign their ends'
  // mean gives; the other signs are passed along the curves (turned with them), the most certain
  // passes first (where the carried normal and the node's axis are most nearly parallel). A part
  // without such corners is turned outwards by a vote: how far its normals point away from its
  // centroid. (A concave corner's hint is wrong; weaker than a box corner's, it is not trusted.)
  constexpr double kCertainHint = 0.45;    // a box corner's is 1/sqrt(3)
  constexpr double kUncertainPass = 0.3;   // |cos| of the angle between the carried normal and the axis
  std::vector<NodeNormal> normals(node_count);
  for (std::size_t n = 0; n < node_count; ++n) {
    const glm::dvec3 axis = network.node_axis(int(n));
    // A tool's axis (skinning's, at a loop's nodes) looks outwards: its sign is as certain as its direction.
    normals[n] = glm::length(axis) > 0 ? NodeNormal{glm::normalize(axis), true, 1.0} : estimate_normal(ends[n]);
  }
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
      for (const NodeEnd& e : ends[std::size_t(n)]) {
        const NetworkCurve& curve = network.curve(e.curve);
        const int other = e.at_start ? curve.to : curve.from;
        if (placed[std::size_t(other)]) continue;
        // Turned along the curve, the normal keeps its angle to the way forward; the node at the far
        // end leans on the curve as this one does, so its lean is mirrored there.
        glm::dvec3 t_far(0.0);
        for (const NodeEnd& f : ends[std::size_t(other)])
          if (f.curve == e.curve && f.at_start != e.at_start) t_far = f.tangent;
        const glm::dvec3 normal = normals[std::size_t(n)].normal;
        glm::dvec3 carried = transport(curve.points, normal, e.at_start);
        carried += t_far * (glm::dot(e.tangent, normal) - glm::dot(t_far, carried));
        if (glm::length(carried) > 1e-12) carried = glm::normalize(carried);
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
    std::vector<NodeEnd>& at = ends[n];
    if (at.size() < 2) continue;
    const glm::dvec3 normal = normals[n].normal;
    auto flat = [&](const glm::dvec3& t) { return t - normal * glm::dot(normal, t); };
    const glm::dvec3 reference = flat(at[0].tangent);
    auto angle = [&](const NodeEnd& e) {
      const glm::dvec3 t = flat(e.tangent);
      return std::atan2(glm::dot(normal, glm::cross(reference, t)), glm::dot(reference, t));
    };
    std::stable_sort(at.begin(), at.end(), [&](const NodeEnd& a, const NodeEnd& b) { return angle(a) < angle(b); });
  }

  bool stopped = false;
  const std::vector<NetworkFace> searched = search_embedding(rotation, &stopped);
  if (stopped && embedding_score(searched) < long(searched.size()))
    throw InputError("the network's " + std::to_string(curve_count) +
                     " curves cross too often for the face search to untangle (it stopped at its work limit); draw fewer crossing strokes");
  const std::vector<NetworkFace> traced = enclosing_outwards(rotation, searched);
  // A node's normal turns the way its order goes round.
  for (std::size_t n = 0; n < node_count; ++n) {
    const std::vector<NodeEnd>& at = ends[n];
    if (at.size() < 3) continue;
    double turning = 0;
    for (std::size_t k = 0; k < at.size(); ++k) turning += glm::dot(glm::cross(at[k].tangent, at[(k + 1) % at.size()].tangent), normals[n].normal);
    if (turning < 0) normals[n].normal = -normals[n].normal;
  }
  result.node_normals.clear();
  for (const NodeNormal& n : normals) result.node_normals.push_back(n.normal);

  // Leave out holes; of two faces on the same curves keep the one turning around the normals.
  auto turning = [&](const NetworkFace& f) {
    glm::dvec3 normal(0.0);
    for (int n : f.corners) normal += normals[std::size_t(n)].normal;
    return glm::dot(loop_area(face_loop(network, f)), normal);
  };
  std::map<std::vector<int>, std::size_t> by_curves;
  const std::vector<char> border = folded_back(network, traced);
  for (std::size_t t = 0; t < traced.size(); ++t) {
    NetworkFace f = traced[t];
    const std::vector<int> key = f.curve_set();
    if (network.has_hole(key) || border[t]) {  // a hole, or the border of an open sheet: left open
      if (std::none_of(result.holes.begin(), result.holes.end(), [&](const NetworkFace& h) { return h.curve_set() == key; }))
        result.holes.push_back(f);
      continue;
    }
    const auto it = by_curves.find(key);
    if (it == by_curves.end()) {
      by_curves[key] = result.faces.size();
      result.faces.push_back(std::move(f));
    } else if (turning(f) > turning(result.faces[it->second])) {
      result.faces[it->second] = std::move(f);
    }
  }
  if (network.flipped())
    for (NetworkFace& f : result.faces) {
      std::reverse(f.sides.begin(), f.sides.end());
      for (std::size_t s = 0; s < f.sides.size(); ++s) {
        f.sides[s].reversed = !f.sides[s].reversed;
        const NetworkCurve& curve = network.curve(f.sides[s].curve);
        f.corners[s] = f.sides[s].reversed ? curve.to : curve.from;
      }
    }
  return result;
}

}  // namespace airclay
