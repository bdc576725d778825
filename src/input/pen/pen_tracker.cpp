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

bool PenTracker::recent(const LedSeen& seen, double t) const {
  return seen.known && t - seen.t > 0 && t - seen.t <= options_.velocity_seconds;
}

double PenTracker::exposure_slack_px(const FramePair& frames) const {
  const double apart = std::abs(frames.t_right - frames.t_left);
  if (apart <= 0) return 0;
  double slack = 0;
  for (const LedSeen& s : led_seen_)
    if (s.known && frames.t() - s.t <= options_.velocity_seconds && s.position.z > 0)
      slack = std::max(slack, 1.5 * glm::length(s.velocity) * apart * cameras_.camera_matrix[0](0, 0) / s.position.z);
  return slack;
}

glm::dmat3 PenTracker::exposure_skew(const glm::dvec3& p, const FramePair& frames) const {
  const double t = frames.t(), step = 100;  // mm/s: the triangulation is close to linear in it
  glm::dmat3 j(0.0);
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 u(0.0);
    u[k] = step;
    const glm::dvec3 seen = cameras_.triangulate(cameras_.project(0, p - u * (t - frames.t_left)),
                                                 cameras_.project(1, p - u * (t - frames.t_right)));
    j[k] = (seen - p) / step;
  }
  return j;
}

glm::dvec3 PenTracker::align_exposures(LedReading& reading, const std::vector<LedCandidate>& candidates,
                                 const std::vector<LedBlob>& left, const std::vector<LedBlob>& right,
                                 const FramePair& frames) const {
  const double t = frames.t();
  glm::dvec3 assumed(0.0);
  for (std::size_t i = 0; i < reading.leds.size(); ++i) {
    const LedSeen& before = led_seen_[std::size_t(reading.leds[i].led)];
    if (!recent(before, t)) continue;
    const LedCandidate& c = candidates[std::size_t(reading.candidates[i])];
    // The velocity at the pair's time: the mean over the last interval (from the LED's last position
    // to where it is now) plus half the interval's change of it, from the interval before (a hand's
    // 5 m/s^2 through a stroke left the mean alone 3 mm off in depth at 8 ms apart). A few passes, each
    // from the last's aligned position: the unaligned one is off in depth (8 ms apart at 300 mm/s
    // across the view is 10 mm at half a metre).
    const double interval = t - before.t;
    glm::dvec3 p = c.position, v(0.0);
    for (int pass = 0; pass < 4; ++pass) {
      const glm::dvec3 mean = (p - before.position) / interval;
      v = before.moving ? mean + 0.5 * (mean - before.velocity) : mean;
      p = cameras_.triangulate(left[std::size_t(c.left)].centre, right[std::size_t(c.right)].centre, v * (t - frames.t_left),
                               v * (t - frames.t_right));
    }
    reading.leds[i].position = p;
    assumed += v / double(reading.leds.size());
  }
  return assumed;
}

std::optional<TipEstimate> PenTracker::track(const FramePair& frames) {
  std::vector<LedBlob> left = find_led_blobs(frames.left, options_.blobs), right = find_led_blobs(frames.right, options_.blobs);
  if (int(left.size()) > options_.max_blobs) left.resize(std::size_t(options_.max_blobs));
  if (int(right.size()) > options_.max_blobs) right.resize(std::size_t(options_.max_blobs));
  // Every pair on each other's epipolar line, in front of the cameras and within reach.
  std::vector<LedCandidate> all, candidates;
  auto pair_blobs = [&](double tolerance) {
    all.clear(), candidates.clear();
    for (std::size_t l = 0; l < left.size(); ++l)
      for (std::size_t r = 0; r < right.size(); ++r) {
        if (cameras_.epipolar_distance(left[l].centre, right[r].centre) > tolerance) continue;
        const glm::dvec3 p = cameras_.triangulate(left[l].centre, right[r].centre);
        if (!(p.z > 0 && p.z < options_.max_depth_mm)) continue;
        all.push_back({p, int(l), int(r)});
      }
    for (const LedCandidate& c : all)
      if (!is_ambient(c.position)) candidates.push_back(c);
  };
  pair_blobs(options_.epipolar_tolerance_px + exposure_slack_px(frames));
  if (last_ && ++since_seen_ > options_.prior_frames) last_.reset();  // too long ago to guide
  LedIdentification found = identify_pen_leds(candidates, pen_, last_, options_.identification);
  // Cameras apart and the LEDs' velocity not known (the pen came into view, or was lost while moving
  // fast): the LEDs may lie as far off their epipolar lines as the fastest stroke takes them.
  const double exposures_apart = std::abs(frames.t_right - frames.t_left);
  const bool apart = exposures_apart > 0;
  if (!found.reading && apart) {
    pair_blobs(options_.epipolar_tolerance_px +
               cameras_.camera_matrix[0](0, 0) * options_.fastest_mm_s * exposures_apart / options_.nearest_mm);
    found = identify_pen_leds(candidates, pen_, last_, options_.identification);
  }
  last_candidates_ = candidates.size();
  if (!found.reading) {
    failure_ = found.why;
    return std::nullopt;
  }
  // Partial LEDs: a blob merged with a lamp's (an LED passing within a few pixels of it put the tip
  // 1-3 mm off) or half covered is larger or smaller than the pen's other LEDs at about the same depth.
  LedReading reading = *found.reading;
  const glm::dvec3 assumed_velocity = apart ? align_exposures(reading, candidates, left, right, frames) : glm::dvec3(0.0);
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
  if (apart) tip->exposure_skew = exposure_skew(tip->centroid, frames), tip->assumed_velocity = assumed_velocity;
  failure_.clear();
  last_ = PenPrior{tip->tip, tip->axis};
  since_seen_ = 0;
  for (const VisibleLed& led : reading.leds) {
    LedSeen& s = led_seen_[std::size_t(led.led)];
    const bool moving = recent(s, frames.t());
    const glm::dvec3 velocity = moving ? (led.position - s.position) / (frames.t() - s.t) : glm::dvec3(0.0);
    s = {frames.t(), led.position, velocity, true, moving};
  }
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
