#include "interaction/navigation_system.hpp"

#include <algorithm>
#include <cmath>

#include "input/working_volume.hpp"
#include "interaction/hand_space.hpp"
#include "scene/scene_commands.hpp"

namespace airclay {
namespace {

glm::dvec3 unit(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double l = glm::length(v);
  return l > 1e-12 ? v / l : fallback;
}

// The shortest rotation taking unit vector a onto unit vector b.
glm::dquat rotation_between(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 axis = glm::cross(a, b);
  const double s = glm::length(axis), c = glm::dot(a, b);
  if (s < 1e-12) return glm::dquat(1, 0, 0, 0);  // parallel; opposite cannot happen in one flight step
  return glm::angleAxis(std::atan2(s, c), axis / s);
}

}  // namespace

void NavigationSystem::finish(Scene& scene, CommandStack& commands) {
  if (!flight_) return;
  if (scene.camera) {
    const CameraState now = *scene.camera;
    const bool moved = !flight_->before || now.eye != flight_->before->eye || now.target != flight_->before->target;
    scene.camera = flight_->before;
    if (moved) commands.execute(std::make_unique<SetCameraCommand>(flight_->before, now), scene);
  }
  flight_.reset();
}

void NavigationSystem::update(const HandFrame& frame, const PoseTracker& poses, const CameraState& view,
                              Scene& scene, CommandStack& commands) {
  // The first hand that points or is open drives; another pose or another hand ends the flight.
  const Hand* hand = nullptr;
  HandPose pose = HandPose::Unknown;
  for (const Hand& h : frame.hands) {
    const HandPose p = poses.pose(h.id);
    if ((p == HandPose::Pointing || p == HandPose::OpenHand) && h.finger(FingerType::Index)) {
      hand = &h;
      pose = p;
      break;
    }
  }
  if (flight_ && (!hand || hand->id != flight_->hand_id || pose != flight_->pose)) finish(scene, commands);
  if (!hand) return;
  // While the fingers change shape the stable pose lags behind: hold the camera still.
  if (classify_pose(*hand) != pose) return;
  const Finger* index = hand->finger(FingerType::Index);
  if (!flight_) {
    Flight f;
    f.hand_id = hand->id;
    f.pose = pose;
    f.before = scene.camera;
    f.start = view;
    f.yaw = camera_yaw(f.start.eye, f.start.target);
    f.tip = index->tip;
    f.direction = unit(index->direction, {0, 0, -1});
    f.palm = hand->palm_position;
    flight_ = f;
  }
  const Flight& f = *flight_;
  CameraState camera = f.start;
  const glm::dvec3 forward = f.start.forward();
  const double distance = std::max(glm::length(f.start.target - f.start.eye), 1.0);
  if (pose == HandPose::Pointing) {
    const glm::dvec3 moved = device_direction_to_scene(index->tip - f.tip, f.yaw) * kFlightGain;
    const glm::dquat turn = rotation_between(device_direction_to_scene(f.direction, f.yaw),
                                             device_direction_to_scene(unit(index->direction, f.direction), f.yaw));
    camera.eye = f.start.eye + moved;
    camera.target = camera.eye + (turn * forward) * distance;
  } else {
    const double rise = hand->palm_position.y - f.palm.y;
    const double zoomed = distance * std::exp(rise / kZoomHeight);
    camera.eye = f.start.target - forward * zoomed;
  }
  scene.camera = camera;  // live; committed as one command when the flight ends
}

}  // namespace airclay
