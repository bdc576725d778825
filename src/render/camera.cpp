#include "render/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <cstring>

#include "core/error.hpp"

namespace airclay {

DepthRange depth_range(const CameraState& camera, const Bounds& visible) {
  const glm::dvec3 forward = camera.forward();
  double near_plane = 1.0, far_plane = 10000.0;
  if (!visible.empty) {
    const glm::dvec3 c = to_glm(visible.center());
    const double r = 0.5 * glm::length(to_glm(visible.size())) + 1.0;
    const double d = glm::dot(c - camera.eye, forward);
    far_plane = std::max(d + r, 10.0);
    near_plane = std::max(far_plane * 1e-4, d - r);
    near_plane = std::max(near_plane, 0.5);
    if (near_plane >= far_plane) near_plane = far_plane * 0.01;
  }
  return {near_plane, far_plane};
}

CameraView make_camera_view(const CameraState& camera, double aspect, const Bounds& visible) {
  CameraView v;
  v.eye = camera.eye;
  const glm::dvec3 forward = camera.forward();
  const glm::dvec3 up = std::abs(forward.y) > 0.999 ? glm::dvec3(0, 0, -1) : glm::dvec3(0, 1, 0);
  v.view = glm::lookAt(camera.eye, camera.eye + forward, up);
  const DepthRange range = depth_range(camera, visible);
  if (camera.orthographic) {
    // As wide at the target as the perspective view: switching keeps the model's size on screen.
    const double half_h = glm::length(camera.target - camera.eye) * std::tan(glm::radians(camera.fov_deg) * 0.5);
    v.projection = glm::ortho(-half_h * aspect, half_h * aspect, -half_h, half_h, range.near_plane, range.far_plane);
  } else {
    v.projection = glm::perspective(glm::radians(camera.fov_deg), aspect, range.near_plane, range.far_plane);
  }
  v.projection[1][1] *= -1.0;  // Vulkan clip space has y pointing down
  return v;
}

CameraState frame_bounds(const Bounds& box, double fov_deg, double aspect, glm::dvec3 from_direction) {
  CameraState s;
  s.fov_deg = fov_deg;
  if (box.empty) return s;
  const glm::dvec3 center = to_glm(box.center());
  const double radius = std::max(0.5 * glm::length(to_glm(box.size())), 1e-3);
  const double half_v = glm::radians(fov_deg) * 0.5;
  const double half_h = std::atan(std::tan(half_v) * aspect);
  const double distance = radius / std::sin(std::min(half_v, half_h)) * 1.05;
  s.target = center;
  s.eye = center + glm::normalize(from_direction) * distance;
  return s;
}

namespace {
glm::dvec3 parse_triple(const std::string& text, const std::string& what) {
  glm::dvec3 v;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof())
    throw UsageError("--camera: " + what + " needs x,y,z, got '" + text + "'");
  return v;
}
}  // namespace

CameraState parse_camera(const std::string& text, CameraState base) {
  // Parts are separated by the next "key:"; values themselves contain commas.
  static const char* keys[] = {"eye:", "target:", "fov:"};
  std::vector<std::pair<std::string, std::string>> parts;
  size_t pos = 0;
  while (pos < text.size()) {
    std::string key;
    for (const char* k : keys)
      if (text.compare(pos, std::strlen(k), k) == 0) key = k;
    if (key.empty()) throw UsageError("--camera: expected eye:, target: or fov: at '" + text.substr(pos) + "'");
    size_t value_start = pos + key.size(), next = std::string::npos;
    for (const char* k : keys) {
      const size_t at = text.find(std::string(",") + k, value_start);
      if (at != std::string::npos) next = std::min(next, at);
    }
    parts.emplace_back(key, text.substr(value_start, next == std::string::npos ? std::string::npos : next - value_start));
    pos = next == std::string::npos ? text.size() : next + 1;
  }
  for (auto& [key, value] : parts) {
    if (key == "eye:") base.eye = parse_triple(value, "eye");
    else if (key == "target:") base.target = parse_triple(value, "target");
    else {
      try {
        size_t used = 0;
        base.fov_deg = std::stod(value, &used);
        if (used != value.size()) throw std::invalid_argument(value);
      } catch (const std::exception&) {
        throw UsageError("--camera: fov needs a number of degrees, got '" + value + "'");
      }
      if (!(base.fov_deg > 1 && base.fov_deg < 179)) throw UsageError("--camera: fov must be between 1 and 179 degrees");
    }
  }
  return base;
}

OrbitCamera::OrbitCamera(const CameraState& state) { set_state(state); }

void OrbitCamera::set_state(const CameraState& state) {
  target_ = state.target;
  fov_deg_ = state.fov_deg;
  orthographic_ = state.orthographic;
  const glm::dvec3 offset = state.eye - state.target;
  distance_ = std::max(glm::length(offset), 1e-3);
  const glm::dvec3 d = offset / distance_;  // from target to eye
  pitch_ = std::asin(std::clamp(d.y, -1.0, 1.0));
  yaw_ = std::atan2(d.x, d.z);
}

CameraState OrbitCamera::state() const {
  CameraState s;
  s.target = target_;
  s.fov_deg = fov_deg_;
  s.orthographic = orthographic_;
  const glm::dvec3 d{std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_)};
  s.eye = target_ + d * distance_;
  return s;
}

void OrbitCamera::orbit(double dx, double dy) {
  yaw_ -= dx;
  pitch_ = std::clamp(pitch_ + dy, -1.54, 1.54);
}

void OrbitCamera::pan(double dx, double dy) {
  const CameraState s = state();
  const glm::dvec3 forward = s.forward();
  const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
  const glm::dvec3 up = glm::cross(right, forward);
  const double view_height = 2.0 * distance_ * std::tan(glm::radians(fov_deg_) * 0.5);
  target_ += (-right * dx + up * dy) * view_height * 0.5;
}

void OrbitCamera::zoom(double factor) { distance_ = std::clamp(distance_ * factor, 1.0, 1e6); }

}  // namespace airclay
