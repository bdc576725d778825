// The local operations of the thesis (section 3.3.2, figures 3.11-3.13) as hand tools: selection by a
// plane on the palm or a sphere on the fingertip (a circle gesture resizes the sphere), patch
// transformations of the selected vertices with the grab gestures about their barycentre, cut out
// (remove or split off the wholly selected faces) and sculpt / extrude with the fingertip sphere as a
// magnet. Edits run live on a private copy of the mesh and are committed as one undoable command when
// the gesture ends (pose change, tool change, the hand leaving), so undo puts back the exact mesh.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "input/gestures.hpp"
#include "input/hand_pose.hpp"
#include "interaction/tool_shape.hpp"
#include "interaction/tools.hpp"
#include "modelling/magnet.hpp"
#include "scene/edit_commands.hpp"

namespace airclay {

inline constexpr double kDefaultSphereRadius = 20.0;  // mm
inline constexpr double kMinSphereRadius = 2.0, kMaxSphereRadius = 200.0;
inline constexpr double kPlaneCueHalfSide = 80.0;  // mm
// A sculpt stroke ends when the sphere has touched nothing for this long (s).
inline constexpr double kStrokePause = 0.3;

class LocalEditSystem {
 public:
  void update(const HandFrame& frame, Tool tool, const PoseTracker& poses, const std::vector<Gesture>& gestures,
              Scene& scene, CommandStack& commands);
  // Commits whatever is live (a patch move, a stroke, a selection being painted).
  void finish(Scene& scene, CommandStack& commands);

  double sphere_radius() const { return radius_; }
  void set_sphere_radius(double r);
  // The shapes the tool shows this frame (empty with no hand or a tool without one).
  const std::vector<ToolShape>& shapes() const { return shapes_; }
  // Things the user should be told (a cut that found nothing to cut); the caller takes them.
  std::vector<std::string> take_notices() { return std::exchange(notices_, {}); }

 private:
  // A live edit of one object's mesh: the asset it began on and the copy being changed.
  struct LiveMesh {
    MeshAssetPtr from, working;
  };
  LiveMesh& live(Entity e, Scene& scene);
  void commit_meshes(Scene& scene, CommandStack& commands, const std::string& name);

  void select_plane(const Hand& hand, double yaw, bool select, Scene& scene, CommandStack& commands);
  void select_sphere(const glm::dvec3& tip, bool select, Scene& scene, CommandStack& commands);
  void end_painting(Scene& scene, CommandStack& commands);
  void patch(const HandFrame& frame, const Hand& hand, HandPose pose, const std::vector<Gesture>& gestures, double yaw,
             Scene& scene, CommandStack& commands);
  void magnet(const glm::dvec3& tip, MagnetMode mode, double t, Scene& scene, CommandStack& commands);
  void cut(bool split, Scene& scene, CommandStack& commands);

  double radius_ = kDefaultSphereRadius;
  std::vector<ToolShape> shapes_;
  std::vector<std::string> notices_;
  std::map<Entity, LiveMesh> live_;
  std::string live_name_;
  // Patch transforms: the pose being applied and the palm at the last frame (scene space).
  HandPose patch_pose_ = HandPose::Unknown;
  glm::dvec3 last_palm_{0.0};
  double last_t_ = 0;
  // Sphere selection being painted (Enter held): the object and its selection before the run.
  Entity painting_ = kNoEntity;
  VertexSelection paint_before_;
  double last_touch_ = 0;
};

}  // namespace airclay
