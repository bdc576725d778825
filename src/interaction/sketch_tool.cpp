#include "interaction/sketch_tool.hpp"

#include <array>
#include <chrono>

#include "core/bvh.hpp"
#include "core/error.hpp"
#include "modelling/sketch/network_tools.hpp"
#include "modelling/sketch/polyline.hpp"
#include "modelling/sketch/polyline_mesh.hpp"
#include "scene/components.hpp"

namespace airclay {
namespace {

constexpr double kTubeMm = 1.2;

// One sketch step: the network before and after.
class NetworkCommand : public Command {
 public:
  NetworkCommand(SketchTool& tool, CurveNetwork before, CurveNetwork after, std::string name)
      : tool_(tool), before_(std::move(before)), after_(std::move(after)), name_(std::move(name)) {}
  void apply(Scene&) override { tool_.set_network(after_); }
  void undo(Scene&) override { tool_.set_network(before_); }
  std::string name() const override { return name_; }

 private:
  SketchTool& tool_;
  CurveNetwork before_, after_;
  std::string name_;
};

void add_display_object(Scene& scene, const std::string& name, const std::shared_ptr<MeshAsset>& asset, glm::vec3 color) {
  if (!asset || asset->mesh.n_faces() == 0) return;
  ObjectSpec spec;
  spec.name = name;
  spec.mesh = asset;
  spec.color = color;
  assign_object(scene.registry, scene.registry.create(), spec);
}

}  // namespace

SketchTool::SketchTool() : builder_(std::make_unique<SurfaceBuilder>()) {}
SketchTool::~SketchTool() {
  if (job_.valid()) job_.wait();
  if (check_.valid()) check_.wait();
}

void SketchTool::begin_stroke() { stroke_.clear(); }

void SketchTool::adopt(const CurveNetwork& network, Entity shown_in) {
  forget();
  set_network(network);
  entity_ = shown_in;
}

void SketchTool::forget() {
  if (job_.valid()) job_.wait();
  if (check_.valid()) check_.wait();
  job_ = {};
  check_ = {};
  checked_ = {};
  builder_ = std::make_unique<SurfaceBuilder>();
  network_ = CurveNetwork{};
  built_revision_ = ++revision_;
  surface_.reset();
  entity_ = kNoEntity;
  stroke_.clear();
  selected_ = -1;
  recent_loops_.clear();
  ++loops_revision_;
  show_ = false;
  error_.clear();
  tubes_ = Tubes{};
}

void SketchTool::add_point(const glm::dvec3& p) {
  if (stroke_.empty() || glm::length(p - stroke_.back()) > 0.5) stroke_.push_back(p);
}

void SketchTool::set_network(const CurveNetwork& network) {
  network_ = network;
  ++revision_;
  selected_ = -1;  // indices may have moved
}

void SketchTool::select_near(const glm::dvec3& origin, const glm::dvec3& direction, double within_mm) {
  const glm::dvec3 d = glm::normalize(direction);
  selected_ = -1;
  double best = within_mm;
  for (std::size_t c = 0; c < network_.curves().size(); ++c)
    for (const glm::dvec3& p : network_.curves()[c].points) {
      const glm::dvec3 off = p - origin;
      const double distance = glm::length(off - d * glm::dot(off, d));
      if (glm::dot(off, d) > 0 && distance < best) best = distance, selected_ = int(c);
    }
}

void SketchTool::toggle_sharp_selected(Scene& scene, CommandStack& commands) {
  if (selected_ < 0) return;
  const int c = selected_;
  CurveNetwork after = network_;
  after.set_sharp(c, !after.curve(c).sharp);
  const std::string name = after.curve(c).sharp ? "sketch: curve sharp" : "sketch: curve smooth";
  change(scene, commands, std::move(after), name);
  selected_ = c;
}

const SketchSurface* SketchTool::current_surface() const {
  // Built from the network as it is: no rebuild under way and none due.
  return surface_ && !rebuilding() && built_revision_ == revision_ ? &surface_->surface : nullptr;
}

void SketchTool::open_face_at(Scene& scene, CommandStack& commands, const glm::dvec3& origin, const glm::dvec3& direction) {
  const SketchSurface* surface = current_surface();
  if (!surface) {
    error_ = "no surface to open a face in (yet)";
    return;
  }
  const FaceBvh bvh(surface->surface);
  Ray ray;
  ray.origin = to_vec3(origin);
  ray.direction = to_vec3(glm::normalize(direction));
  const std::optional<RayHit> hit = bvh.ray_cast(ray);
  if (!hit) {
    error_ = "no face under the cursor";
    return;
  }
  CurveNetwork after = network_;
  after.add_hole(surface->faces.faces.at(std::size_t(surface->face_of.at(std::size_t(hit->face.idx())))).curve_set());
  change(scene, commands, std::move(after), "sketch: open a face");
}

void SketchTool::close_holes(Scene& scene, CommandStack& commands) {
  if (network_.holes().empty()) return;
  CurveNetwork after = network_;
  while (!after.holes().empty()) after.remove_hole(0);
  change(scene, commands, std::move(after), "sketch: close the holes");
}

void SketchTool::flip(Scene& scene, CommandStack& commands) {
  CurveNetwork after = network_;
  after.set_flipped(!after.flipped());
  change(scene, commands, std::move(after), "sketch: flip the surface");
}

void SketchTool::delete_selected(Scene& scene, CommandStack& commands) {
  if (selected_ < 0) return;
  CurveNetwork after = network_;
  delete_curve(after, selected_);
  change(scene, commands, std::move(after), "sketch: delete curve");
}

void SketchTool::change(Scene& scene, CommandStack& commands, CurveNetwork after, const std::string& name) {
  commands.execute(std::make_unique<NetworkCommand>(*this, network_, std::move(after), name), scene);
  error_.clear();
}

void SketchTool::end_stroke(Scene& scene, CommandStack& commands) {
  std::vector<glm::dvec3> points = std::move(stroke_);
  stroke_.clear();
  if (points.size() < 2 || polyline_length(points) < 5) return;  // a click, not a stroke
  CurveNetwork after = network_;
  after.set_symmetry(modes.symmetry ? std::optional<SymmetryPlane>(SymmetryPlane{}) : std::nullopt);
  // Closed as the network takes it (ends within the snap distance, four snaps long at least), so a
  // loop the tool remembers for skinning is one the network made a loop of.
  const double snap = SketchOptions{}.snap_mm;
  const bool closed = is_closed_stroke(points, snap);
  if (modes.hole && !closed && glm::length(points.front() - points.back()) < snap) {
    error_ = "a hole's loop must be at least " + std::to_string(int(4 * snap)) + " mm round";
    notices_.push_back("hole not cut: " + error_);
    return;
  }
  if (modes.guide && !closed) {
    modes.guide = false;
    skin_last_loops(scene, commands, points);
    return;
  }
  try {
    if (modes.hole && closed) {
      cut_hole(after, points, {}, current_surface());  // the surface in hand, when it is this network's
      modes.hole = false;
      change(scene, commands, std::move(after), "sketch: hole");
    } else {
      add_stroke(after, points, modes.sharp);
      change(scene, commands, std::move(after), modes.sharp ? "sketch: sharp curve" : "sketch: curve");
    }
    if (closed) {
      glm::dvec3 centre(0.0);
      for (const glm::dvec3& p : points) centre += p;
      remember_loop({centre / double(points.size()), points});
    }
  } catch (const std::exception& e) {  // bad input, and anything else: the window goes on
    error_ = e.what();
    notices_.push_back("stroke not added: " + error_);
  }
}

void SketchTool::skin_last_loops(Scene& scene, CommandStack& commands, const std::vector<glm::dvec3>& guide) {
  if (recent_loops_.size() < 2) {
    error_ = "skinning needs two closed strokes (loops or holes) first";
    return;
  }
  CurveNetwork after = network_;
  try {
    SkinOptions skin;
    skin.guide = guide;
    skin_loops(after, cycle_near(after, recent_loops_[0].centre), cycle_near(after, recent_loops_[1].centre), skin);
    change(scene, commands, std::move(after), "sketch: skin");
    recent_loops_.clear();
    ++loops_revision_;
  } catch (const std::exception& e) {  // bad input, and anything else: the window goes on
    error_ = e.what();
  }
}

void SketchTool::remember_loop(RecentLoop loop) {
  recent_loops_.push_back(std::move(loop));
  if (recent_loops_.size() > 2) recent_loops_.erase(recent_loops_.begin());
  ++loops_revision_;
}

bool SketchTool::pick_loop(const glm::dvec3& origin, const glm::dvec3& direction) {
  try {
    const std::optional<NetworkFace> cycle = cycle_along_ray(network_, origin, direction);
    if (!cycle) {
      error_ = "no face or hole there to skin from (click into a hole or near a face's middle)";
      return false;
    }
    std::vector<glm::dvec3> outline = face_loop(network_, *cycle);
    outline.push_back(outline.front());
    remember_loop({cycle_centre(network_, *cycle), std::move(outline)});
    error_.clear();
    notices_.push_back("loop of " + std::to_string(cycle->sides.size()) + " sides picked for skinning (" +
                       std::to_string(recent_loops_.size()) + " of 2)");
    return true;
  } catch (const std::exception& e) {  // a network without faces: the window goes on
    error_ = e.what();
    return false;
  }
}

void SketchTool::clear(Scene& scene, CommandStack& commands) {
  if (network_.curves().empty()) return;
  change(scene, commands, CurveNetwork{}, "sketch: clear");
}

void SketchTool::poll(Scene& scene) {
  if (job_.valid() && job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    try {
      surface_ = std::make_shared<const Built>(job_.get());
      error_.clear();
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - job_started_).count();
      notices_.push_back("surface updated: " + status() + " in " + std::to_string(int(ms)) + " ms (" +
                         std::to_string(builder_->faces_rebuilt()) + " faces rebuilt)");
    } catch (const std::exception& e) {  // bad input, and anything else: the window goes on
      surface_.reset();
      error_ = e.what();
      notices_.push_back("no surface: " + error_);
    }
    show_ = true;
  }
  if (check_.valid() && check_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    checked_ = check_.get();
    if (checked() && !checked_.defects.empty()) notices_.push_back("the surface is not sound: " + describe_defects(checked_.defects));
  }
  if (!check_.valid() && surface_ && !checked())
    check_ = std::async(std::launch::async, [built = surface_] {
      Check check{built, {}};
      try {
        check.defects = surface_defects(built->network, built->surface);
      } catch (const std::exception& e) {  // a check that cannot finish says so as a defect
        check.defects.push_back({std::string("not checked: ") + e.what(), glm::dvec3(0.0)});
      }
      return check;
    });
  if (!job_.valid() && (built_revision_ != revision_ || built_levels_ != modes.levels)) {
    built_revision_ = revision_;
    built_levels_ = modes.levels;
    if (network_.curves().empty()) {
      if (surface_ || entity_ != kNoEntity) notices_.push_back("no curves");
      surface_.reset();
      show_ = true;
    } else {
      job_started_ = std::chrono::steady_clock::now();
      // One job at a time uses the builder: it keeps the faces the change did not reach.
      job_ = std::async(std::launch::async, [network = network_, levels = modes.levels, builder = builder_.get()] {
        return Built{builder->update(network, {levels, 4}), network};
      });
    }
  }
  if (!show_) return;
  show_ = false;
  // The surface into the scene's "sketch" object (made again if the user removed it).
  const bool alive = entity_ != kNoEntity && scene.registry.alive(entity_);
  if (!surface_) {
    if (alive) scene.registry.destroy(entity_);
    entity_ = kNoEntity;
    return;
  }
  auto asset = std::make_shared<MeshAsset>();
  asset->mesh = surface_->surface.surface;
  if (MeshComponent* mesh = alive ? scene.registry.get<MeshComponent>(entity_) : nullptr) {
    mesh->asset = asset;
    return;
  }
  ObjectSpec spec;
  spec.name = "sketch";
  spec.mesh = asset;
  spec.color = {0.85f, 0.8f, 0.7f};
  entity_ = scene.registry.create();
  assign_object(scene.registry, entity_, spec);
}

Scene SketchTool::preview(const Scene& scene, const std::optional<glm::dvec3>& drawing_point) const {
  Scene out = scene;
  if (drawing_point) {  // an octahedron, 3 mm
    auto marker = std::make_shared<MeshAsset>();
    std::vector<Mesh::VertexHandle> v;
    for (const glm::dvec3& d : {glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0),
                                glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1)})
      v.push_back(marker->mesh.add_vertex(to_vec3(*drawing_point + 3.0 * d)));
    for (const auto& [a, b, c] : {std::array{0, 2, 4}, std::array{2, 1, 4}, std::array{1, 3, 4}, std::array{3, 0, 4},
                                  std::array{2, 0, 5}, std::array{1, 2, 5}, std::array{3, 1, 5}, std::array{0, 3, 5}})
      marker->mesh.add_face(v[std::size_t(a)], v[std::size_t(b)], v[std::size_t(c)]);
    add_display_object(out, "drawing point", marker, {0.95f, 0.85f, 0.2f});
  }
  // The tubes are made again only when the network or the pick changed (a new mesh is a new upload).
  if (tubes_.revision != revision_ || tubes_.selected != selected_) {
    auto tube_asset = [](Mesh mesh) {
      auto asset = std::make_shared<MeshAsset>();
      asset->mesh = std::move(mesh);
      return asset;
    };
    tubes_.curves = tube_asset(curve_tubes(network_, kTubeMm, false));
    tubes_.sharp = tube_asset(curve_tubes(network_, kTubeMm, true));
    tubes_.picked = selected_ >= 0 ? tube_asset(polyline_tube(network_.curve(selected_).points, 2 * kTubeMm)) : nullptr;
    tubes_.revision = revision_;
    tubes_.selected = selected_;
  }
  add_display_object(out, "sketch curves", tubes_.curves, {0.2f, 0.45f, 0.95f});
  add_display_object(out, "sketch sharp curves", tubes_.sharp, {0.9f, 0.2f, 0.15f});
  add_display_object(out, "selected curve", tubes_.picked, {0.3f, 0.95f, 0.4f});
  // The loops a skin would join, drawn a little thicker than the curves.
  if (tubes_.loops_revision != loops_revision_) {
    std::vector<std::vector<glm::dvec3>> outlines;
    for (const RecentLoop& loop : recent_loops_) outlines.push_back(loop.outline);
    tubes_.loops = std::make_shared<MeshAsset>();
    tubes_.loops->mesh = polyline_tubes(outlines, 1.6 * kTubeMm);
    tubes_.loops_revision = loops_revision_;
  }
  add_display_object(out, "loops to skin", tubes_.loops, {0.95f, 0.6f, 0.15f});
  if (stroke_.size() >= 2) {
    auto asset = std::make_shared<MeshAsset>();
    asset->mesh = polyline_tube(stroke_, kTubeMm);
    add_display_object(out, "stroke", asset, {0.95f, 0.85f, 0.2f});
  }
  return out;
}

std::vector<std::string> SketchTool::take_notices() {
  std::vector<std::string> out = std::move(notices_);
  notices_.clear();
  return out;
}

const std::vector<SurfaceDefect>& SketchTool::defects() const {
  static const std::vector<SurfaceDefect> none;
  return checked() ? checked_.defects : none;
}

std::string SketchTool::status() const {
  std::string s = std::to_string(network_.curves().size()) + " curves";
  if (surface_) s += ", " + std::to_string(surface_->surface.faces.faces.size()) + " faces, surface " + std::to_string(surface_->surface.surface.n_faces()) + " quads";
  if (rebuilding()) s += " (updating...)";
  else if (surface_ && !checked()) s += " (checking...)";
  if (selected_ >= 0) s += "; curve " + std::to_string(selected_) + (network_.curve(selected_).sharp ? " (sharp)" : "") + " selected";
  if (!error_.empty()) s += "; " + error_;
  return s;
}

}  // namespace airclay
