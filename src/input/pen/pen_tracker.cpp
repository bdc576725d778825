#include "input/pen/pen_tracker.hpp"

#include <algorithm>

namespace airclay {

std::size_t PenTracker::ambient_count() const {
  return std::size_t(std::count_if(ambient_.begin(), ambient_.end(), [&](const Ambient& a) { return a.seen >= options_.ambient_frames; }));
}

bool PenTracker::is_ambient(const glm::dvec3& p) const {
  for (const Ambient& a : ambient_)
    if (a.seen >= options_.ambient_frames && glm::length(a.position - p) < options_.ambient_radius_mm) return true;
  return false;
}

void PenTracker::learn_ambient(const std::vector<LedCandidate>& unused) {
  for (Ambient& a : ambient_) ++a.missed;
  for (const LedCandidate& c : unused) {
    auto near = std::find_if(ambient_.begin(), ambient_.end(),
                             [&](const Ambient& a) { return glm::length(a.position - c.position) < options_.ambient_radius_mm; });
    if (near == ambient_.end()) {
      ambient_.push_back({c.position, 1, 0});
      continue;
    }
    // A learning average while it is being learnt; once ambient it stays where it was learnt.
    if (near->seen < options_.ambient_frames) near->position += (c.position - near->position) / double(near->seen + 1);
    ++near->seen;
    near->missed = 0;
  }
  std::erase_if(ambient_, [&](const Ambient& a) {
    return a.missed > (a.seen >= options_.ambient_frames ? options_.ambient_forget_frames : 1);
  });
}

std::optional<TipEstimate> PenTracker::track(const FramePair& frames) {
  std::vector<LedBlob> left = find_led_blobs(frames.left, options_.blobs), right = find_led_blobs(frames.right, options_.blobs);
  if (int(left.size()) > options_.max_blobs) left.resize(std::size_t(options_.max_blobs));
  if (int(right.size()) > options_.max_blobs) right.resize(std::size_t(options_.max_blobs));
  // Every pair on each other's epipolar line, in front of the cameras and within reach.
  std::vector<LedCandidate> all, candidates;
  for (std::size_t l = 0; l < left.size(); ++l)
    for (std::size_t r = 0; r < right.size(); ++r) {
      if (cameras_.epipolar_distance(left[l].centre, right[r].centre) > options_.epipolar_tolerance_px) continue;
      const glm::dvec3 p = cameras_.triangulate(left[l].centre, right[r].centre);
      if (!(p.z > 0 && p.z < options_.max_depth_mm)) continue;
      all.push_back({p, int(l), int(r)});
    }
  for (const LedCandidate& c : all)
    if (!is_ambient(c.position)) candidates.push_back(c);
  last_candidates_ = candidates.size();
  if (last_ && ++since_seen_ > options_.prior_frames) last_.reset();  // too long ago to guide
  const LedIdentification found = identify_pen_leds(candidates, pen_, last_, options_.identification);
  if (!found.reading) {
    failure_ = found.why;
    return std::nullopt;
  }
  // Partial LEDs: a blob merged with a lamp's (an LED passing within a few pixels of it put the tip
  // 1-3 mm off) or half covered is larger or smaller than the pen's other LEDs at about the same depth.
  const LedReading& reading = *found.reading;
  std::vector<char> partial(reading.leds.size(), 0);
  if (reading.leds.size() >= 3) {
    for (int camera = 0; camera < 2; ++camera) {
      std::vector<double> areas;
      for (int k : reading.candidates) {
        const LedCandidate& c = candidates[std::size_t(k)];
        areas.push_back(double(camera == 0 ? left[std::size_t(c.left)].area : right[std::size_t(c.right)].area));
      }
      std::vector<double> sorted = areas;
      std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
      const double median = sorted[sorted.size() / 2];
      for (std::size_t i = 0; i < areas.size(); ++i)
        if (areas[i] > options_.partial_area_high * median || areas[i] < options_.partial_area_low * median) partial[i] = 1;
    }
  }
  std::vector<VisibleLed> whole;
  for (std::size_t i = 0; i < reading.leds.size(); ++i)
    if (!partial[i]) whole.push_back(reading.leds[i]);
  const bool leave_out = whole.size() >= 2 && whole.size() < reading.leds.size();
  std::optional<TipEstimate> tip = estimate_tip(leave_out ? whole : reading.leds, pen_);
  if (tip && leave_out)
    for (std::size_t i = 0; i < reading.leds.size(); ++i)
      if (partial[i]) tip->partial[std::size_t(reading.leds[i].led)] = true;
  if (!tip) {
    failure_ = "the LEDs found give no tip";
    return std::nullopt;
  }
  failure_.clear();
  last_ = PenPrior{tip->tip, tip->axis};
  since_seen_ = 0;
  // What the pen is not, while it is tracked: the room's lights (and ghosts) that stay put are learnt.
  std::vector<LedCandidate> unused;
  for (std::size_t c = 0; c < all.size(); ++c) {
    bool used = false;
    for (int k : found.reading->candidates) {
      const LedCandidate& led = candidates[std::size_t(k)];
      used |= all[c].left == led.left || all[c].right == led.right;
    }
    if (!used) unused.push_back(all[c]);
  }
  learn_ambient(unused);
  return tip;
}

}  // namespace airclay
