#include "modelling/sketch/triquadrify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace airclay {
namespace {

constexpr double kInvalid = std::numeric_limits<double>::infinity();
// Each triangle costs more than any convex quad's angles can (4 (pi/2)^2 < 10), so a face takes as
// few triangles as its parity and its shape allow.
constexpr double kTriangleCost = 10;
// A straight corner (a T where a curve ends on another) fills well; a reflex one folds the patch.
constexpr double kMinAngle = 5 * M_PI / 180, kMaxAngle = 190 * M_PI / 180;
constexpr double kReflex = 200 * M_PI / 180;
// A face folded more than this is not cut: a straight chord would run off it, through the shape
// (a box missing an edge has two faces bent at right angles).
constexpr double kMostFold = 0.15;
constexpr int kMostSides = 24;  // beyond, the caller's fallback (a centre) serves

double cross(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Do segments pq and rs cross at a point inside both?
bool cross_properly(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r, const glm::dvec2& s) {
  const double d1 = cross(q - p, r - p), d2 = cross(q - p, s - p), d3 = cross(s - r, p - r), d4 = cross(s - r, q - r);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// The face's outline (every side thinned to 32 segments at most) crosses itself nowhere.
bool simple(const std::vector<std::vector<glm::dvec2>>& sides) {
  std::vector<glm::dvec2> loop;
  for (const auto& side : sides) {
    const std::size_t stride = std::max<std::size_t>(1, (side.size() - 1) / 32);
    for (std::size_t s = 0; s + 1 < side.size(); s += stride) loop.push_back(side[s]);
  }
  const std::size_t n = loop.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 2; b < n; ++b) {
      if (a == 0 && b == n - 1) continue;  // neighbours across the start
      if (cross_properly(loop[a], loop[(a + 1) % n], loop[b], loop[(b + 1) % n])) return false;
    }
  return true;
}

// How far the face's outline strays from its plane (through its centroid, across its area vector),
// over the square root of its area: 0 when planar, about 0.3 for two squares folded at right angles
// along a missing curve. A face's bulge inside its outline (a cap on a sphere) does not count.
double fold(const std::vector<std::vector<glm::dvec3>>& sides, const glm::dvec3& centroid, const glm::dvec3& area) {
  const glm::dvec3 normal = glm::normalize(area);
  double most = 0;
  for (const auto& side : sides)
    for (const glm::dvec3& p : side) most = std::max(most, std::abs(glm::dot(p - centroid, normal)));
  return most / std::sqrt(0.5 * glm::length(area));
}

// Does the face, seen along its normal, lie over a point of the network (off its outline, nearer
// its plane than half its size)? Then it wraps round something (a hole, a handle's foot) and a
// chord could cut across it.
bool covers(const std::vector<std::vector<glm::dvec2>>& sides, const std::vector<glm::dvec3>& points, const glm::dvec3& origin,
            const glm::dvec3& normal, const glm::dvec3& u, const glm::dvec3& v) {
  std::vector<glm::dvec2> loop;
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const auto& side : sides)
    for (std::size_t s = 0; s + 1 < side.size(); ++s) loop.push_back(side[s]), lo = glm::min(lo, side[s]), hi = glm::max(hi, side[s]);
  const double size = glm::length(hi - lo), margin = 0.01 * size;
  for (const glm::dvec3& p : points) {
    if (std::abs(glm::dot(p - origin, normal)) > 0.5 * size) continue;
    const glm::dvec2 q{glm::dot(p - origin, u), glm::dot(p - origin, v)};
    bool inside = false, near = false;
    for (std::size_t a = 0, b = loop.size() - 1; a < loop.size(); b = a++) {
      const glm::dvec2 e = loop[a] - loop[b];
      const double t = glm::dot(e, e) > 0 ? std::clamp(glm::dot(q - loop[b], e) / glm::dot(e, e), 0.0, 1.0) : 0.0;
      near = near || glm::length(q - (loop[b] + t * e)) < margin;
      if ((loop[a].y > q.y) != (loop[b].y > q.y) && q.x < loop[b].x + (q.y - loop[b].y) * e.x / e.y) inside = !inside;
    }
    if (inside && !near) return true;
  }
  return false;
}

class Cutter {
 public:
  Cutter(const std::vector<std::vector<glm::dvec2>>& sides) : sides_(sides), k_(int(sides.size())) {
    for (const auto& side : sides_) corners_.push_back(side.front());
  }

  double best(int i, int j) {
    if (j - i < 2) return 0;
    const auto key = std::make_pair(i, j);
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second.cost;
    Choice choice;
    for (int a = i + 1; a < j; ++a) {
      const double triangle = piece_cost({i, a, j});
      if (triangle < kInvalid) consider(choice, triangle + best(i, a) + best(a, j), {i, a, j});
      for (int b = a + 1; b < j; ++b) {
        const double quad = piece_cost({i, a, b, j});
        if (quad < kInvalid) consider(choice, quad + best(i, a) + best(a, b) + best(b, j), {i, a, b, j});
      }
    }
    memo_[key] = choice;
    return choice.cost;
  }

  void collect(int i, int j, std::vector<std::vector<int>>& pieces) const {
    if (j - i < 2) return;
    const std::vector<int>& piece = memo_.at({i, j}).piece;
    pieces.push_back(piece);
    for (std::size_t k = 0; k + 1 < piece.size(); ++k) collect(piece[k], piece[k + 1], pieces);
  }

  // The inside of corner c of a piece runs counter-clockwise from the way to its next corner to
  // the way back to its previous one.
  double angle(int c, int next, int prev) const {
    const glm::dvec2 forward = leaving(c, next), back = leaving(c, prev);
    const double a = std::atan2(cross(forward, back), glm::dot(forward, back));
    return a < 0 ? a + 2 * M_PI : a;
  }

 private:
  struct Choice {
    double cost = kInvalid;
    std::vector<int> piece;
  };
  static void consider(Choice& choice, double cost, std::vector<int> piece) {
    if (cost < choice.cost) choice = {cost, std::move(piece)};
  }

  bool neighbours(int a, int b) const { return (a + 1) % k_ == b || (b + 1) % k_ == a; }

  // Leaving corner c towards the piece's corner `to`: along the side between them (a quarter of
  // the way along, past a stroke's last wobble), or along the chord.
  glm::dvec2 leaving(int c, int to) const {
    glm::dvec2 d;
    if ((c + 1) % k_ == to) {
      const auto& side = sides_[std::size_t(c)];
      d = side[std::max<std::size_t>(1, (side.size() - 1) / 4)] - corners_[std::size_t(c)];
    } else if ((to + 1) % k_ == c) {
      const auto& side = sides_[std::size_t(to)];
      d = side[side.size() - 1 - std::max<std::size_t>(1, (side.size() - 1) / 4)] - corners_[std::size_t(c)];
    } else {
      d = corners_[std::size_t(to)] - corners_[std::size_t(c)];
    }
    const double length = glm::length(d);
    return length > 0 ? d / length : d;
  }

  // A chord between two corners that are not neighbours crosses none of the face's sides.
  bool chord_inside(int a, int b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    if (const auto it = chords_.find(key); it != chords_.end()) return it->second;
    const glm::dvec2 p = corners_[std::size_t(a)], q = corners_[std::size_t(b)];
    bool inside = glm::length(q - p) > 0;
    for (const auto& side : sides_)
      for (std::size_t s = 0; inside && s + 1 < side.size(); ++s) inside = !cross_properly(p, q, side[s], side[s + 1]);
    return chords_[key] = inside;
  }

  double piece_cost(const std::vector<int>& piece) {
    const std::size_t n = piece.size();
    const double ideal = n == 3 ? M_PI / 3 : M_PI / 2;
    double cost = n == 3 ? kTriangleCost : 0;
    for (std::size_t k = 0; k < n; ++k) {
      const int c = piece[k], next = piece[(k + 1) % n], prev = piece[(k + n - 1) % n];
      if (!neighbours(c, next) && !chord_inside(c, next)) return kInvalid;
      const double a = angle(c, next, prev);
      if (a < kMinAngle || a > kMaxAngle) return kInvalid;
      cost += (a - ideal) * (a - ideal);
    }
    return cost;
  }

  const std::vector<std::vector<glm::dvec2>>& sides_;
  const int k_;
  std::vector<glm::dvec2> corners_;
  std::map<std::pair<int, int>, Choice> memo_;
  std::map<std::pair<int, int>, bool> chords_;
};

}  // namespace

std::optional<Triquadrified> triquadrify(const std::vector<std::vector<glm::dvec3>>& sides, const std::vector<glm::dvec3>& others) {
  const int k = int(sides.size());
  if (k < 3 || k > kMostSides) return std::nullopt;
  // Seen along the area vector (Newell's), the face runs counter-clockwise.
  glm::dvec3 area(0.0), origin(0.0);
  std::size_t count = 0;
  for (const auto& side : sides) {
    if (side.size() < 2) return std::nullopt;
    for (std::size_t s = 0; s + 1 < side.size(); ++s) area += glm::cross(side[s], side[s + 1]), origin += side[s], ++count;
  }
  if (glm::length(area) < 1e-12) return std::nullopt;
  origin /= double(count);
  const glm::dvec3 normal = glm::normalize(area);
  const glm::dvec3 u = glm::normalize(std::abs(normal.x) < 0.9 ? glm::cross(normal, glm::dvec3(1, 0, 0)) : glm::cross(normal, glm::dvec3(0, 1, 0)));
  const glm::dvec3 v = glm::cross(normal, u);
  std::vector<std::vector<glm::dvec2>> flat;
  for (const auto& side : sides) {
    std::vector<glm::dvec2> points;
    for (const glm::dvec3& p : side) points.push_back({glm::dot(p - origin, u), glm::dot(p - origin, v)});
    flat.push_back(std::move(points));
  }
  Cutter cutter(flat);
  if (!(cutter.best(0, k - 1) < kInvalid)) return std::nullopt;
  Triquadrified out;
  cutter.collect(0, k - 1, out.pieces);
  // Cut only a face that is a simple polygon as seen: one that wraps round (a band between two
  // holes on a handle's foot) overlaps itself there, and its chords would cross the surface.
  if (out.pieces.size() > 1 && (fold(sides, origin, area) > kMostFold || !simple(flat) || covers(flat, others, origin, normal, u, v)))
    return std::nullopt;
  for (int c = 0; c < k; ++c) out.reflex.push_back(cutter.angle(c, (c + 1) % k, (c + k - 1) % k) > kReflex);
  return out;
}

}  // namespace airclay
