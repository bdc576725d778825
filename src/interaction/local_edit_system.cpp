#include "interaction/local_edit_system.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "input/working_volume.hpp"
#include "interaction/grab_system.hpp"
#include "interaction/hand_space.hpp"
#include "modelling/cut_out.hpp"
#include "modelling/patch_transform.hpp"
#include "scene/scene_commands.hpp"

namespace airclay {
namespace {

std::string name_of(const Scene& scene, Entity e) {
  const auto* n = scene.registry.get<Name>(e);
  return n && !n->value.empty() ? n->value : "the object";
}

const Mesh& mesh_of(const Scene& scene, Entity e) { return scene.registry.get<MeshComponent>(e)->asset->mesh; }

std::vector<Entity> objects_with_selection(const Scene& scene) {
  std::vector<Entity> out;
  for (Entity e : scene.objects())
    if (selected_vertices(scene.registry, e)) out.push_back(e);
  return out;
}

void execute(CommandStack& commands, Scene& scene, std::unique_ptr<CommandGroup> group, std::size_t size) {
  if (size > 0) commands.execute(std::move(group), scene);
}

// Scaling by f along the unit world axis a about the point c.
glm::dmat4 axial_scale(const glm::dvec3& c, const glm::dvec3& a, double f) {
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[j][i] += (f - 1.0) * a[i] * a[j];
  const glm::dvec3 shift = c - glm::dvec3(m * glm::dvec4(c, 1.0));
  m[3] = glm::dvec4(shift, 1.0);
  return m;
}

}  // namespace

void LocalEditSystem::set_sphere_radius(double r) { radius_ = std::clamp(r, kMinSphereRadius, kMaxSphereRadius); }

LocalEditSystem::LiveMesh& LocalEditSystem::live(Entity e, Scene& scene) {
  auto it = live_.find(e);
  if (it != live_.end()) return it->second;
  LiveMesh l;
  l.from = scene.registry.get<MeshComponent>(e)->asset;
  l.working = editable_copy(*l.from);
  scene.registry.emplace(e, MeshComponent{l.working});
  return live_.emplace(e, l).first->second;
}

void LocalEditSystem::commit_meshes(Scene& scene, CommandStack& commands, const std::string& name) {
  auto group = std::make_unique<CommandGroup>(name);
  std::size_t n = 0;
  for (auto& [e, l] : live_) {
    if (!scene.registry.alive(e)) continue;
    scene.registry.emplace(e, MeshComponent{l.from});  // the command applies the edit
    group->add(std::make_unique<SetMeshCommand>(e, l.from, l.working, name));
    ++n;
  }
  live_.clear();
  execute(commands, scene, std::move(group), n);
}

void LocalEditSystem::finish(Scene& scene, CommandStack& commands) {
  end_painting(scene, commands);
  if (!live_.empty()) commit_meshes(scene, commands, live_name_);
  patch_pose_ = HandPose::Unknown;
}

void LocalEditSystem::select_plane(const Hand& hand, double yaw, bool select, Scene& scene, CommandStack& commands) {
  const glm::dvec3 palm = device_to_scene(hand.palm_position, yaw);
  glm::dvec3 n = device_direction_to_scene(hand.palm_normal, yaw);
  n = glm::length(n) > 1e-12 ? glm::normalize(n) : glm::dvec3(0, -1, 0);
  shapes_.push_back({ToolShape::Kind::Plane, palm, n, kPlaneCueHalfSide, select});
  if (!select) return;
  const Entity target = nearest_object(scene, palm);
  if (target == kNoEntity) return;
  const VertexSelection s = select_vertices(mesh_of(scene, target), model_matrix(scene.registry, target), PlaneRegion{n, glm::dot(n, palm)});
  if (s.empty()) notices_.push_back("select by plane: no vertex of " + name_of(scene, target) + " is on the palm's side");
  const auto* now = scene.registry.get<SelectedVertices>(target);
  if (now ? now->vertices != s : !s.empty())
    commands.execute(std::make_unique<SetVertexSelectionCommand>(target, s), scene);
}

void LocalEditSystem::select_sphere(const glm::dvec3& tip, bool select, Scene& scene, CommandStack& commands) {
  shapes_.push_back({ToolShape::Kind::Sphere, tip, {0, 1, 0}, radius_, select});
  if (!select) {
    end_painting(scene, commands);
    return;
  }
  if (painting_ == kNoEntity || !scene.registry.alive(painting_)) {
    painting_ = nearest_object(scene, tip);
    if (painting_ == kNoEntity) return;
    const VertexSelection* before = selected_vertices(scene.registry, painting_);
    paint_before_ = before ? *before : VertexSelection{};
  }
  // Painted live while Enter is held; one command for the whole stroke.
  const VertexSelection* now = selected_vertices(scene.registry, painting_);
  const VertexSelection inside =
      select_vertices(mesh_of(scene, painting_), model_matrix(scene.registry, painting_), SphereRegion{tip, radius_});
  VertexSelection merged = merge_selections(now ? *now : VertexSelection{}, inside);
  scene.registry.emplace(painting_, SelectedVertices{std::move(merged)});
}

void LocalEditSystem::end_painting(Scene& scene, CommandStack& commands) {
  if (painting_ == kNoEntity) return;
  const Entity e = painting_;
  painting_ = kNoEntity;
  if (!scene.registry.alive(e)) return;
  const VertexSelection* now = selected_vertices(scene.registry, e);
  VertexSelection to = now ? *now : VertexSelection{};
  if (paint_before_.empty()) scene.registry.remove<SelectedVertices>(e);
  else scene.registry.emplace(e, SelectedVertices{paint_before_});
  if (to != paint_before_) commands.execute(std::make_unique<SetVertexSelectionCommand>(e, std::move(to)), scene);
}

void LocalEditSystem::patch(const HandFrame& frame, const Hand& hand, HandPose pose,
                            const std::vector<Gesture>& gestures, double yaw, Scene& scene, CommandStack& commands) {
  const glm::dvec3 palm = device_to_scene(hand.palm_position, yaw);
  const double dt = frame.t - last_t_;
  const HandPose previous = patch_pose_;
  last_t_ = frame.t;
  const glm::dvec3 palm_moved = palm - last_palm_;
  last_palm_ = palm;
  patch_pose_ = pose;
  if (previous != pose && !live_.empty()) commit_meshes(scene, commands, live_name_);
  const std::vector<Entity> targets = objects_with_selection(scene);
  if (targets.empty()) return;

  auto apply = [&](const std::string& name, auto world_map) {
    live_name_ = name;
    for (Entity e : targets) {
      LiveMesh& l = live(e, scene);
      const VertexSelection& s = *selected_vertices(scene.registry, e);
      const glm::dmat4 model = model_matrix(scene.registry, e);
      const glm::dvec3 centre = glm::dvec3(model * glm::dvec4(selection_barycentre(l.working->mesh, s), 1.0));
      transform_vertices(l.working->mesh, s, model, world_map(centre));
      ++l.working->revision;
    }
  };
  if (pose == HandPose::Fist && previous == HandPose::Fist && glm::length(palm_moved) > 0)
    apply("move vertices", [&](const glm::dvec3&) { return glm::translate(glm::dmat4(1.0), palm_moved); });
  if (pose == HandPose::FourFingers && previous == HandPose::FourFingers) {
    const glm::dquat turn = tilt_rotation(hand, yaw, dt);
    if (turn != glm::dquat(1, 0, 0, 0))
      apply("turn vertices", [&](const glm::dvec3& c) { return about_centre(c, turn, glm::dvec3(1.0), glm::dvec3(0.0)); });
  }
  for (const Gesture& g : gestures) {
    if (g.hand_id != hand.id || g.type != GestureType::Circle) continue;
    if (pose != HandPose::Pointing && pose != HandPose::TwoFingers) continue;
    const double f = circle_factor(g);
    const glm::dvec3 axis = pointing_axis(hand, yaw);
    apply("scale vertices", [&](const glm::dvec3& c) {
      return pose == HandPose::TwoFingers ? axial_scale(c, axis, f)
                                          : about_centre(c, glm::dquat(1, 0, 0, 0), glm::dvec3(f), glm::dvec3(0.0));
    });
    commit_meshes(scene, commands, live_name_);  // one circle, one step
  }
}

void LocalEditSystem::magnet(const glm::dvec3& tip, MagnetMode mode, double t, Scene& scene, CommandStack& commands) {
  ToolShape shape{ToolShape::Kind::Sphere, tip, {0, 1, 0}, radius_, false};
  const SphereRegion sphere{tip, radius_};
  Entity target = nearest_object(scene, tip);
  if (target != kNoEntity && distance_to(world_bounds(scene.registry, target), tip) > radius_) target = kNoEntity;
  if (!live_.empty() && (target == kNoEntity || !live_.count(target)) && t - last_touch_ > kStrokePause)
    commit_meshes(scene, commands, live_name_);
  if (target != kNoEntity) {
    const glm::dmat4 model = model_matrix(scene.registry, target);
    // Copy the mesh only once the sphere really reaches a vertex.
    if (live_.count(target) || !select_vertices(mesh_of(scene, target), model, sphere).empty()) {
      if (!live_.empty() && !live_.count(target)) commit_meshes(scene, commands, live_name_);
      live_name_ = mode == MagnetMode::Sculpt ? "sculpt" : "extrude";
      LiveMesh& l = live(target, scene);
      const MagnetResult r = apply_magnet(l.working->mesh, model, sphere, mode);
      if (!r.moved.empty()) {
        ++l.working->revision;
        last_touch_ = t;
        shape.active = true;
      }
    }
  }
  shapes_.push_back(shape);
}

void LocalEditSystem::cut(bool split, Scene& scene, CommandStack& commands) {
  const std::vector<Entity> targets = objects_with_selection(scene);
  if (targets.empty()) {
    notices_.push_back("cut out: no vertices are selected (select them with F3 or F4 and Enter first)");
    return;
  }
  auto group = std::make_unique<CommandGroup>(split ? "split off" : "cut out");
  std::size_t n = 0;
  for (Entity e : targets) {
    const MeshAssetPtr asset = scene.registry.get<MeshComponent>(e)->asset;
    CutOut c = cut_out(asset->mesh, *selected_vertices(scene.registry, e));
    if (c.removed_faces == 0) {
      notices_.push_back("cut out: no face of " + name_of(scene, e) + " has all its vertices selected");
      continue;
    }
    if (c.kept.n_faces() == 0 && split) {
      notices_.push_back("split off: all of " + name_of(scene, e) + " is selected, nothing would stay");
      continue;
    }
    group->add(std::make_unique<SetVertexSelectionCommand>(e, VertexSelection{}));
    if (c.kept.n_faces() == 0) {
      group->add(std::make_unique<RemoveObjectCommand>(e));
    } else {
      auto kept = std::make_shared<MeshAsset>();
      kept->mesh = std::move(c.kept);
      group->add(std::make_unique<SetMeshCommand>(e, asset, kept, "cut out"));
    }
    if (split) {
      ObjectSpec part = snapshot_object(scene.registry, e);
      part.name += " part";
      part.selected = false;
      part.mesh = std::make_shared<MeshAsset>();
      part.mesh->mesh = std::move(c.removed);
      group->add(std::make_unique<AddObjectCommand>(std::move(part)));
    }
    ++n;
  }
  execute(commands, scene, std::move(group), n);
}

void LocalEditSystem::update(const HandFrame& frame, Tool tool, const PoseTracker& poses,
                             const std::vector<Gesture>& gestures, Scene& scene, CommandStack& commands) {
  shapes_.clear();
  const double yaw = scene_yaw(scene);
  const Hand* hand = nullptr;
  for (const Hand& h : frame.hands)
    if (h.finger(FingerType::Index)) {
      hand = &h;
      break;
    }
  if (frame.pressed(kClearSelectionKey) || frame.pressed(kCutRemoveKey) || frame.pressed(kCutSplitKey))
    finish(scene, commands);
  if (frame.pressed(kClearSelectionKey)) {
    auto group = std::make_unique<CommandGroup>("clear vertex selection");
    std::size_t n = 0;
    for (Entity e : objects_with_selection(scene)) {
      group->add(std::make_unique<SetVertexSelectionCommand>(e, VertexSelection{}));
      ++n;
    }
    execute(commands, scene, std::move(group), n);
  }
  if (frame.pressed(kCutRemoveKey)) cut(false, scene, commands);
  if (frame.pressed(kCutSplitKey)) cut(true, scene, commands);
  if (!hand) {
    finish(scene, commands);  // the hand left: commit what it was doing, where it is
    return;
  }
  const glm::dvec3 tip = device_to_scene(hand->finger(FingerType::Index)->tip, yaw);
  const HandPose pose = poses.pose(hand->id);
  if (uses_sphere(tool))
    for (const Gesture& g : gestures)
      if (g.hand_id == hand->id && g.type == GestureType::Circle) set_sphere_radius(radius_ * circle_factor(g));
  if (tool != Tool::SelectSphere) end_painting(scene, commands);
  switch (tool) {
    case Tool::SelectPlane: select_plane(*hand, yaw, frame.pressed(kSelectKey), scene, commands); break;
    case Tool::SelectSphere: select_sphere(tip, frame.pressed(kSelectKey), scene, commands); break;
    case Tool::Patch: patch(frame, *hand, pose, gestures, yaw, scene, commands); break;
    case Tool::Sculpt:
    case Tool::Extrude:
      if (pose == HandPose::Pointing && classify_pose(*hand) == HandPose::Pointing)
        magnet(tip, tool == Tool::Sculpt ? MagnetMode::Sculpt : MagnetMode::Extrude, frame.t, scene, commands);
      else if (pose == HandPose::Pointing)  // the fingers are changing shape: hold still
        shapes_.push_back({ToolShape::Kind::Sphere, tip, {0, 1, 0}, radius_, false});
      else {
        finish(scene, commands);
        shapes_.push_back({ToolShape::Kind::Sphere, tip, {0, 1, 0}, radius_, false});
      }
      break;
    default: break;
  }
}

}  // namespace airclay
