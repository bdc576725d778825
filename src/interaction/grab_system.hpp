// Global operations on whole objects, the thesis's second design (section 3.3.2): a hand captures the
// object whose bounding box holds its index fingertip with a key tap (or the space key), and releases
// it with a second tap; while captured, a fist translates the object with the palm. Each hand binds its
// own object. Four open fingers (thumb hidden) rotate it about its centre: the largest of the palm's
// pitch, roll and yaw picks the axis, and the angle beyond a dead zone sets the speed (figure 3.8). A
// circle gesture by the holding hand scales it about its centre: one finger uniformly, two fingers
// along the scene axis the fingers point to; clockwise enlarges, anticlockwise shrinks, a larger
// radius scales more (figure 3.9). With the open hand held in the plane that should become the
// object's horizontal plane, the "a" key turns the object so that plane is horizontal (figure 3.10).
// The object moves live; releasing it (or losing the hand) commits one undoable command
// (a SetTransformCommand) from where the grab began, so a lost hand never teleports the object.
#pragma once

#include <map>
#include <vector>

#include "input/gestures.hpp"
#include "input/hand_pose.hpp"
#include "scene/scene_commands.hpp"

namespace airclay {

// The rotation four open fingers ask for over dt seconds (thesis figure 3.8): the largest of the palm's
// pitch, roll and yaw picks the axis (scene space), the tilt beyond the dead zone the speed. Identity
// inside the dead zone.
glm::dquat tilt_rotation(const Hand& hand, double yaw, double dt);
// The scale factor of a circle gesture (figure 3.9): clockwise enlarges, anticlockwise shrinks.
double circle_factor(const Gesture& circle);
// The scene axis two fingers point along, as the index of the largest component of the direction.
glm::dvec3 pointing_axis(const Hand& hand, double yaw);

// Rotation: no turn inside the dead zone, then kRotationGain rad/s per radian of tilt beyond it.
inline constexpr double kRotationDeadZone = 0.17;  // about 10 degrees
inline constexpr double kRotationGain = 1.5;
// Scale per circle: 1 + radius / kScaleRadius (a 30 mm circle scales by 1.3), or its inverse.
inline constexpr double kScaleRadius = 100.0;

// The palm's tilt from the neutral hand (palm down, pointing at the screen), radians, device frame.
struct PalmTilt {
  double pitch = 0;  // about x: the fingers up (+) or down
  double roll = 0;   // about z
  double yaw = 0;    // about y: the fingers turned left (+) or right
};
PalmTilt palm_tilt(const Hand& hand);

struct GrabEvent {
  enum class Kind { Capture, Release, Lost } kind;
  int hand_id = 0;
  Entity entity = kNoEntity;
  double t = 0;
};

class GrabSystem {
 public:
  // One frame, with the poses and gestures recognised on it (HandTools runs the recognisers once for
  // every tool): capture or release, move what is held. Commands go through the stack.
  void update(const HandFrame& frame, const PoseTracker& poses, const std::vector<Gesture>& gestures, Scene& scene,
              CommandStack& commands);
  // Releases everything held (committing the moves), e.g. when the source stops.
  void release_all(Scene& scene, CommandStack& commands, double t);

  const std::vector<GrabEvent>& events() const { return events_; }
  // The object a hand holds and where its palm is (scene mm), for the link-line cue.
  struct Held {
    Entity entity;
    glm::dvec3 palm;
  };
  std::vector<Held> held() const;

 private:
  struct Grab {
    Entity entity = kNoEntity;
    Transform start;           // the object's transform when captured
    glm::dvec3 last_palm{0.0};  // scene space
    bool was_fist = false;
    double last_t = 0;
  };
  void rotate(Grab& grab, const Hand& hand, double yaw, double dt, Scene& scene) const;
  void scale(Grab& grab, const Gesture& circle, const Hand& hand, HandPose pose, double yaw, Scene& scene) const;
  void align(Grab& grab, const Hand& hand, double yaw, Scene& scene) const;
  void capture_or_release(int hand_id, const glm::dvec3& tip, Scene& scene, CommandStack& commands, double t);
  void commit(Grab& grab, Scene& scene, CommandStack& commands);

  std::map<int, Grab> grabs_;
  std::vector<GrabEvent> events_;
};

}  // namespace airclay
