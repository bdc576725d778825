// Gesture recognisers on raw hand frames, so every source (recording, simulated hand, OpenXR,
// Ultraleap) gets them: circle (radius, turns, direction relative to the finger), key tap (a tap
// downwards), screen tap (a tap forwards, towards the screen) and swipe (thesis figure 3.3). They
// follow each hand's index fingertip, smoothed over a sixtieth of a second so sensor noise of about a
// millimetre does not start or break a gesture; every threshold is a time or a distance, never a
// number of samples, so a gesture is recognised the same at any frame rate that resolves it.
#pragma once

#include <deque>
#include <map>
#include <vector>

#include "input/gesture_thresholds.hpp"
#include "input/hand_frame.hpp"

namespace airclay {

enum class GestureType { Circle, KeyTap, ScreenTap, Swipe };
const char* to_string(GestureType type);

struct Gesture {
  GestureType type = GestureType::KeyTap;
  int hand_id = 0;
  double t = 0;                     // when it was recognised, s
  glm::dvec3 position{0.0};         // tap: the lowest point; circle: the centre; swipe: the end (device mm)
  glm::dvec3 direction{0.0};        // swipe: unit stroke direction; circle: unit normal (right-hand rule)
  double radius = 0;                // circle, mm
  double turns = 0;                 // circle
  bool clockwise = false;           // circle: clockwise when its normal points along the finger
};

class GestureRecognizer {
 public:
  explicit GestureRecognizer(const GestureThresholds& thresholds = {}) : t_(thresholds) {}
  // Feeds one frame (times must not decrease); returns the gestures completed in it.
  std::vector<Gesture> update(const HandFrame& frame);

 private:
  struct Sample {
    double t;
    glm::dvec3 p;
  };
  enum class TapPhase { Idle, Moving, Refractory };
  struct Tap {
    TapPhase phase = TapPhase::Idle;
    double t0 = 0;
    glm::dvec3 p0{0.0}, lowest{0.0};
    double depth = 0;
  };
  struct Track {
    std::deque<Sample> raw;       // the last few raw tip positions, for smoothing
    std::deque<Sample> smoothed;  // the last circle window of smoothed samples (speeds, taps, swipes)
    std::deque<Sample> path;      // the moving part of it: a circle is looked for here
    Tap key_tap, screen_tap;
    bool stroking = false;
    std::vector<glm::dvec3> stroke;
  };
  // window_start: the smoothed sample a velocity window before s; velocity: from it to s.
  void tap(Tap& tap, const glm::dvec3& axis, GestureType type, const Sample& s, const Sample& window_start,
           const glm::dvec3& velocity, int hand, std::vector<Gesture>& out) const;
  void swipe(Track& track, const Sample& s, const Sample& window_start, double speed, int hand,
             std::vector<Gesture>& out) const;
  void circle(Track& track, const Sample& s, const glm::dvec3& finger_direction, int hand,
              std::vector<Gesture>& out) const;

  GestureThresholds t_;
  std::map<int, Track> tracks_;
};

}  // namespace airclay
