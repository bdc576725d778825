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
  e.scale = glm::length(v) / s;  // the slope v / s
  // (2.7): from the centroid back along the axis by C plus the tip's distance before LED 1.
  e.tip = centroid - e.axis * (c + pen.spacing[0] + pen.tip_extension);
  e.centroid = centroid, e.lever_mm = c + pen.spacing[0] + pen.tip_extension, e.spread_mm2 = s;
  double sq = 0;
  for (const VisibleLed& l : leds) sq += std::pow(glm::length(glm::cross(l.position - centroid, e.axis)), 2);
  e.rms_line_distance = std::sqrt(sq / double(leds.size()));
  return e;
}

}  // namespace airclay
