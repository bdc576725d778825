#include "modelling/sketch/network_editing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "core/error.hpp"
#include "modelling/sketch/free_nodes.hpp"
#include "modelling/sketch/polyline.hpp"
#include "modelling/tolerance_grid.hpp"

namespace airclay {
namespace {

// Moves the polyline's ends onto `start` and `end`, the change fading out smoothly (zero slope at
// both ends of the fade, so the curve's direction at a node is its own) over up to `reach` mm.
std::vector<glm::dvec3> bend_ends(std::vector<glm::dvec3> points, const glm::dvec3& start, const glm::dvec3& end, double reach) {
  const double length = polyline_length(points);
  const double r = std::max(1e-9, std::min(reach, length / 2));
  const glm::dvec3 d0 = start - points.front(), d1 = end - points.back();
  auto fade = [r](double s) {
    const double x = std::clamp(s / r, 0.0, 1.0);
    return 1 - x * x * (3 - 2 * x);
  };
  double along = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) along += glm::length(points[i] - points[i - 1]);
    points[i] += fade(along) * d0 + fade(length - along) * d1;
  }
  points.front() = start;
  points.back() = end;
  return points;
}

// A new curve's first and last `reach` mm are replaced by the quadratic Bezier from its node to
// its point at reach, leaving along its direction there. A hand's wobble near a stroke's end (and
// the fit's end, steadied by nothing beyond it) made curves that meet at a node with many others
// (a pole) cross each other beside it, unseen (within the snap of the node): the surface folded.
void tidy_ends(std::vector<glm::dvec3>& points, double reach) {
  for (int side = 0; side < 2; ++side) {
    if (polyline_length(points) > 4 * reach) {
      const glm::dvec3 n = points.front(), p = polyline_point(points, reach), q = polyline_point(points, reach + 2);
      const glm::dvec3 c = p - glm::normalize(q - p) * (0.5 * glm::length(p - n));
      double along = 0;
      for (std::size_t i = 1; i < points.size(); ++i) {
        along += glm::length(points[i] - points[i - 1]);
        if (along >= reach) break;
        const double t = along / reach;
        points[i] = (1 - t) * (1 - t) * n + 2 * t * (1 - t) * c + t * t * p;
      }
    }
    std::reverse(points.begin(), points.end());
  }
}

// Where a stroke meets the network: a node, a point on a curve, or nothing (a new node).
struct Attachment {
  double along = 0;  // on the stroke
  int node = -1;
  int curve = -1;
  double curve_along = 0;
  double miss = 0;  // how far the stroke passes from the curve there (a crossing's)
  bool crossing = false;
  glm::dvec3 curve_point{0.0};  // a crossing's nearest point on the curve
  int self = -1;                // where the stroke crosses itself: both passes share this number
};

// A crossing this near a free node takes it (a split there would leave a curve too short to have
// a direction); the curves' points are 2 mm apart.
constexpr double kAtAFreeNodeMm = 2.0;

// A run of stroke points is a crossing only where it comes nearer the curve than this part of the
// snap distance: a ring between two meridians near a pole runs for a while just inside the snap of
// both without crossing either, while a hand's wobble of 2 mm leaves real crossings 5-6 mm apart.
constexpr double kCrossingDepth = 0.75;

// The node moves and the curves' ends there bend to follow.
void move_node_bending(CurveNetwork& network, int node, const glm::dvec3& to, double snap) {
  const std::vector<int> at = network.curves_at(node);
  std::vector<std::vector<glm::dvec3>> bent;
  for (int c : at) {
    const NetworkCurve& curve = network.curve(c);
    bent.push_back(bend_ends(curve.points, curve.from == node ? to : curve.points.front(), curve.to == node ? to : curve.points.back(), 4 * snap));
  }
  network.move_node(node, to);
  for (std::size_t k = 0; k < at.size(); ++k) network.set_points(at[k], std::move(bent[k]));
}

// A stroke's end joining a node pulls it toward itself: the node goes to the mean of the ends that
// met there (the curves already there bend to follow), so a corner drawn a little off each time
// lands near where it was meant, not where the first stroke happened to end. An end within a
// millimetre (the fit's tolerance) leaves the node alone.
void settle_node(CurveNetwork& network, int node, const glm::dvec3& end, double snap) {
  const std::size_t curves = network.curves_at(node).size();
  const glm::dvec3 p = network.nodes()[std::size_t(node)];
  if (curves == 0 || glm::length(end - p) < 1.0) return;  // within the fit's tolerance: leave it be
  move_node_bending(network, node, p + (end - p) / double(curves + 1), snap);
}

// Where the stroke crosses a curve (or a free node on it) the node goes to the middle between the
// two, where it passes a dangling end (a T-junction drawn before the curve it stops at) the end
// comes onto the stroke, and a node where k curves pass already moves 1/(k+1) of the way: each is
// where the same strokes drawn in another order put it.
void settle_crossings(CurveNetwork& network, const std::vector<Attachment>& attachments, const std::vector<std::size_t>& through,
                      const std::vector<bool>& was_free, const std::vector<glm::dvec3>& stroke, double snap) {
  for (std::size_t k = 0; k < attachments.size(); ++k) {
    const Attachment& a = attachments[k];
    if (!a.crossing || a.node < 0) continue;
    const glm::dvec3 on_stroke = polyline_point(stroke, a.along), p = network.nodes()[std::size_t(a.node)];
    if (a.curve >= 0) move_node_bending(network, a.node, 0.5 * (p + on_stroke), snap);
    else if (was_free[k]) move_node_bending(network, a.node, 0.5 * (a.curve_point + on_stroke), snap);
    else if (through[k] == 1) move_node_bending(network, a.node, on_stroke, snap);
    else move_node_bending(network, a.node, p + (on_stroke - p) / (std::ceil(double(through[k]) / 2) + 1), snap);
  }
}

int nearest_node(const CurveNetwork& network, const glm::dvec3& p, double within, double snap_for_free = -1) {
  int best = -1;
  double best_distance = within;
  for (std::size_t n = 0; n < network.nodes().size(); ++n) {
    const double d = glm::length(network.nodes()[n] - p);
    if (d < best_distance && !(snap_for_free > 0 && is_free_node(network, int(n), snap_for_free))) best_distance = d, best = int(n);
  }
  return best;
}

// The stroke's end at `p`: a node within snap, else a curve within snap, else free.
Attachment attach_end(const CurveNetwork& network, const glm::dvec3& p, double along, double snap) {
  Attachment a{along};
  if ((a.node = nearest_node(network, p, snap, snap)) >= 0) return a;  // a free node is only the curve through it
  double best = snap;
  for (std::size_t c = 0; c < network.curves().size(); ++c) {
    if (!polyline_bounds(network.curves()[c].points).near(p, best)) continue;
    const PolylineProjection q = project_to_polyline(network.curves()[c].points, p);
    if (q.distance < best) best = q.distance, a.curve = int(c), a.curve_along = q.along;
  }
  return a;
}

// An end that met a node or a curve is cut where the stroke comes nearest it within twice the snap
// distance of that end: a stroke drawn past the curve it ends on loses the overshoot (bent back, it
// would hook), and the node on the curve goes where the stroke crosses it, not below its tip.
void trim_to_contact(const CurveNetwork& network, const std::vector<glm::dvec3>& stroke, Attachment& a, bool at_start, double snap) {
  if (a.node < 0 && a.curve < 0) return;
  double along = 0, best = std::numeric_limits<double>::infinity();
  const double length = polyline_length(stroke);
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    if (i > 0) along += glm::length(stroke[i] - stroke[i - 1]);
    if (at_start ? along > 2 * snap : along < length - 2 * snap) continue;
    double d = 0, curve_along = 0;
    if (a.node >= 0) {
      d = glm::length(stroke[i] - network.nodes()[std::size_t(a.node)]);
    } else {
      const PolylineProjection q = project_to_polyline(network.curve(a.curve).points, stroke[i]);
      d = q.distance, curve_along = q.along;
    }
    if (d < best - 1e-9) {
      best = d;
      a.along = along;
      if (a.node < 0) a.curve_along = curve_along;
    }
  }
}

// A point on curve c becomes a node there, or the end node when that is within snap.
Attachment on_curve(const CurveNetwork& network, int c, double curve_along, double stroke_along, double snap) {
  const NetworkCurve& curve = network.curve(c);
  const double length = polyline_length(curve.points);
  // A free node is taken only where the stroke meets the curve at it (it then moves there).
  const double from_snap = is_free_node(network, curve.from, snap) ? kAtAFreeNodeMm : snap;
  const double to_snap = is_free_node(network, curve.to, snap) ? kAtAFreeNodeMm : snap;
  if (curve_along < from_snap) return {stroke_along, curve.from};
  if (curve_along > length - to_snap) return {stroke_along, curve.to};
  return {stroke_along, -1, c, curve_along};
}

// Where the stroke passes nearest the curve around its point i, between its points: each of the
// two projected onto the other a few times. The stroke's points are a couple of millimetres apart,
// as are curves drawn near each other (meridians near a pole), so the points alone would misplace
// and merge their crossings.
void refine_crossing(const std::vector<glm::dvec3>& stroke, const std::vector<double>& along, std::size_t i,
                     const std::vector<glm::dvec3>& curve, PolylineProjection& on_curve_point, double& stroke_along, double& miss) {
  const std::size_t lo = i > 0 ? i - 1 : 0, hi = std::min(stroke.size() - 1, i + 1);
  const std::vector<glm::dvec3> window(stroke.begin() + long(lo), stroke.begin() + long(hi) + 1);
  if (window.size() < 2) return;
  for (int step = 0; step < 4; ++step) {
    const PolylineProjection s = project_to_polyline(window, on_curve_point.point);
    const PolylineProjection q = project_to_polyline(curve, s.point);
    if (q.distance > miss + 1e-12) break;
    on_curve_point = q, stroke_along = along[lo] + s.along, miss = q.distance;
  }
}

// The stroke's crossings with the curves: the closest point of each run of stroke points nearer
// than snap to a curve. A run that reaches into either end's snap distance is that end meeting the
// curve (a T-junction, drawn a little short of the curve or past it), which the end's own snap
// makes one node of: it is no crossing, or the curve would get two nodes a few millimetres apart.
// Nor is a run that comes no nearer than kCrossingDepth of the snap distance.
std::vector<Attachment> crossings(const CurveNetwork& network, const std::vector<glm::dvec3>& stroke, double snap, bool closed) {
  const std::vector<double> along = polyline_alongs(stroke);
  const double length = along.back();
  const PolylineBounds stroke_bounds = polyline_bounds(stroke);
  std::vector<Attachment> out;
  for (std::size_t c = 0; c < network.curves().size(); ++c) {
    const auto& points = network.curves()[c].points;
    const PolylineBounds bounds = polyline_bounds(points);
    if (!bounds.near(stroke_bounds, snap)) continue;
    double best = std::numeric_limits<double>::infinity();
    PolylineProjection best_q;
    double best_along = 0;
    std::size_t best_i = 0;
    bool at_an_end = false;
    auto close_run = [&] {
      if (std::isfinite(best) && !at_an_end) refine_crossing(stroke, along, best_i, points, best_q, best_along, best);
      if (best < kCrossingDepth * snap && !at_an_end) {
        out.push_back(on_curve(network, int(c), best_q.along, best_along, snap));
        out.back().miss = best;
        out.back().crossing = true;
        out.back().curve_point = best_q.point;
      }
      best = std::numeric_limits<double>::infinity();
      at_an_end = false;
    };
    std::vector<PolylineProjection> projected(stroke.size());
    std::size_t first = 0;  // a closed stroke's runs go round its seam: they start after a point far from the curve
    for (std::size_t i = 0; i < stroke.size(); ++i) {
      projected[i] = bounds.near(stroke[i], snap) ? project_to_polyline(points, stroke[i]) : PolylineProjection{0, snap, {}};
      if (closed && projected[i].distance >= snap && projected[first].distance < snap) first = i;
    }
    if (closed && projected[first].distance < snap) continue;  // all of the loop along the curve: no crossing
    for (std::size_t k = 0; k < stroke.size(); ++k) {
      const std::size_t i = (first + k) % stroke.size();
      const PolylineProjection& q = projected[i];
      if (q.distance < snap) {
        at_an_end = at_an_end || (!closed && (along[i] < snap || along[i] > length - snap));
        if (q.distance < best) best = q.distance, best_q = q, best_along = along[i], best_i = i;
      } else {
        close_run();
      }
    }
    close_run();
  }
  return out;
}

// Near pairs of points one stroke may have before it is refused (see self_crossings).
constexpr std::size_t kMaxSelfCrossingPairs = 4'000'000;

// Where the stroke crosses itself (a figure eight, a star drawn in one go): pairs of its points
// nearer than half the snap distance that lie more than four snap distances apart along it (round
// a loop's seam too), the nearest pair of each such meeting. Both passes become one node.
std::vector<std::pair<double, double>> self_crossings(const std::vector<glm::dvec3>& stroke, double snap, bool closed) {
  const std::vector<double> along = polyline_alongs(stroke);
  const double length = along.back();
  struct Candidate {
    double distance;
    std::size_t i, j;
  };
  std::vector<Candidate> candidates;
  // Pairs within snap / 2 found through cells that wide: each point meets only its neighbours' points,
  // also when the stroke runs along an axis (a sweep along x met every point of a stroke along z).
  const double cell = snap / 2;
  std::unordered_map<GridCell, std::vector<std::size_t>, GridCellHash> cells;
  auto cell_of = [&](const glm::dvec3& p) { return grid_cell(Vec3(p.x, p.y, p.z), cell); };
  for (std::size_t i = 0; i < stroke.size(); ++i) cells[cell_of(stroke[i])].push_back(i);
  for (std::size_t j = 0; j < stroke.size(); ++j)
    for_each_neighbour_cell(cell_of(stroke[j]), [&](const GridCell& c) {
      const auto found = cells.find(c);
      if (found == cells.end()) return;
      for (std::size_t i : found->second) {
        if (i >= j) continue;
        const double apart = along[j] - along[i];
        if (apart <= 4 * snap || (closed && length - apart <= 4 * snap)) continue;
        const double d = glm::length(stroke[j] - stroke[i]);
        if (d < snap / 2) candidates.push_back({d, i, j});
      }
      // A stroke wound round one small place thousands of times: refused, not searched for hours.
      if (candidates.size() > kMaxSelfCrossingPairs)
        throw InputError("a stroke passes near itself more than " + std::to_string(kMaxSelfCrossingPairs) +
                         " times (drawn over and over in one place)");
    });
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.distance < b.distance || (a.distance == b.distance && std::make_pair(a.i, a.j) < std::make_pair(b.i, b.j));
  });
  // The nearest pair of each meeting, the others within 2 snap along both passes of it dropped; the
  // kept ones in cells 2 snap wide on the (along i, along j) plane, so each check looks at nine cells.
  std::vector<std::pair<double, double>> out;
  std::unordered_map<GridCell, std::vector<std::size_t>, GridCellHash> kept;
  auto plane_cell = [&](double a, double b) { return grid_cell(Vec3(a, b, 0), 2 * snap); };
  for (const Candidate& c : candidates) {
    const double a = along[c.i], b = along[c.j];
    const GridCell at = plane_cell(a, b);
    bool known = false;
    for (std::int64_t dx = -1; dx <= 1 && !known; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && !known; ++dy)
        if (const auto found = kept.find(GridCell{at[0] + dx, at[1] + dy, at[2]}); found != kept.end())
          for (std::size_t k : found->second)
            known = known || (std::abs(out[k].first - a) < 2 * snap && std::abs(out[k].second - b) < 2 * snap);
    if (known) continue;
    kept[at].push_back(out.size());
    out.push_back({a, b});
  }
  return out;
}

// A piece of a stroke as curves: one, or where it comes back to its node (the loop of a figure
// eight) or joins two nodes another piece joins already (a star's tip beside its inner side) cut
// by free nodes (at its thirds; or the longer of the two at its middle) so that no face has fewer
// than three sides.
void add_piece(CurveNetwork& network, int from, int to, std::vector<glm::dvec3> piece, bool sharp, std::size_t first_piece) {
  const double length = polyline_length(piece);
  int joined = -1;  // among the stroke's own pieces (two strokes drawn between the same ends are the user's lens)
  for (std::size_t c = first_piece; c < network.curves().size(); ++c) {
    const NetworkCurve& curve = network.curves()[c];
    if ((curve.from == from && curve.to == to) || (curve.from == to && curve.to == from)) joined = int(c);
  }
  std::vector<double> cuts;
  if (from == to) cuts = {length / 3, 2 * length / 3};
  else if (joined >= 0 && network.length(joined) <= length) cuts = {length / 2};
  else if (joined >= 0) network.split_curve(joined, network.length(joined) / 2);  // the longer of the two is cut
  int at = from;
  double done = 0;
  for (double cut : cuts) {
    const int node = network.add_node(polyline_point(piece, cut));
    network.add_curve(at, node, polyline_part(piece, done, cut), sharp);
    at = node, done = cut;
  }
  network.add_curve(at, to, cuts.empty() ? std::move(piece) : polyline_part(piece, done, length), sharp);
}

// Splits the curves the attachments lie on (each curve from its far end back, so the earlier
// alongs stay valid) and gives every attachment a node; the two passes of a self-crossing one
// between them.
void resolve(CurveNetwork& network, std::vector<Attachment>& attachments, const std::vector<glm::dvec3>& stroke) {
  std::vector<Attachment*> on_curves;
  for (Attachment& a : attachments)
    if (a.node < 0 && a.curve >= 0) on_curves.push_back(&a);
  std::sort(on_curves.begin(), on_curves.end(), [](const Attachment* a, const Attachment* b) {
    return a->curve != b->curve ? a->curve < b->curve : a->curve_along > b->curve_along;
  });
  for (Attachment* a : on_curves) a->node = network.split_curve(a->curve, a->curve_along);
  for (Attachment& a : attachments) {
    if (a.node >= 0 || a.self < 0) continue;
    Attachment* twin = nullptr;
    for (Attachment& b : attachments)
      if (&b != &a && b.self == a.self) twin = &b;
    if (!twin) continue;
    a.node = twin->node = network.add_node(0.5 * (polyline_point(stroke, a.along) + polyline_point(stroke, twin->along)));
  }
  for (Attachment& a : attachments)
    if (a.node < 0) a.node = network.add_node(polyline_point(stroke, a.along));
}

bool lies_on_plane(const std::vector<glm::dvec3>& points, const SymmetryPlane& plane, double within) {
  for (const glm::dvec3& p : points)
    if (std::abs(glm::dot(p - plane.point, plane.normal)) > within) return false;
  return true;
}

bool mirrors_itself(const std::vector<glm::dvec3>& points, const SymmetryPlane& plane, double within) {
  for (const glm::dvec3& p : points)
    if (project_to_polyline(points, plane.mirror(p)).distance > within) return false;
  return true;
}

// Redraws part of a curve when the stroke runs along it from one of its points to another.
int try_oversketch(CurveNetwork& network, const std::vector<glm::dvec3>& stroke, double snap) {
  const double stroke_length = polyline_length(stroke);
  for (std::size_t c = 0; c < network.curves().size(); ++c) {
    const auto& points = network.curves()[c].points;
    const PolylineBounds bounds = polyline_bounds(points);
    if (!bounds.near(stroke.front(), snap) || !bounds.near(stroke.back(), snap)) continue;
    const PolylineProjection a = project_to_polyline(points, stroke.front()), b = project_to_polyline(points, stroke.back());
    if (a.distance > snap || b.distance > snap || std::abs(a.along - b.along) < 2 * snap) continue;
    // A stroke from one end of a curve to the other is a second curve between its nodes (a globe's
    // next meridian, 30 degrees over) unless it hugs the first; a redrawn part may bulge more.
    const double length = polyline_length(points);
    const bool whole = std::min(a.along, b.along) < snap && std::max(a.along, b.along) > length - snap;
    const double along_limit = whole ? std::max(snap, 0.05 * stroke_length) : std::max(3 * snap, 0.2 * stroke_length);
    bool alongside = true;
    for (const glm::dvec3& p : stroke) alongside = alongside && project_to_polyline(points, p).distance < along_limit;
    if (!alongside) continue;
    std::vector<glm::dvec3> middle = stroke;
    double from = a.along, to = b.along;
    if (from > to) std::swap(from, to), std::reverse(middle.begin(), middle.end());
    middle = bend_ends(middle, polyline_point(points, from), polyline_point(points, to), 4 * snap);
    std::vector<glm::dvec3> redrawn = from > 1e-9 ? polyline_part(points, 0, from) : std::vector<glm::dvec3>{};
    if (!redrawn.empty()) redrawn.pop_back();
    redrawn.insert(redrawn.end(), middle.begin(), middle.end());
    if (to < length - 1e-9) {
      const std::vector<glm::dvec3> rest = polyline_part(points, to, length);
      redrawn.insert(redrawn.end(), rest.begin() + 1, rest.end());
    }
    network.set_points(int(c), std::move(redrawn));
    return int(c);
  }
  return -1;
}

// A loop drawn past its start overlaps itself: each end is cut at the foot of the other end on it
// (within twice the snap distance of the end), so the loop closes without a hook at its seam and
// its points go round in order (a crossing near the seam stays one run of points).
std::vector<glm::dvec3> close_loop(std::vector<glm::dvec3> stroke, double snap) {
  for (int pass = 0; pass < 2; ++pass) {
    const double length = polyline_length(stroke);
    if (length > 4 * snap) {
      const std::vector<glm::dvec3> tail = polyline_part(stroke, length - 2 * snap, length);
      const PolylineProjection foot = project_to_polyline(tail, stroke.front());
      const double cut = length - 2 * snap + foot.along;
      if (cut < length - 1e-6) stroke = polyline_part(stroke, 0, cut);
    }
    std::reverse(stroke.begin(), stroke.end());  // the other end next, and back the way it was drawn after two
  }
  return stroke;
}

bool same_place(const Attachment& a, const Attachment& b, double snap) {
  if (a.node >= 0 || b.node >= 0) return a.node == b.node;
  return a.curve >= 0 && a.curve == b.curve && std::abs(a.curve_along - b.curve_along) < snap;
}

StrokeEdit add_fitted(CurveNetwork& network, std::vector<glm::dvec3> stroke, bool sharp, const SketchOptions& options) {
  const double snap = options.snap_mm;
  double length = polyline_length(stroke);
  const bool closed = is_closed_stroke(stroke, snap);
  if (closed) stroke = close_loop(stroke, snap), length = polyline_length(stroke);
  StrokeEdit edit;
  const std::size_t curves_before = network.curves().size();
  if (!closed && (edit.redrawn = try_oversketch(network, stroke, snap)) >= 0) return edit;

  auto by_along = [](const Attachment& a, const Attachment& b) { return a.along < b.along; };
  std::vector<Attachment> attachments = crossings(network, stroke, snap, closed);
  std::sort(attachments.begin(), attachments.end(), by_along);
  if (closed) {
    // A loop may start anywhere: it is turned to start at its first crossing, and a crossing that
    // its start and end split in two is one.
    if (attachments.size() >= 2 && attachments.front().along + length - attachments.back().along < 2 * snap &&
        same_place(attachments.front(), attachments.back(), snap))
      attachments.pop_back();
    if (!attachments.empty() && attachments.front().along > 0) {
      const double a0 = attachments.front().along;
      std::vector<glm::dvec3> turned = polyline_part(stroke, a0, length);
      const std::vector<glm::dvec3> rest = polyline_part(stroke, 0, a0);
      turned.insert(turned.end(), rest.begin() + 1, rest.end());
      stroke = std::move(turned);
      length = polyline_length(stroke);
      for (Attachment& a : attachments) a.along -= a0;
    }
    if (attachments.empty()) attachments.push_back({0.0});
  } else {
    Attachment start = attach_end(network, stroke.front(), 0, snap);
    trim_to_contact(network, stroke, start, true, snap);
    if (start.node >= 0) settle_node(network, start.node, polyline_point(stroke, start.along), snap);
    if (start.node < 0 && start.curve >= 0) start = on_curve(network, start.curve, start.curve_along, start.along, snap);
    attachments.push_back(start);
    Attachment end = attach_end(network, stroke.back(), length, snap);
    trim_to_contact(network, stroke, end, false, snap);
    if (end.node >= 0 && end.node != start.node) settle_node(network, end.node, polyline_point(stroke, end.along), snap);
    if (end.node < 0 && end.curve >= 0) end = on_curve(network, end.curve, end.curve_along, end.along, snap);
    attachments.push_back(end);
  }
  int self = 0;
  for (const auto& [a, b] : self_crossings(stroke, snap, closed)) {
    attachments.push_back(Attachment{a, -1, -1, 0, 0, false, glm::dvec3(0.0), self});
    attachments.push_back(Attachment{b, -1, -1, 0, 0, false, glm::dvec3(0.0), self++});
  }
  std::sort(attachments.begin(), attachments.end(), by_along);
  // Attachments closer along the stroke than half the snap distance are one, unless the stroke
  // crosses two curves (not two pieces of one) each nearer than half the way between the
  // crossings: curves drawn close on purpose (meridians near a pole) keep a node each.
  auto distinct = [&](const Attachment& a, const Attachment& b) {
    if (a.curve < 0 || b.curve < 0 || a.curve == b.curve || std::max(a.miss, b.miss) >= (b.along - a.along) / 2) return false;
    // Two pieces of one line (running on into each other at a node) are the same crossing.
    const NetworkCurve &p = network.curve(a.curve), &q = network.curve(b.curve);
    for (int n : {p.from, p.to})
      if ((n == q.from || n == q.to) && runs_on(p, q, n)) return false;
    return true;
  };
  // A node wins over a point on a curve, but a free node loses to a crossing: the curve past a free
  // node passes the stroke there too, where it really crosses.
  auto wins = [&](const Attachment& x, const Attachment& over) {
    if (x.node >= 0 && over.node < 0) return !(over.curve >= 0 && is_free_node(network, x.node, snap));
    return x.curve >= 0 && over.node >= 0 && is_free_node(network, over.node, snap);
  };
  std::vector<Attachment> merged;
  for (const Attachment& a : attachments) {
    if (!merged.empty() && a.along - merged.back().along < snap / 2 && !distinct(merged.back(), a)) {
      if (wins(a, merged.back())) merged.back() = a;
      continue;
    }
    merged.push_back(a);
  }
  // A self-crossing merged into another meeting on one of its passes is none: its other pass goes.
  std::map<int, int> passes;
  for (const Attachment& a : merged)
    if (a.self >= 0 && a.node < 0 && a.curve < 0) ++passes[a.self];
  merged.erase(std::remove_if(merged.begin(), merged.end(),
                              [&](const Attachment& a) { return a.self >= 0 && a.node < 0 && a.curve < 0 && passes[a.self] < 2; }),
               merged.end());
  if (closed) {
    // A loop gets at least four nodes (its cap is then a four-sided face): free ones in the longest gaps.
    while (merged.size() < 4) {
      std::size_t widest = 0;
      double gap = -1;
      for (std::size_t k = 0; k < merged.size(); ++k) {
        const double next = k + 1 < merged.size() ? merged[k + 1].along : merged[0].along + length;
        if (next - merged[k].along > gap) gap = next - merged[k].along, widest = k;
      }
      merged.push_back(Attachment{std::fmod(merged[widest].along + gap / 2, length)});
      std::sort(merged.begin(), merged.end(), by_along);
    }
  }
  std::vector<std::size_t> through;  // the curve ends at each attachment's node before the stroke
  std::vector<bool> was_free;
  for (const Attachment& a : merged) {
    through.push_back(a.node >= 0 ? network.curves_at(a.node).size() : 0);
    was_free.push_back(a.node >= 0 && is_free_node(network, a.node, snap));
  }
  resolve(network, merged, stroke);
  settle_crossings(network, merged, through, was_free, stroke, snap);
  if (closed) merged.push_back({length, merged.front().node});
  const std::size_t first_piece = network.curves().size();
  for (std::size_t k = 0; k + 1 < merged.size(); ++k) {
    const Attachment &a = merged[k], &b = merged[k + 1];
    if (b.along - a.along < 1e-9 || (a.node == b.node && b.along - a.along < 4 * snap)) continue;
    std::vector<glm::dvec3> piece = polyline_part(stroke, a.along, b.along);
    piece = bend_ends(std::move(piece), network.nodes()[std::size_t(a.node)], network.nodes()[std::size_t(b.node)], 4 * snap);
    tidy_ends(piece, 1.5 * snap);
    add_piece(network, a.node, b.node, std::move(piece), sharp, first_piece);
  }
  settle_free_nodes(network, snap);
  edit.added = int(network.curves().size()) - int(curves_before);
  return edit;
}

std::vector<glm::dvec3> fitted_polyline(const std::vector<glm::dvec3>& stroke, const SketchOptions& options) {
  const StrokeFit fit = fit_stroke(stroke, options.fit);
  const int count = std::max(2, int(std::ceil(fit.length_mm / options.curve_spacing_mm)) + 1);
  return fit.curve.sample(count);
}

}  // namespace

bool is_closed_stroke(const std::vector<glm::dvec3>& points, double snap_mm) {
  return glm::length(points.front() - points.back()) < snap_mm && polyline_length(points) > 4 * snap_mm;
}

StrokeEdit add_stroke(CurveNetwork& network, const std::vector<glm::dvec3>& stroke, bool sharp, const SketchOptions& options) {
  const std::vector<glm::dvec3> polyline = fitted_polyline(stroke, options);
  StrokeEdit edit = add_fitted(network, polyline, sharp, options);
  const auto& plane = network.symmetry();
  if (!plane || lies_on_plane(polyline, *plane, options.snap_mm) || mirrors_itself(polyline, *plane, options.snap_mm)) return edit;
  std::vector<glm::dvec3> mirrored;
  for (const glm::dvec3& p : polyline) mirrored.push_back(plane->mirror(p));
  const StrokeEdit mirror = add_fitted(network, mirrored, sharp, options);
  edit.added += mirror.added;
  return edit;
}

int add_exact_curve(CurveNetwork& network, std::vector<glm::dvec3> points, bool sharp, double snap_mm) {
  if (points.size() < 2) throw InputError("a curve needs at least two points");
  int from = nearest_node(network, points.front(), snap_mm);
  if (from < 0) from = network.add_node(points.front());
  int to = nearest_node(network, points.back(), snap_mm);
  if (to < 0) to = network.add_node(points.back());
  return network.add_curve(from, to, std::move(points), sharp);
}

void delete_curve(CurveNetwork& network, int curve) {
  const NetworkCurve removed = network.curve(curve);
  const glm::dvec3 ends[2] = {network.nodes()[std::size_t(removed.from)], network.nodes()[std::size_t(removed.to)]};
  network.remove_curve(curve);
  for (const glm::dvec3& p : ends) {
    const auto it = std::find(network.nodes().begin(), network.nodes().end(), p);
    if (it != network.nodes().end()) network.dissolve_node(int(it - network.nodes().begin()));
  }
}

}  // namespace airclay
