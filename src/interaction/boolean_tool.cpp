#include "interaction/boolean_tool.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/mesh_build.hpp"
#include "modelling/self_intersection.hpp"
#include "scene/edit_commands.hpp"
#include "scene/scene_commands.hpp"

namespace airclay {

namespace {

// The mesh with an affine map applied; a mirroring map turns the faces inside out, so they are turned
// back and the mesh stays outward.
Mesh transformed_mesh(const Mesh& local, const glm::dmat4& to) {
  Mesh m = local;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    const glm::dvec4 q = to * glm::dvec4(p[0], p[1], p[2], 1.0);
    m.set_point(v, Vec3(q.x, q.y, q.z));
  }
  if (glm::determinant(glm::dmat3(to)) < 0) {  // a mirroring transform (the identity never is)
    Mesh flipped;
    for (auto v : m.vertices()) flipped.add_vertex(m.point(v));
    PolygonFaces faces;
    std::vector<int> c;
    for (auto f : m.faces()) {
      c.clear();
      for (auto v : m.fv_range(f)) c.push_back(v.idx());
      std::reverse(c.begin(), c.end());
      faces.add(c);
    }
    add_polygon_faces(flipped, faces);  // the same faces turned round: a manifold as m was
    return flipped;
  }
  m.update_normals();
  return m;
}

// A translation a rounding off a multiple of 2^-20 mm (under a micrometre) is put on it.
double snapped_to_grid(double t) {
  constexpr double kGrid = 1.0 / (1 << 20);
  const double on_grid = std::round(t / kGrid) * kGrid;
  return std::abs(t - on_grid) <= 1e-12 * std::max(1.0, std::abs(t)) ? on_grid : t;  // a thousand roundings
}

}  // namespace

Mesh world_mesh(const Scene& scene, Entity e) {
  return transformed_mesh(scene.registry.get<MeshComponent>(e)->asset->mesh, model_matrix(scene.registry, e));
}

glm::dmat4 relative_transform(const Transform& frame, const Transform& object) {
  // From the parts, not by inverting one product and multiplying by another: objects turned together
  // have one rotation, and conj(q) q is exactly the identity, so nothing but the translation carries
  // a rounding; that goes on a grid too fine to see.
  Transform turn;
  turn.rotation = glm::conjugate(frame.rotation) * object.rotation;
  const glm::dmat4 frame_turn = Transform{glm::dvec3(0.0), frame.rotation, glm::dvec3(1.0)}.matrix();
  glm::dvec3 shift = glm::transpose(glm::dmat3(frame_turn)) * (object.translation - frame.translation) / frame.scale;
  for (int k = 0; k < 3; ++k) shift[k] = snapped_to_grid(shift[k]);
  // inverse(S_frame) R S_object entry by entry, one division each: equal scales give exactly R.
  const glm::dmat4 r = turn.matrix();
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) m[c][k] = r[c][k] * object.scale[c] / frame.scale[k];
  m[3] = glm::dvec4(shift, 1.0);
  return m;
}

Mesh mesh_in_frame_of(const Scene& scene, Entity e, Entity frame) {
  if (e == frame) {  // as stored, to the bit
    Mesh m = scene.registry.get<MeshComponent>(e)->asset->mesh;
    m.update_normals();
    return m;
  }
  const Transform none{};
  const auto* t_frame = scene.registry.get<Transform>(frame);
  const auto* t_object = scene.registry.get<Transform>(e);
  return transformed_mesh(scene.registry.get<MeshComponent>(e)->asset->mesh,
                          relative_transform(t_frame ? *t_frame : none, t_object ? *t_object : none));
}

BooleanTool::~BooleanTool() { cancel(); }

void BooleanTool::start(const Scene& scene, Entity a, Entity b) {
  cancel();
  a_ = a;
  b_ = b;
  started_ = std::chrono::steady_clock::now();
  progress_ = std::make_shared<BooleanProgress>();
  const auto* name_a = scene.registry.get<Name>(a);
  const auto* name_b = scene.registry.get<Name>(b);
  // In A's own coordinates, B carried into them: objects placed flush and turned together meet there
  // as exactly as they were built (in world coordinates a general turn leaves their shared faces a
  // rounding off coplanar). The result keeps A's transform.
  job_ = std::async(std::launch::async, [ma = mesh_in_frame_of(scene, a, a), mb = mesh_in_frame_of(scene, b, a),
                                         progress = progress_,
                                         na = name_a ? name_a->value : std::string("the first object"),
                                         nb = name_b ? name_b->value : std::string("the second object")] {
    // As the CLI does: an object crossing itself would carry the crossing into every result. Checked
    // beside the Boolean, so the preview waits for the longest of the three, not their sum.
    SelfCrossingCheck crossings(ma, mb);
    std::shared_ptr<const BooleanResults> results;
    try {
      results.reset(new BooleanResults(boolean_all(ma, mb, progress.get())));  // built in place, not copied
    } catch (const InsideOutInput& e) {
      throw InputError((e.mesh == 0 ? na : nb) + " is " + e.detail);
    }
    if (const auto crossing = crossings.get())
      throw InputError((crossing->mesh == 0 ? na : nb) + " crosses itself (faces " + std::to_string(crossing->faces.first) +
                       " and " + std::to_string(crossing->faces.second) + "): a Boolean of it would carry the crossing along");
    return results;
  });
  state_ = State::Computing;
}

BooleanTool::State BooleanTool::poll() {
  if (state_ != State::Computing || job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return state_;
  try {
    results_ = job_.get();
    state_ = State::Ready;
    if (std::none_of(std::begin(kBooleanOps), std::end(kBooleanOps), [&](BooleanOp op) { return results_->made(op); })) {
      error_ = results_->errors[0];
      state_ = State::Failed;
    } else if (!results_->made(shown_)) {
      show_next();
    }
  } catch (const std::exception& e) {
    error_ = e.what();
    state_ = State::Failed;
  }
  return state_;
}

void BooleanTool::show(BooleanOp op) {
  if (made(op)) shown_ = op;
}

void BooleanTool::show_next() {
  for (int k = 1; k <= 4; ++k)
    if (const auto op = BooleanOp((int(shown_) + k) % 4); made(op)) {
      shown_ = op;
      return;
    }
}

double BooleanTool::seconds_running() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

ObjectSpec BooleanTool::result_spec(const Scene& scene) const {
  ObjectSpec spec = snapshot_object(scene.registry, a_);
  const auto* nb = scene.registry.get<Name>(b_);
  const char* sign = shown_ == BooleanOp::Union ? " + " : shown_ == BooleanOp::Intersection ? " & " : " - ";
  spec.name = shown_ == BooleanOp::BMinusA ? (nb ? nb->value : "b") + sign + spec.name
                                           : spec.name + sign + (nb ? nb->value : "b");
  spec.mesh = std::make_shared<MeshAsset>();
  spec.mesh->mesh = results_->get(shown_);
  // spec.transform is A's: the result is in A's coordinates.
  spec.selected = true;
  return spec;
}

Scene BooleanTool::preview(const Scene& scene) const {
  Scene out;
  out.camera = scene.camera;
  out.settings = scene.settings;
  const bool ready = state_ == State::Ready && scene.registry.alive(a_) && scene.registry.alive(b_);
  for (Entity e : scene.objects())
    if (!ready || (e != a_ && e != b_)) assign_object(out.registry, out.registry.create(), snapshot_object(scene.registry, e));
  if (ready) assign_object(out.registry, out.registry.create(), result_spec(scene));
  return out;
}

void BooleanTool::apply(Scene& scene, CommandStack& commands) {
  if (state_ != State::Ready || !scene.registry.alive(a_) || !scene.registry.alive(b_)) return;
  auto group = std::make_unique<CommandGroup>(std::string("boolean ") + to_string(shown_));
  const ObjectSpec spec = result_spec(scene);
  group->add(std::make_unique<RemoveObjectCommand>(a_));
  group->add(std::make_unique<RemoveObjectCommand>(b_));
  group->add(std::make_unique<AddObjectCommand>(spec));
  commands.execute(std::move(group), scene);
  cancel();
}

void BooleanTool::cancel() {
  if (progress_) progress_->cancel = true;
  if (job_.valid()) job_.wait();  // the kernel stops at its next check
  job_ = {};
  progress_.reset();
  results_.reset();
  error_.clear();
  state_ = State::Idle;
}

}  // namespace airclay
