// Booleans in the application: two objects picked, the four results computed in the background (the
// window keeps drawing), each shown as a preview in place of the two, one applied as a single
// undoable step (the two objects go, the result comes in their place), or all of it cancelled.
#pragma once

#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "modelling/boolean.hpp"
#include "scene/command.hpp"

namespace airclay {

class BooleanTool {
 public:
  enum class State { Idle, Computing, Ready, Failed };

  ~BooleanTool();
  // Starts on two objects of the scene (their meshes are copied, B's carried into A's coordinates: the
  // scene may change). The results are in A's coordinates and take A's transform.
  void start(const Scene& scene, Entity a, Entity b);
  // Call once a frame: picks up a finished job.
  State poll();
  State state() const { return state_; }
  double seconds_running() const;
  double fraction_done() const { return progress_ ? progress_->fraction.load() : 0.0; }
  const std::string& error() const { return error_; }
  Entity a() const { return a_; }
  Entity b() const { return b_; }

  // The result shown (Ready): which one, and the scene as it would look with it applied (the scene
  // as it is while computing or after a failure). A result that could not be made (it would not be
  // a manifold) is named with its reason and cannot be shown.
  void show(BooleanOp op);
  void show_next();
  BooleanOp shown() const { return shown_; }
  const Mesh& result(BooleanOp op) const { return results_->get(op); }
  bool made(BooleanOp op) const { return results_ && results_->made(op); }
  const std::string& why_not(BooleanOp op) const { return results_->errors[int(op)]; }
  Scene preview(const Scene& scene) const;

  // Applies the shown result (one command: remove both, add the result); back to Idle.
  void apply(Scene& scene, CommandStack& commands);
  // Stops a running job at its next check (within a fraction of a second) and goes back to Idle.
  void cancel();

 private:
  ObjectSpec result_spec(const Scene& scene) const;

  State state_ = State::Idle;
  Entity a_ = kNoEntity, b_ = kNoEntity;
  // Held by pointer: OpenMesh's meshes have no move, so a result passed by value is copied.
  std::future<std::shared_ptr<const BooleanResults>> job_;
  std::shared_ptr<BooleanProgress> progress_;
  std::shared_ptr<const BooleanResults> results_;
  BooleanOp shown_ = BooleanOp::Union;
  std::string error_;
  std::chrono::steady_clock::time_point started_;
};

// An object's mesh with its transform applied.
Mesh world_mesh(const Scene& scene, Entity e);
// The transform from an object's coordinates into those of `frame` (another object's): inverse(frame)
// times object, with a turn that is the identity or a quarter turn exact and the translation put on a
// 2^-20 mm grid where it is a rounding off it.
glm::dmat4 relative_transform(const Transform& frame, const Transform& object);
// An object's mesh in the coordinates of `frame` (what a Boolean between placed objects works on).
Mesh mesh_in_frame_of(const Scene& scene, Entity e, Entity frame);

}  // namespace airclay
