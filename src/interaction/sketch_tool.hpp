// Sketching in the application (issue 8): strokes from the mouse (on a drawing plane that faces the
// camera through its target) or the pen (tip switch down) go into the curve network as they end;
// each stroke is one undoable step; the surface is rebuilt in the background after every change (the
// window keeps drawing) and shown as the scene object "sketch" as soon as it is built; its check
// (does it cross itself, miss its curves) follows in the background, and its defects are shown when
// it ends. The network and the stroke under way are drawn as tubes (smooth curves blue, sharp red)
// in a preview of the scene.
#pragma once

#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "modelling/sketch/curve_network.hpp"
#include "modelling/sketch/network_editing.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "modelling/sketch/surface_defects.hpp"
#include "scene/command.hpp"

namespace airclay {

class SketchTool {
 public:
  struct Modes {
    bool sharp = false;     // new curves are creases
    bool hole = false;      // the next closed stroke opens a hole in the face under it
    bool guide = false;     // the next open stroke guides a tube between the last two loops
    bool symmetry = false;  // strokes are mirrored about the plane x = 0
    int levels = 3;         // the surface's subdivision
  };

  SketchTool();
  ~SketchTool();

  bool drawing() const { return !stroke_.empty(); }
  void begin_stroke();
  void add_point(const glm::dvec3& p);  // scene millimetres
  // The stroke goes into the network as one command (an error is kept for status() and the network
  // stays as it was).
  void end_stroke(Scene& scene, CommandStack& commands);
  void cancel_stroke() { stroke_.clear(); }
  // A tube between the last two loops (faces or holes) drawn as closed strokes or picked, along a
  // guide stroke if given, one command.
  void skin_last_loops(Scene& scene, CommandStack& commands, const std::vector<glm::dvec3>& guide = {});
  // Picks the face or hole the ray points at (alt + click) as one of the two loops to skin; the two
  // remembered are drawn highlighted. False (and a status) when the ray passes no loop's middle.
  bool pick_loop(const glm::dvec3& origin, const glm::dvec3& direction);
  std::size_t loops_for_skinning() const { return recent_loops_.size(); }
  void clear(Scene& scene, CommandStack& commands);

  // Picking a curve: the one nearest the ray (origin, direction) within `within_mm` of it, or none.
  // Its sharp mark can then be toggled, or it deleted, each one command.
  void select_near(const glm::dvec3& origin, const glm::dvec3& direction, double within_mm);
  int selected() const { return selected_; }
  void toggle_sharp_selected(Scene& scene, CommandStack& commands);
  // Fixing a face guessed wrong: the face of the surface the ray hits is left open (a hole), the
  // holes closed again, the surface's sides swapped. One command each.
  void open_face_at(Scene& scene, CommandStack& commands, const glm::dvec3& origin, const glm::dvec3& direction);
  void close_holes(Scene& scene, CommandStack& commands);
  void flip(Scene& scene, CommandStack& commands);
  void delete_selected(Scene& scene, CommandStack& commands);

  // Call once a frame: starts a rebuild when the network changed and picks up a finished one,
  // putting the surface into the scene's "sketch" object (made when first needed); then starts
  // the check of a surface shown and picks up its defects.
  void poll(Scene& scene);
  // The scene with the network and the stroke under way drawn in, and a small marker where the
  // mouse would draw (if given).
  Scene preview(const Scene& scene, const std::optional<glm::dvec3>& drawing_point = std::nullopt) const;

  // The scene was replaced (a file opened, work recovered): the network, its surface and the scene
  // object that showed it belong to the old one and are forgotten.
  void forget();
  // A network that was saved with the scene, its surface shown in `shown_in` (the scene's "sketch"
  // object, if it has one): rebuilt from the network on the next poll. Not a command: it is the
  // scene as opened.
  void adopt(const CurveNetwork& network, Entity shown_in);

  Modes modes;
  const CurveNetwork& network() const { return network_; }
  void set_network(const CurveNetwork& network);  // for the commands' undo and redo
  std::string status() const;                     // one line for the panel
  std::vector<std::string> take_notices();        // rebuilds finished and errors since the last call
  bool computing() const { return job_.valid() || check_.valid(); }  // a rebuild or a check under way
  bool rebuilding() const { return job_.valid(); }
  const SketchSurface* surface() const { return surface_ ? &surface_->surface : nullptr; }
  // What is wrong with the surface shown (it crosses itself, a 2-sided face, a curve missed), found
  // after it in the background (empty until then: checked() says); the window marks each place and
  // the panel says what.
  const std::vector<SurfaceDefect>& defects() const;
  bool checked() const { return surface_ && checked_.of == surface_; }

 private:
  void change(Scene& scene, CommandStack& commands, CurveNetwork after, const std::string& name);

  CurveNetwork network_;
  std::uint64_t revision_ = 0, built_revision_ = ~0ull;
  int built_levels_ = -1;
  bool show_ = false;  // a finished rebuild waits to go into the scene
  std::vector<glm::dvec3> stroke_;
  int selected_ = -1;
  // The last two closed strokes or picked loops: where cycle_near finds each, and its outline.
  struct RecentLoop {
    glm::dvec3 centre;
    std::vector<glm::dvec3> outline;
  };
  void remember_loop(RecentLoop loop);
  std::vector<RecentLoop> recent_loops_;
  std::uint64_t loops_revision_ = 0;
  std::unique_ptr<SurfaceBuilder> builder_;
  struct Built {
    SketchSurface surface;
    CurveNetwork network;  // it was built from
  };
  std::future<Built> job_;
  std::shared_ptr<const Built> surface_;
  struct Check {
    std::shared_ptr<const Built> of;
    std::vector<SurfaceDefect> defects;
  };
  std::future<Check> check_;
  Check checked_;  // the last check to finish (its surface may have been replaced since)
  // surface_ when it is the network's as it is now (the face indices of a stale one would be wrong).
  const SketchSurface* current_surface() const;
  std::string error_;
  std::vector<std::string> notices_;
  std::chrono::steady_clock::time_point job_started_;
  Entity entity_ = kNoEntity;
  // The preview's tubes, a cache of the network and the pick (filled by the const preview()).
  struct Tubes {
    std::uint64_t revision = ~0ull, loops_revision = ~0ull;
    int selected = -2;
    std::shared_ptr<MeshAsset> curves, sharp, picked, loops;
  };
  mutable Tubes tubes_;
};

}  // namespace airclay
