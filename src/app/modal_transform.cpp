#include "app/modal_transform.hpp"

#include <cmath>
#include <cstdio>

namespace airclay::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSnapAngle = kPi / 12;  // 15 degrees
constexpr double kSnapFactor = 0.1;

const char* axis_name(int axis) { return axis == 0 ? "X" : axis == 1 ? "Y" : "Z"; }

double snapped(double value, double step) { return std::round(value / step) * step; }

double wrapped(double angle) {  // into (-pi, pi]
  while (angle > kPi) angle -= 2 * kPi;
  while (angle <= -kPi) angle += 2 * kPi;
  return angle;
}

}  // namespace

glm::dvec2 ViewOnScreen::project(const glm::dvec3& world) const {
  const glm::dvec4 clip = view_projection * glm::dvec4(world, 1.0);
  const double w = std::abs(clip.w) < 1e-12 ? 1e-12 : clip.w;
  return {(clip.x / w + 1) * 0.5 * width, (clip.y / w + 1) * 0.5 * height};
}

glm::dvec3 ViewOnScreen::unproject(const glm::dvec2& pixel, const glm::dvec3& at) const {
  const glm::dvec4 clip = view_projection * glm::dvec4(at, 1.0);
  const double depth = clip.z / clip.w;
  const glm::dvec4 p = glm::inverse(view_projection) * glm::dvec4(2 * pixel.x / width - 1, 2 * pixel.y / height - 1, depth, 1);
  return glm::dvec3(p) / p.w;
}

std::pair<glm::dvec3, glm::dvec3> ViewOnScreen::ray(const glm::dvec2& pixel) const {
  const glm::dmat4 inverse = glm::inverse(view_projection);
  const double x = 2 * pixel.x / width - 1, y = 2 * pixel.y / height - 1;
  const glm::dvec4 a = inverse * glm::dvec4(x, y, 0, 1), b = inverse * glm::dvec4(x, y, 1, 1);
  return {glm::dvec3(a) / a.w, glm::dvec3(b) / b.w};
}

ModalTransform::ModalTransform(TransformKind kind, Objects start, glm::dvec3 pivot, glm::dvec2 mouse, ViewOnScreen view,
                               double grid_mm)
    : kind_(kind), start_(std::move(start)), pivot_(pivot), start_mouse_(mouse), mouse_(mouse), view_(view), grid_mm_(grid_mm) {}

void ModalTransform::set_mouse(glm::dvec2 mouse) {
  mouse_ = mouse;
  const glm::dvec2 centre = view_.project(pivot_);
  const glm::dvec2 a = start_mouse_ - centre, b = mouse - centre;
  if (glm::length(a) < 1 || glm::length(b) < 1) return;
  // Anticlockwise on screen is positive: y points down, so the cross product's sign is turned.
  const double angle = -std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
  turned_ += wrapped(angle - last_angle_);
  last_angle_ = angle;
}

void ModalTransform::constrain(int axis) {
  if (axis != axis_) {
    axis_ = axis;
    local_ = false;
  } else if (!local_) {
    local_ = true;
  } else {
    axis_ = -1;
    local_ = false;
  }
}

bool ModalTransform::type(char c) {
  if (c == '-') {
    typed_ = !typed_.empty() && typed_[0] == '-' ? typed_.substr(1) : "-" + typed_;
    return true;
  }
  if (c == '.' && typed_.find('.') != std::string::npos) return true;
  if ((c < '0' || c > '9') && c != '.') return false;
  typed_ += c;
  return true;
}

void ModalTransform::erase() {
  if (!typed_.empty()) typed_.pop_back();
}

std::optional<double> ModalTransform::typed_amount() const {
  const std::string digits = typed_ == "-" ? "" : typed_;
  if (digits.empty() || digits == "." || digits == "-.") return std::nullopt;
  return std::stod(digits);
}

glm::dvec3 ModalTransform::axis_direction() const {
  if (axis_ < 0) return kind_ == TransformKind::Rotate ? -view_.forward : glm::dvec3(1, 0, 0);
  glm::dvec3 u(0.0);
  u[axis_] = 1;
  if (local_ && !start_.empty()) u = start_.front().second.rotation * u;
  return glm::normalize(u);
}

double ModalTransform::move_amount_along(const glm::dvec3& direction) const {
  // The axis on screen: the mouse's motion along it, in millimetres along the axis.
  const double probe = std::max(1.0, glm::length(view_.unproject(start_mouse_ + glm::dvec2(100, 0), pivot_) - pivot_));
  const glm::dvec2 on_screen = view_.project(pivot_ + direction * probe) - view_.project(pivot_);
  const double length2 = glm::dot(on_screen, on_screen);
  if (length2 < 1e-6) return 0;  // the axis points at the viewer
  return glm::dot(mouse_ - start_mouse_, on_screen) / length2 * probe;
}

double ModalTransform::angle() const {
  const std::optional<double> typed = typed_amount();
  if (typed) return glm::radians(*typed);
  const double a = turned_ * (glm::dot(axis_direction(), -view_.forward) < 0 ? -1 : 1);
  return snap_ ? snapped(a, kSnapAngle) : a;
}

ModalTransform::Objects ModalTransform::current() const {
  Objects out = start_;
  const std::optional<double> typed = typed_amount();
  if (kind_ == TransformKind::Move) {
    glm::dvec3 d(0.0);
    if (axis_ < 0 && !typed) {
      d = view_.unproject(mouse_, pivot_) - view_.unproject(start_mouse_, pivot_);
      if (snap_) d = {snapped(d.x, grid_mm_), snapped(d.y, grid_mm_), snapped(d.z, grid_mm_)};
    } else {
      const glm::dvec3 u = axis_direction();
      double amount = typed ? *typed : move_amount_along(u);
      if (snap_ && !typed) amount = snapped(amount, grid_mm_);
      d = u * amount;
    }
    for (auto& [e, t] : out) t.translation += d;
  } else if (kind_ == TransformKind::Rotate) {
    const glm::dquat r = glm::angleAxis(angle(), axis_direction());
    for (auto& [e, t] : out) {
      t.translation = pivot_ + r * (t.translation - pivot_);
      t.rotation = glm::normalize(r * t.rotation);
    }
  } else {
    const glm::dvec2 centre = view_.project(pivot_);
    double factor = typed ? *typed : glm::length(mouse_ - centre) / std::max(1.0, glm::length(start_mouse_ - centre));
    if (snap_ && !typed) factor = snapped(factor, kSnapFactor);
    if (axis_ < 0) {
      for (auto& [e, t] : out) {
        t.translation = pivot_ + (t.translation - pivot_) * factor;
        t.scale *= factor;
      }
    } else {
      // Along one axis: the object's own axis nearest it (an object's scale has no shear).
      const glm::dvec3 u = axis_direction();
      for (auto& [e, t] : out) {
        const glm::dvec3 off = t.translation - pivot_;
        t.translation = pivot_ + off + u * ((factor - 1) * glm::dot(off, u));
        int nearest = 0;
        double best = -1;
        for (int k = 0; k < 3; ++k) {
          glm::dvec3 e_k(0.0);
          e_k[k] = 1;
          const double along = std::abs(glm::dot(t.rotation * e_k, u));
          if (along > best) best = along, nearest = k;
        }
        t.scale[nearest] *= factor;
      }
    }
  }
  return out;
}

std::string ModalTransform::name() const {
  return kind_ == TransformKind::Move ? "move" : kind_ == TransformKind::Rotate ? "rotate" : "scale";
}

std::string ModalTransform::status() const {
  std::string s = summary();
  if (!typed_.empty()) s += "  [typed " + typed_ + "]";
  return s + "   (type a value; X, Y, Z constrain; Ctrl snaps; Enter or click confirms; Esc or right click cancels)";
}

std::string ModalTransform::summary() const {
  std::string s = kind_ == TransformKind::Move ? "Move" : kind_ == TransformKind::Rotate ? "Rotate" : "Scale";
  if (axis_ >= 0) s += std::string(kind_ == TransformKind::Move ? " along " : " about ") + axis_name(axis_) + (local_ ? " (its own)" : " (world)");
  else if (kind_ == TransformKind::Rotate) s += " about the view";
  const Objects now = current();
  char amount[96] = "";
  if (!now.empty()) {
    const Transform& a = start_.front().second;
    const Transform& b = now.front().second;
    if (kind_ == TransformKind::Move) {
      const glm::dvec3 d = b.translation - a.translation;
      std::snprintf(amount, sizeof amount, ": %.1f, %.1f, %.1f mm", d.x, d.y, d.z);
    } else if (kind_ == TransformKind::Rotate) {
      std::snprintf(amount, sizeof amount, ": %.1f degrees", glm::degrees(angle()));
    } else {
      const glm::dvec3 f = b.scale / a.scale;
      std::snprintf(amount, sizeof amount, ": x %.3g, %.3g, %.3g", f.x, f.y, f.z);
    }
  }
  return s + amount;
}

}  // namespace airclay::app
