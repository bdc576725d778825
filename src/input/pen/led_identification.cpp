#include "input/pen/led_identification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace airclay {
namespace {

struct Hypothesis {
  std::array<int, 4> candidate{-1, -1, -1, -1};  // per LED, or -1: not seen
  int count = 0;
  double residual = 0;
  glm::dvec3 tip{0.0}, axis{0.0};
  double cost = 0;  // residual, and with a prior the distance from it
};

bool shares_blob(const LedCandidate& a, const LedCandidate& b) { return a.left == b.left || a.right == b.right; }

// The pen's line through the assigned points (estimate_tip's least-squares fit, the tip it gives) and
// the largest distance of a point from its place on that line.
bool fit(Hypothesis& h, const std::vector<LedCandidate>& candidates, const PenGeometry& pen) {
  std::vector<VisibleLed> leds;
  for (int led = 0; led < 4; ++led)
    if (h.candidate[std::size_t(led)] >= 0) leds.push_back({led, candidates[std::size_t(h.candidate[std::size_t(led)])].position});
  const std::optional<TipEstimate> e = estimate_tip(leds, pen);
  if (!e) return false;
  const double mean_l = e->lever_mm - pen.spacing[0] - pen.tip_extension;  // C
  h.residual = 0;
  for (const VisibleLed& l : leds)
    h.residual = std::max(h.residual, glm::length(l.position - (e->centroid + (pen.cumulative(l.led) - mean_l) * e->scale * e->axis)));
  h.axis = e->axis, h.tip = e->tip;
  return true;
}

}  // namespace

LedIdentification identify_pen_leds(const std::vector<LedCandidate>& candidates, const PenGeometry& pen,
                                    const std::optional<PenPrior>& prior, const LedIdentificationOptions& options) {
  const double tol = options.tolerance_mm;
  const double span = pen.cumulative(3);
  std::vector<Hypothesis> readings;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      if (i == j || shares_blob(candidates[i], candidates[j])) continue;
      const glm::dvec3 pi = candidates[i].position, pj = candidates[j].position;
      const double d = glm::length(pj - pi);
      if (d > span + tol || d < 1e-6) continue;
      const glm::dvec3 axis = (pj - pi) / d;
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) {
          if (std::abs(d - (pen.cumulative(b) - pen.cumulative(a))) > tol) continue;
          // i is LED a, j LED b: the others where the line puts them, each the nearest free candidate.
          Hypothesis h;
          h.candidate[std::size_t(a)] = int(i), h.candidate[std::size_t(b)] = int(j);
          h.count = 2;
          for (int k = 0; k < 4; ++k) {
            if (k == a || k == b) continue;
            const glm::dvec3 expected = pi + (pen.cumulative(k) - pen.cumulative(a)) * axis;
            int nearest = -1;
            double best = tol;
            for (std::size_t c = 0; c < candidates.size(); ++c) {
              bool free = true;
              for (int used : h.candidate)
                if (used >= 0 && (used == int(c) || shares_blob(candidates[std::size_t(used)], candidates[c]))) free = false;
              const double e = glm::length(candidates[c].position - expected);
              if (free && e < best) best = e, nearest = int(c);
            }
            if (nearest >= 0) h.candidate[std::size_t(k)] = nearest, ++h.count;
          }
          if (!fit(h, candidates, pen) || !(h.residual <= tol)) continue;
          h.cost = h.residual;
          if (prior) {
            const double off = glm::length(h.tip - prior->tip);
            if (off > options.gate_mm || glm::dot(h.axis, prior->axis) < 0.5) continue;  // not where the pen can be
            h.cost += 0.1 * off;
          } else if (h.count == 2) {
            continue;  // a pair alone: too common among lamps, and its direction unknown
          }
          readings.push_back(h);
        }
    }
  if (readings.empty()) {
    LedIdentification none;
    none.why = candidates.size() < 2 ? "fewer than two points seen by both cameras"
               : prior              ? "no points near where the pen was fit its LEDs' spacings"
                                    : "no three points fit the LEDs' spacings (two need the pen's last position)";
    return none;
  }
  // The most LEDs, then the best fit; another of as many LEDs, as good and elsewhere: ambiguous.
  std::sort(readings.begin(), readings.end(), [](const Hypothesis& x, const Hypothesis& y) {
    return x.count != y.count ? x.count > y.count : x.cost < y.cost;
  });
  const Hypothesis& best = readings.front();
  for (std::size_t k = 1; k < readings.size() && readings[k].count == best.count; ++k)
    if (readings[k].cost - best.cost < options.margin_mm && glm::length(readings[k].tip - best.tip) > options.apart_mm) {
      LedIdentification ambiguous;
      ambiguous.why = "ambiguous: two sets of " + std::to_string(best.count) + " points fit the pen alike";
      return ambiguous;
    }
  LedReading reading;
  for (int led = 0; led < 4; ++led)
    if (best.candidate[std::size_t(led)] >= 0) {
      reading.leds.push_back({led, candidates[std::size_t(best.candidate[std::size_t(led)])].position});
      reading.candidates.push_back(best.candidate[std::size_t(led)]);
    }
  reading.residual_mm = best.residual;
  return {reading, ""};
}

}  // namespace airclay
