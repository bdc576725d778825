#include "input/pen/pen_tracker.hpp"

#include <limits>

namespace airclay {

std::optional<TipEstimate> PenTracker::track(const FramePair& frames) {
  std::vector<LedBlob> left = find_led_blobs(frames.left, options_.blobs), right = find_led_blobs(frames.right, options_.blobs);
  if (int(left.size()) > options_.max_blobs) left.resize(std::size_t(options_.max_blobs));
  if (int(right.size()) > options_.max_blobs) right.resize(std::size_t(options_.max_blobs));
  // Mutual best matches under the epipolar tolerance.
  auto best_for = [&](const LedBlob& l, std::size_t& index) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < right.size(); ++r) {
      const double d = cameras_.epipolar_distance(l.centre, right[r].centre);
      if (d < best) best = d, index = r;
    }
    return best;
  };
  std::vector<glm::dvec3> points;
  for (std::size_t l = 0; l < left.size(); ++l) {
    std::size_t r = 0;
    const double mine = best_for(left[l], r);
    if (mine > options_.epipolar_tolerance_px) continue;
    bool mutual = true;
    for (std::size_t other = 0; other < left.size() && mutual; ++other)
      if (other != l && cameras_.epipolar_distance(left[other].centre, right[r].centre) < mine) mutual = false;
    if (!mutual) continue;
    const glm::dvec3 p = cameras_.triangulate(left[l].centre, right[r].centre);
    if (p.z > 0) points.push_back(p);
  }
  std::optional<std::vector<VisibleLed>> leds = identify_leds(points, pen_, last_axis_, options_.spacing_tolerance_mm);
  // One stray match (a reflection on the epipolar line) among the LEDs: try without each point.
  for (std::size_t skip = 0; !leds && points.size() > 2 && skip < points.size(); ++skip) {
    std::vector<glm::dvec3> fewer = points;
    fewer.erase(fewer.begin() + std::ptrdiff_t(skip));
    leds = identify_leds(fewer, pen_, last_axis_, options_.spacing_tolerance_mm);
  }
  if (!leds) return std::nullopt;
  std::optional<TipEstimate> tip = estimate_tip(*leds, pen_);
  if (tip) last_axis_ = tip->axis;
  return tip;
}

}  // namespace airclay
