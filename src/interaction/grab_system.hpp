// Global operations on whole objects, the thesis's second design (section 3.3.2): a hand captures the
// object whose bounding box holds its index fingertip with a key tap (or the space key), and releases
// it with a second tap; while captured, a fist translates the object with the palm. Each hand binds its
// own object. The object moves live; releasing it (or losing the hand) commits one undoable command
// from where the grab began, so a lost hand never teleports the object.
#pragma once

#include <map>
#include <vector>

#include "input/gestures.hpp"
#include "input/hand_pose.hpp"
#include "scene/command.hpp"

namespace airclay {

struct GrabEvent {
  enum class Kind { Capture, Release, Lost } kind;
  int hand_id = 0;
  Entity entity = kNoEntity;
  double t = 0;
};

class GrabSystem {
 public:
  explicit GrabSystem(const GestureThresholds& thresholds = {}) : poses_(thresholds), gestures_(thresholds) {}

  // One frame: recognise, capture or release, move what is held. Commands go through the stack.
  void update(const HandFrame& frame, Scene& scene, CommandStack& commands);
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
  };
  void capture_or_release(int hand_id, const glm::dvec3& tip, Scene& scene, CommandStack& commands, double t);
  void commit(Grab& grab, Scene& scene, CommandStack& commands);

  PoseTracker poses_;
  GestureRecognizer gestures_;
  std::map<int, Grab> grabs_;
  std::vector<GrabEvent> events_;
};

// The transform a hand-driven move starts from and ends at, as one undoable step.
class MoveCommand : public Command {
 public:
  MoveCommand(Entity e, Transform from, Transform to) : entity_(e), from_(from), to_(to) {}
  void apply(Scene& scene) override;
  void undo(Scene& scene) override;
  std::string name() const override { return "move with the hand"; }

 private:
  Entity entity_;
  Transform from_, to_;
};

}  // namespace airclay
