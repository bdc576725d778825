#include "input/pen/pen_tip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace airclay {

double PenGeometry::cumulative(int led) const {
  double l = 0;
  for (int k = 1; k <= led; ++k) l += spacing[std::size_t(k)];
  return l;
}

glm::dvec3 PenGeometry::led_position(int led, const glm::dvec3& tip, const glm::dvec3& axis) const {
  return tip + axis * (spacing[0] + tip_extension + cumulative(led));
}

std::optional<TipEstimate> estimate_tip(const std::vector<VisibleLed>& leds, const PenGeometry& pen) {
  TipEstimate e;
  for (const VisibleLed& l : leds) e.visible[std::size_t(l.led)] = true;
  if (std::count(e.visible.begin(), e.visible.end(), true) < 2 || leds.size() < 2) return std::nullopt;
  // C: the visible LEDs' mean distance from LED 1 (2.5); C': their mean position (2.6).
  double c = 0;
  glm::dvec3 centroid(0.0);
  for (const VisibleLed& l : leds) c += pen.cumulative(l.led), centroid += l.position;
  c /= double(leds.size());
  centroid /= double(leds.size());
  // The least-squares line p_i = C' + v (l_i - C): v = sum (l_i - C)(p_i - C') / sum (l_i - C)^2,
  // oriented from LED 1 toward LED 4 by the known distances themselves.
  glm::dvec3 v(0.0);
  double s = 0;
  for (const VisibleLed& l : leds) {
    const double dl = pen.cumulative(l.led) - c;
    v += dl * (l.position - centroid);
    s += dl * dl;
  }
  if (s <= 0 || glm::length(v) <= 0) return std::nullopt;
  e.axis = glm::normalize(v);
  // (2.7): from the centroid back along the axis by C plus the tip's distance before LED 1.
  e.tip = centroid - e.axis * (c + pen.spacing[0] + pen.tip_extension);
  e.centroid = centroid, e.lever_mm = c + pen.spacing[0] + pen.tip_extension, e.spread_mm2 = s;
  double sq = 0;
  for (const VisibleLed& l : leds) sq += std::pow(glm::length(glm::cross(l.position - centroid, e.axis)), 2);
  e.rms_line_distance = std::sqrt(sq / double(leds.size()));
  return e;
}

std::optional<std::vector<VisibleLed>> identify_leds(const std::vector<glm::dvec3>& points, const PenGeometry& pen,
                                                      const std::optional<glm::dvec3>& prior_axis, double tolerance_mm,
                                                      double margin_mm) {
  const std::size_t k = points.size();
  if (k < 2 || k > 4) return std::nullopt;
  // The points' line: through their mean along their widest spread (the farthest pair is enough for
  // 2-4 nearly collinear points), the points ordered along it.
  std::size_t a = 0, b = 1;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j)
      if (glm::length(points[i] - points[j]) > glm::length(points[a] - points[b])) a = i, b = j;
  glm::dvec3 line = glm::normalize(points[b] - points[a]);
  if (prior_axis && glm::dot(line, *prior_axis) < 0) line = -line;
  std::vector<std::size_t> order(k);
  for (std::size_t i = 0; i < k; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return glm::dot(points[i], line) < glm::dot(points[j], line); });
  std::vector<double> along;
  for (std::size_t i : order) along.push_back(glm::dot(points[i] - points[order[0]], line));

  // Every increasing choice of k LEDs, read forward (the line points from LED 1 to 4) or backward.
  double best = std::numeric_limits<double>::infinity(), second = best;
  std::vector<int> best_leds;
  for (int mask = 0; mask < 16; ++mask) {
    std::vector<int> leds;
    for (int led = 0; led < 4; ++led)
      if (mask & (1 << led)) leds.push_back(led);
    if (leds.size() != k) continue;
    for (int backward = 0; backward < 2; ++backward) {
      if (prior_axis && backward) continue;  // the prior already points the line from LED 1 to 4
      std::vector<int> assigned = leds;
      if (backward) std::reverse(assigned.begin(), assigned.end());
      double worst = 0;
      for (std::size_t i = 1; i < k; ++i) {
        const double expected = std::abs(pen.cumulative(assigned[i]) - pen.cumulative(assigned[0]));
        worst = std::max(worst, std::abs(along[i] - expected));
      }
      if (worst < best) second = best, best = worst, best_leds = assigned;
      else if (worst < second) second = worst;
    }
  }
  // Two LEDs without a prior read the same either way round: no answer.
  if (!(best <= tolerance_mm) || (k == 2 && !prior_axis)) return std::nullopt;
  if (second <= tolerance_mm && second - best < margin_mm) return std::nullopt;  // two readings fit alike
  std::vector<VisibleLed> out;
  for (std::size_t i = 0; i < k; ++i) out.push_back({best_leds[i], points[order[i]]});
  return out;
}

}  // namespace airclay
