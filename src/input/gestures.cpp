#include "input/gestures.hpp"

#include <cmath>

namespace airclay {
namespace {
// Everything is decided by time, not by counting samples, so that a gesture is the same at 5 frames a
// second as at 300 (a window on a software renderer drives the simulated hand at 10).
constexpr double kSmoothing = 1.0 / 60;  // s of raw tips averaged for the smoothed tip (the newest always)
constexpr std::size_t kCircleMinSamples = 5;  // a plane and a turn need a few points, at any rate
constexpr double kVelocityWindow = 0.03;  // s, over which speeds are measured
constexpr double kTapReturn = 2.0;        // mm back from the deepest point that ends a tap
constexpr double kTapRefractory = 0.15;   // s after a tap before the next can start
constexpr double kStill = 20.0;           // mm/s: a tip slower than this is resting, not drawing
}  // namespace

const char* to_string(GestureType type) {
  switch (type) {
    case GestureType::Circle: return "circle";
    case GestureType::KeyTap: return "key-tap";
    case GestureType::ScreenTap: return "screen-tap";
    default: return "swipe";
  }
}

std::vector<Gesture> GestureRecognizer::update(const HandFrame& frame) {
  std::vector<Gesture> out;
  std::map<int, Track> next;
  for (const Hand& h : frame.hands) {
    const Finger* index = h.finger(FingerType::Index);
    if (!index) continue;
    Track track = tracks_.count(h.id) ? std::move(tracks_[h.id]) : Track{};
    track.raw.push_back({frame.t, index->tip});
    while (track.raw.size() > 1 && track.raw.front().t < frame.t - kSmoothing) track.raw.pop_front();
    glm::dvec3 mean(0.0);
    for (const Sample& r : track.raw) mean += r.p;
    const Sample s{frame.t, mean / double(track.raw.size())};
    track.smoothed.push_back(s);
    while (!track.smoothed.empty() && track.smoothed.front().t < frame.t - t_.circle_window_s) track.smoothed.pop_front();

    // Velocity over the last kVelocityWindow seconds of smoothed samples, from window_start to s.
    Sample window_start = s;
    glm::dvec3 velocity(0.0);
    for (auto it = track.smoothed.rbegin(); it != track.smoothed.rend(); ++it)
      if (frame.t - it->t >= kVelocityWindow) {
        window_start = *it;
        velocity = (s.p - it->p) / (frame.t - it->t);
        break;
      }
    // A resting tip ends the path a circle is looked for in: a pause before or after drawing must not
    // bias the circle's centre.
    track.path.push_back(s);
    while (!track.path.empty() && track.path.front().t < frame.t - t_.circle_window_s) track.path.pop_front();
    if (glm::length(velocity) < kStill) {
      track.path.clear();
      track.path.push_back(s);
    }
    tap(track.key_tap, {0, -1, 0}, GestureType::KeyTap, s, window_start, velocity, h.id, out);
    tap(track.screen_tap, {0, 0, -1}, GestureType::ScreenTap, s, window_start, velocity, h.id, out);
    swipe(track, s, window_start, glm::length(velocity), h.id, out);
    const std::size_t before = out.size();
    circle(track, s, index->direction, h.id, out);
    if (out.size() > before) {
      // The end of a circle often dips like a tap: no tap may start from it (a tap would release
      // what the hand holds in the middle of scaling it).
      for (Tap* t : {&track.key_tap, &track.screen_tap}) {
        t->phase = TapPhase::Refractory;
        t->t0 = s.t;
      }
    }
    next[h.id] = std::move(track);
  }
  tracks_ = std::move(next);  // a hand that left the frame starts afresh when it comes back
  return out;
}

void GestureRecognizer::tap(Tap& tap, const glm::dvec3& axis, GestureType type, const Sample& s,
                            const Sample& window_start, const glm::dvec3& velocity, int hand,
                            std::vector<Gesture>& out) const {
  const double along = glm::dot(velocity, axis);  // speed along the tap's axis
  switch (tap.phase) {
    case TapPhase::Refractory:
      if (s.t - tap.t0 >= kTapRefractory) tap.phase = TapPhase::Idle;
      break;
    case TapPhase::Idle:
      if (along >= t_.tap_min_speed_mm_s) {
        tap.phase = TapPhase::Moving;
        tap.t0 = window_start.t;
        tap.p0 = window_start.p;
        tap.lowest = s.p;
        tap.depth = glm::dot(s.p - window_start.p, axis);
      }
      break;
    case TapPhase::Moving: {
      const glm::dvec3 d = s.p - tap.p0;
      const double depth = glm::dot(d, axis);
      const double drift = glm::length(d - depth * axis);
      if (drift > t_.tap_max_drift_mm || s.t - tap.t0 > t_.tap_max_duration_s) {
        tap.phase = TapPhase::Idle;  // a move, not a tap
        break;
      }
      if (depth > tap.depth) {
        tap.depth = depth;
        tap.lowest = s.p;
      } else if (depth < tap.depth - kTapReturn) {
        if (tap.depth >= t_.tap_min_depth_mm) {
          Gesture g;
          g.type = type;
          g.hand_id = hand;
          g.t = s.t;
          g.position = tap.lowest;
          g.direction = axis;
          out.push_back(g);
          tap.phase = TapPhase::Refractory;
          tap.t0 = s.t;
        } else {
          tap.phase = TapPhase::Idle;
        }
      }
      break;
    }
  }
}

void GestureRecognizer::swipe(Track& track, const Sample& s, const Sample& window_start, double speed, int hand,
                              std::vector<Gesture>& out) const {
  if (!track.stroking) {
    if (speed >= t_.swipe_min_speed_mm_s) {
      track.stroking = true;
      // The stroke starts where the fast movement began: the sample a velocity window ago.
      track.stroke = {window_start.p, s.p};
    }
    return;
  }
  if (speed >= 0.5 * t_.swipe_min_speed_mm_s) {
    track.stroke.push_back(s.p);
    return;
  }
  track.stroking = false;
  const glm::dvec3 chord = track.stroke.back() - track.stroke.front();
  const double length = glm::length(chord);
  if (length < t_.swipe_min_length_mm) return;
  const glm::dvec3 dir = chord / length;
  double deviation = 0;
  for (const glm::dvec3& p : track.stroke) {
    const glm::dvec3 d = p - track.stroke.front();
    deviation = std::max(deviation, glm::length(d - glm::dot(d, dir) * dir));
  }
  if (deviation > t_.swipe_max_deviation * length) return;
  Gesture g;
  g.type = GestureType::Swipe;
  g.hand_id = hand;
  g.t = s.t;
  g.position = track.stroke.back();
  g.direction = dir;
  out.push_back(g);
}

void GestureRecognizer::circle(Track& track, const Sample& s, const glm::dvec3& finger_direction, int hand,
                               std::vector<Gesture>& out) const {
  const auto& h = track.path;
  if (h.size() < kCircleMinSamples) return;
  glm::dvec3 c(0.0);
  for (const Sample& x : h) c += x.p;
  c /= double(h.size());
  glm::dvec3 n(0.0);
  for (size_t i = 0; i + 1 < h.size(); ++i) n += glm::cross(h[i].p - c, h[i + 1].p - c);
  if (glm::length(n) < 1e-9) return;
  n = glm::normalize(n);
  double swept = 0, radius = 0;
  std::vector<double> radii;
  radii.reserve(h.size());
  for (size_t i = 0; i < h.size(); ++i) {
    const glm::dvec3 a = h[i].p - c;
    const glm::dvec3 in_plane = a - glm::dot(a, n) * n;
    radii.push_back(glm::length(in_plane));
    radius += radii.back();
    if (i + 1 < h.size()) {
      const glm::dvec3 b = h[i + 1].p - c;
      swept += std::atan2(glm::dot(glm::cross(a, b), n), glm::dot(a, b));
    }
  }
  radius /= double(h.size());
  const double turns = swept / (2 * M_PI);
  if (turns < t_.circle_min_turns || radius < t_.circle_min_radius_mm || radius > t_.circle_max_radius_mm) return;
  double var = 0;
  for (double r : radii) var += (r - radius) * (r - radius);
  if (std::sqrt(var / double(radii.size())) > t_.circle_max_radial_spread * radius) return;
  Gesture g;
  g.type = GestureType::Circle;
  g.hand_id = hand;
  g.t = s.t;
  g.position = c;
  g.direction = n;
  g.radius = radius;
  g.turns = turns;
  g.clockwise = glm::dot(n, finger_direction) > 0;
  out.push_back(g);
  track.path.clear();  // count the next turn afresh
}

}  // namespace airclay
