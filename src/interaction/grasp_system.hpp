// The thesis's first design of the global operations (section 3.3.2, figure 3.7), kept as an optional
// tool (F8): three fingertips (thumb, index, middle) grasp an object when their barycentre B is inside
// its bounding box and the sum D of their mutual distances is below a threshold T; while grasped the
// object follows B (translation) and the turn of the plane the three tips span (rotation); opening
// the fingers (D above T by a margin) releases it. A circle gesture of the other hand scales what is
// grasped. The thesis found it tiring and unstable (occlusion, hand anatomy); the second design
// (GrabSystem) is the default.
#pragma once

#include <map>

#include "input/gestures.hpp"
#include "scene/scene_commands.hpp"

namespace airclay {

inline constexpr double kGraspThreshold = 90.0;      // mm, D below it grasps
inline constexpr double kGraspReleaseMargin = 1.3;   // D above T * margin releases

class GraspSystem {
 public:
  void update(const HandFrame& frame, const std::vector<Gesture>& gestures, Scene& scene, CommandStack& commands);
  void release_all(Scene& scene, CommandStack& commands);
  std::size_t grasped() const { return grasps_.size(); }

 private:
  struct Grasp {
    Entity entity = kNoEntity;
    Transform start;
    glm::dvec3 barycentre{0.0};
    glm::dquat frame{1, 0, 0, 0};  // the tips' frame at the last update
  };
  void commit(Grasp& g, Scene& scene, CommandStack& commands);
  std::map<int, Grasp> grasps_;
};

}  // namespace airclay
