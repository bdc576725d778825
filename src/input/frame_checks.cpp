#include "input/frame_checks.hpp"

#include <algorithm>
#include <cmath>

namespace airclay {
namespace {

bool sane_point(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::abs(p.x) < kAbsurdDistance &&
         std::abs(p.y) < kAbsurdDistance && std::abs(p.z) < kAbsurdDistance;
}

bool sane_direction(const glm::dvec3& d) {
  return std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z) && glm::length(d) < 1e3;
}

}  // namespace

bool hand_is_sane(const Hand& h) {
  if (!sane_point(h.palm_position) || !sane_point(h.stabilized_position) || !sane_direction(h.palm_normal) ||
      !sane_direction(h.direction))
    return false;
  for (const Finger& f : h.fingers)
    if (!sane_point(f.tip) || !sane_direction(f.direction)) return false;
  for (const auto& j : h.joints)
    if (j && !sane_point(*j)) return false;
  return true;
}

std::optional<std::string> drop_bad_hands(HandFrame& frame) {
  const auto bad = std::remove_if(frame.hands.begin(), frame.hands.end(), [](const Hand& h) { return !hand_is_sane(h); });
  if (bad == frame.hands.end()) return std::nullopt;
  const std::size_t n = std::size_t(frame.hands.end() - bad);
  frame.hands.erase(bad, frame.hands.end());
  return std::to_string(n) + (n == 1 ? " hand" : " hands") + " with NaN or out-of-range values at t = " +
         std::to_string(frame.t) + " s ignored";
}

}  // namespace airclay
