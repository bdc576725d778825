#include "interaction/deform_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "interaction/hand_space.hpp"
#include "interaction/tools.hpp"

namespace airclay {
namespace {

const MeshAssetPtr* asset_of(const Scene& scene, Entity e) {
  const auto* m = scene.registry.get<MeshComponent>(e);
  return m && m->asset ? &m->asset : nullptr;
}

std::string name_of(const Scene& scene, Entity e) {
  const auto* n = scene.registry.get<Name>(e);
  return n && !n->value.empty() ? n->value : "object " + std::to_string(e);
}

bool complete(const DeformationRegions* r) { return r && !r->fixed.empty() && !r->handle.empty(); }

// An orthonormal frame of the palm in scene space (direction, normal, their cross product): its change
// since the grip is how the hand turned.
glm::dmat3 palm_frame(const Hand& hand, double yaw) {
  glm::dvec3 d = device_direction_to_scene(hand.direction, yaw), n = device_direction_to_scene(hand.palm_normal, yaw);
  d = glm::length(d) > 1e-12 ? glm::normalize(d) : glm::dvec3(0, 0, -1);
  n -= glm::dot(n, d) * d;
  n = glm::length(n) > 1e-12 ? glm::normalize(n) : glm::dvec3(0, -1, 0);
  return glm::dmat3(d, n, glm::cross(d, n));
}

// Handles numbered 0, 1, ... in order of first appearance of their numbers, none empty; one handle
// as no groups at all.
void compact_groups(DeformationRegions& r) {
  if (r.handle_group.empty()) return;
  std::vector<int> renumber(std::size_t(*std::max_element(r.handle_group.begin(), r.handle_group.end())) + 1, -1);
  int next = 0;
  for (int g : r.handle_group)
    if (renumber[std::size_t(g)] < 0) renumber[std::size_t(g)] = next++;
  for (int& g : r.handle_group) g = renumber[std::size_t(g)];
  if (next <= 1) r.handle_group.clear();
}

VertexSelection minus(const VertexSelection& a, const VertexSelection& b) {
  VertexSelection out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

void write_positions(Mesh& mesh, const std::vector<Vec3>& p) {
  for (auto v : mesh.vertices()) mesh.set_point(v, p[std::size_t(v.idx())]);
}

DeformationEnergy next_energy(DeformationEnergy e) {
  switch (e) {
    case DeformationEnergy::Total: return DeformationEnergy::Membrane;
    case DeformationEnergy::Membrane: return DeformationEnergy::Bending;
    case DeformationEnergy::Bending: return DeformationEnergy::Combined;
    case DeformationEnergy::Combined: return DeformationEnergy::Total;
    case DeformationEnergy::TotalThesis: return DeformationEnergy::Total;
  }
  return DeformationEnergy::Total;
}

}  // namespace

DeformSystem::DeformSystem() { options_.detail = true; }  // the defaults: total energy, detail
DeformSystem::~DeformSystem() = default;

DeformSystem::Session* DeformSystem::session_for(Entity e, Scene& scene) {
  const DeformationRegions* regions = deformation_regions(scene.registry, e);
  const MeshAssetPtr* asset = asset_of(scene, e);
  if (!complete(regions) || !asset) return nullptr;
  for (auto& s : sessions_)
    if (s->entity == e && s->shown == *asset && s->regions == *regions && s->options.energy == options_.energy &&
        s->options.detail == options_.detail)
      return s.get();
  // Something changed (regions, options, an undo, another tool's edit): start again from this mesh.
  std::erase_if(sessions_, [&](const auto& s) { return s->entity == e && s.get() != dragging_; });
  auto s = std::make_unique<Session>();
  s->entity = e;
  s->rest = s->shown = *asset;
  s->regions = *regions;
  s->options = options_;
  s->handles.assign(std::size_t(regions->handle_count()), glm::dmat4(1.0));
  s->job = std::async(std::launch::async,
                      [rest = s->rest, fixed = regions->fixed, handle = regions->handle, o = options_] {
                        return std::make_shared<const Deformer>(rest->mesh, fixed, handle, o);
                      })
               .share();
  if (s->rest->mesh.n_vertices() > kProxyAbove && options_.detail)  // linear solves are cheap at any size
    s->proxy_job = std::async(std::launch::async,
                              [rest = s->rest, fixed = regions->fixed, handle = regions->handle, o = options_] {
                                return std::make_shared<const ProxyDeformer>(rest->mesh, fixed, handle, o);
                              })
                       .share();
  sessions_.push_back(std::move(s));
  return sessions_.back().get();
}

namespace {

// The job's result once it is done; a failure said once (the job is then dropped: tried again when the
// regions or options change).
template <class T>
void take(std::shared_future<std::shared_ptr<const T>>& job, std::shared_ptr<const T>& out, std::vector<std::string>& notices) {
  if (out || !job.valid() || job.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  try {
    out = job.get();
  } catch (const DeformationError& e) {
    notices.push_back("deform: " + std::string(e.what()));
    job = {};
  }
}

}  // namespace

bool DeformSystem::ready(Session& s) {
  take(s.job, s.deformer, notices_);
  take(s.proxy_job, s.proxy, notices_);
  if (!s.live && (s.proxy || (s.deformer && !s.proxy_job.valid())))
    s.live = std::make_unique<LiveDrag>(s.proxy, s.deformer, s.regions.handle_group);
  if (s.live && s.deformer && !s.live->has_full()) s.live->set_full(s.deformer);
  return s.live != nullptr;
}

void DeformSystem::set_region(Region kind, Scene& scene, CommandStack& commands) {
  const bool fixed = kind == Region::Fixed;
  auto group = std::make_unique<CommandGroup>(fixed ? "set fixed region" : kind == Region::Handle ? "set handle region" : "add a handle");
  for (Entity e : scene.objects()) {
    const VertexSelection* selection = selected_vertices(scene.registry, e);
    if (!selection) continue;
    const DeformationRegions* now = deformation_regions(scene.registry, e);
    DeformationRegions r = now ? *now : DeformationRegions{};
    r.vertex_count = (*asset_of(scene, e))->mesh.n_vertices();
    if (fixed) {
      r.fixed = *selection;
      const DeformationRegions before = r;
      r.handle.clear(), r.handle_group.clear();
      for (std::size_t k = 0; k < before.handle.size(); ++k)  // the handles keep what the fixed region does not take
        if (!std::binary_search(selection->begin(), selection->end(), before.handle[k])) {
          r.handle.push_back(before.handle[k]);
          if (!before.handle_group.empty()) r.handle_group.push_back(before.handle_group[k]);
        }
      compact_groups(r);
    } else if (kind == Region::Handle || r.handle.empty()) {
      r.handle = *selection;
      r.handle_group.clear();
      r.fixed = minus(r.fixed, *selection);
    } else {  // another handle: the selection, taken from the fixed region and from the other handles
      const int added = r.handle_count();
      std::vector<std::pair<int, int>> vertex_group;
      for (std::size_t k = 0; k < r.handle.size(); ++k)
        if (!std::binary_search(selection->begin(), selection->end(), r.handle[k]))
          vertex_group.emplace_back(r.handle[k], r.handle_group.empty() ? 0 : r.handle_group[k]);
      for (int v : *selection) vertex_group.emplace_back(v, added);
      std::sort(vertex_group.begin(), vertex_group.end());
      r.handle.clear(), r.handle_group.clear();
      for (const auto& [v, g] : vertex_group) r.handle.push_back(v), r.handle_group.push_back(g);
      r.fixed = minus(r.fixed, *selection);
      compact_groups(r);
    }
    const std::string what = kind == Region::Fixed                              ? "fixed region"
                             : kind == Region::Handle || r.handle_count() == 1 ? "handle region"
                                                                               : "handle " + std::to_string(r.handle_count());
    last_ = what + ": " + std::to_string(selection->size()) + " vertices of " + name_of(scene, e);
    group->add(std::make_unique<SetDeformationRegionsCommand>(e, std::move(r)));
    group->add(std::make_unique<SetVertexSelectionCommand>(e, VertexSelection{}));  // the next one starts empty
  }
  if (group->empty()) {
    notices_.push_back("deform: select vertices first (F3 or F4), then R makes them the fixed region, Enter the handle "
                       "(Shift+Enter another handle)");
    return;
  }
  commands.execute(std::move(group), scene);
}

void DeformSystem::follow(const Hand& hand, double yaw, const Scene& scene) {
  Session& s = *dragging_;
  // The palm's motion and turn since the grip, about H's barycentre where the grip found it (world).
  const glm::dvec3 palm = device_to_scene(hand.palm_position, yaw);
  const glm::dmat4 model = model_matrix(scene.registry, s.entity);
  const glm::dvec3 rest_centre = handle_rest_centre(s, grip_group_);
  const glm::dvec3 centre(model * grip_handle_ * glm::dvec4(rest_centre, 1.0));
  const glm::dmat3 turn = palm_frame(hand, yaw) * glm::transpose(grip_frame_);
  const glm::dmat4 world = glm::translate(glm::dmat4(1.0), centre + (palm - grip_palm_)) * glm::dmat4(turn) *
                           glm::translate(glm::dmat4(1.0), -centre);
  s.handles[std::size_t(grip_group_)] = glm::inverse(model) * world * model * grip_handle_;
}

void DeformSystem::show(Scene& scene) {
  Session& s = *dragging_;
  if (!working_) {  // the system is ready: H catches up with the hand's motion since the fist
    working_ = editable_copy(*s.shown);
    scene.registry.emplace(s.entity, MeshComponent{working_});
    last_ = "dragging the handle of " + name_of(scene, s.entity);
    if (s.proxy) last_ += " (frames on a proxy of " + std::to_string(s.proxy->coarse_vertex_count()) + " vertices)";
  }
  const auto t0 = std::chrono::steady_clock::now();
  write_positions(working_->mesh, s.live->frame(s.handles));
  update_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++working_->revision;
}

void DeformSystem::finish(Scene& scene, CommandStack& commands) {
  fist_ = false;
  Session* s = std::exchange(dragging_, nullptr);
  MeshAssetPtr working = std::exchange(working_, nullptr);
  if (!s || !scene.registry.alive(s->entity)) return;
  if (!working && s->handles[std::size_t(grip_group_)] == grip_handle_) return;  // let go before anything moved
  // The full system converges the drag: wait for it if it is still being prepared, so the drag is not lost.
  if (!s->deformer) {
    if (!s->job.valid()) return;
    s->job.wait();
    ready(*s);
    if (!s->deformer) return;
  }
  if (!working) working = editable_copy(*s->shown);
  // Converge where the hand let go, then one undoable step from the mesh the drag began on. (Let go
  // before the proxy was ready: from the full system's own start.)
  DeformationReport report;
  LiveDrag direct(nullptr, s->deformer);
  LiveDrag& live = s->live ? *s->live : direct;
  write_positions(working->mesh, live.converge(s->handles, kReleaseAlternations, &report));
  working->mesh.update_normals();
  ++working->revision;
  scene.registry.emplace(s->entity, MeshComponent{s->shown});  // the command applies the edit
  commands.execute(std::make_unique<SetMeshCommand>(s->entity, s->shown, working, "deform"), scene);
  s->shown = working;
  // Whether the release's alternations reached the tolerance, said rather than hidden.
  const bool converged = !s->options.detail || report.last_change < s->options.tolerance;
  char line[200];
  if (converged)
    std::snprintf(line, sizeof line, "deformed %s (%.1f ms a live update%s)", name_of(scene, s->entity).c_str(), update_ms_,
                  s->proxy ? " on its proxy" : "");
  else
    std::snprintf(line, sizeof line, "deformed %s (%.1f ms a live update%s; not converged: %.1e of its size a step)",
                  name_of(scene, s->entity).c_str(), update_ms_, s->proxy ? " on its proxy" : "", report.last_change);
  last_ = line;
}

void DeformSystem::update(const HandFrame& frame, const PoseTracker& poses, Scene& scene, CommandStack& commands) {
  const bool energy = frame.pressed(kNextEnergyKey), detail = frame.pressed(kDetailKey);
  const bool fixed = frame.pressed(kFixedRegionKey), handle = frame.pressed(kSelectKey), another = frame.pressed(kAddHandleKey);
  if (energy || detail || fixed || handle || another) finish(scene, commands);
  if (energy) options_.energy = next_energy(options_.energy);
  if (detail) options_.detail = !options_.detail;
  if (fixed) set_region(Region::Fixed, scene, commands);
  if (handle) set_region(Region::Handle, scene, commands);
  if (another) set_region(Region::AnotherHandle, scene, commands);
  // Factorise for every object with both regions now, so a fist finds the system ready.
  for (Entity e : scene.objects())
    if (!(dragging_ && dragging_->entity == e))  // a drag shows its working copy, not a committed mesh
      if (Session* s = session_for(e, scene)) ready(*s);

  const Hand* hand = frame.hands.empty() ? nullptr : &frame.hands.front();
  const HandPose pose = hand ? poses.pose(hand->id) : HandPose::Unknown;
  if (pose != HandPose::Fist) {
    finish(scene, commands);
    return;
  }
  const double yaw = scene_yaw(scene);
  if (!fist_) {  // a new fist: the object with regions nearest the palm
    fist_ = true;
    const glm::dvec3 palm = device_to_scene(hand->palm_position, yaw);
    double best = 1e300;
    for (Entity e : scene.objects()) {
      const double d = distance_to(world_bounds(scene.registry, e), palm);
      if (d < best && complete(deformation_regions(scene.registry, e))) best = d, dragging_ = session_for(e, scene);
    }
    // The grip is where the fist was made, even if the system is still being prepared: the motion
    // made meanwhile is not lost (and a replayed session ends the same whatever the machine's speed).
    grip_palm_ = palm;
    grip_frame_ = palm_frame(*hand, yaw);
    if (dragging_) {  // of its handles, the one whose centre is nearest the palm
      const glm::dmat4 model = model_matrix(scene.registry, dragging_->entity);
      grip_group_ = 0;
      double nearest = 1e300;
      for (std::size_t g = 0; g < dragging_->handles.size(); ++g) {
        const glm::dvec3 centre(model * dragging_->handles[g] * glm::dvec4(handle_rest_centre(*dragging_, int(g)), 1.0));
        if (glm::length(centre - palm) < nearest) nearest = glm::length(centre - palm), grip_group_ = int(g);
      }
      grip_handle_ = dragging_->handles[std::size_t(grip_group_)];
    }
    if (!dragging_)
      notices_.push_back("deform: no object has both regions; select vertices, R makes them fixed, Enter the handle");
  }
  if (!dragging_) return;
  follow(*hand, yaw, scene);
  if (ready(*dragging_)) show(scene);
}

glm::dvec3 DeformSystem::handle_rest_centre(const Session& s, int group) const {
  VertexSelection vertices;
  for (std::size_t k = 0; k < s.regions.handle.size(); ++k)
    if (s.regions.handle_group.empty() ? group == 0 : s.regions.handle_group[k] == group) vertices.push_back(s.regions.handle[k]);
  return selection_barycentre(s.rest->mesh, vertices);
}

std::string DeformSystem::status() const {
  std::string s = std::string("energy ") + to_string(options_.energy) + ", " +
                  (options_.detail ? "detail-preserving" : "linear") + " constraints (N, E)";
  if (dragging_ && !working_) return s + "; preparing the system...";
  if (!last_.empty()) s += "; " + last_;
  return s;
}

}  // namespace airclay
