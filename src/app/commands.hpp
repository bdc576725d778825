// The `airclay` verbs. Each returns the process exit status: 0 success, 1 bad input, 2 bad usage,
// 3 when the Vulkan validation layer reported messages.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/view_options.hpp"

namespace airclay::app {

struct InfoOptions {
  std::string mesh;
  bool json = false;
};
int run_info(const InfoOptions& options);

struct BooleanCliOptions {
  std::string a, b;
  std::string op = "union";  // union | intersection | a-minus-b | b-minus-a | all
  std::string output;        // a mesh file, or with all a folder
  bool json = false;
  bool allow_self_intersections = false;  // skip the check of the inputs (their crossings carry over)
};
int run_boolean(const BooleanCliOptions& options);

struct DeformCliOptions {
  std::string mesh, fixed, output;
  std::vector<std::string> handles, transforms;  // several handles, each with its own motion, in order
  std::string fixed_transform;           // empty: F stays; else F moved too (same forms as transform)
  std::string energy = "total";          // membrane | bending | combined | total | total-thesis
  std::string constraints = "detail";    // linear | detail | detail-thesis (rotations and scales)
  double soft = 0;                       // > 0: soft positional constraints of this weight
  int steps = 1;                         // detail: the transform reached in this many steps
  std::string solver = "direct";         // direct (prefactored) or cg (conjugate gradients, residual 1e-10)
  double tolerance = 1e-5;               // detail: converged when no vertex moves more than this x the size
  int max_iterations = 500;              // detail: alternations per step at most
  bool allow_defects = false;        // write the result and exit 0 even when it did not converge
  bool json = false;
};
int run_deform(const DeformCliOptions& options);

struct TrackCliOptions {
  std::string recording, output;
  bool sensor_rate = false;  // a sample at each sensor sample between frames too
  bool json = false;
};
int run_track(const TrackCliOptions& options);

struct PenRigCliOptions {
  std::string output;
  std::string path = "static";  // static | square
  double depth = 500;           // mm
  double seconds = 2;
  double tremor = 0;            // mm
  double rest = 0;              // s
  std::string occlude;          // LED numbers, e.g. "1,3"
  int chessboards = 0;          // > 0: also this many chessboard pairs in OUTPUT/calibration
  double camera_offset_ms = 0;  // the right camera exposes this long after the left
  std::string frames = "png";   // png | pgm
  bool json = false;
};
int run_pen_rig(const PenRigCliOptions& options);

struct CalibrateCliOptions {
  std::string folder, output;
  std::string board = "9x6";  // inner corners
  double square = 25;         // mm
  std::string config;         // not empty: record the calibration in this config file's "pen" section
  bool json = false;
};
int run_calibrate(const CalibrateCliOptions& options);

struct PenTuneCliOptions {
  std::vector<std::string> still, moving;  // recording folders
  std::string output;                      // config file whose "pen" section is written
  bool json = false;
};
int run_pen_tune(const PenTuneCliOptions& options);

// `airclay pen-align REC -o cameras.json` and `airclay pen-tip REC -o cameras.json`: the setup steps.
struct PenSetupCliOptions {
  std::string recording, output;
  bool json = false;
  // pen-tip: the thesis's step (a level line drawn with the bent tip pointing along it) instead of
  // the pivot; the bent tip's offset d_o in mm (the line does not show it).
  bool line = false;
  double offset_mm = 0;
};
int run_pen_align(const PenSetupCliOptions& options);
int run_pen_tip(const PenSetupCliOptions& options);

struct PenAccuracyCliOptions {
  std::string output;
  bool print = false;
};
int run_pen_accuracy(const PenAccuracyCliOptions& options);

struct SubdivideCliOptions {
  std::string mesh, output;
  int levels = 1;
  double crease_angle = -1;  // degrees; negative: no creases
  bool json = false;
};
int run_subdivide(const SubdivideCliOptions& options);

struct SurfaceCliOptions {
  std::string curves, output;
  int levels = 3;
  int segments = 4;
  std::string smoother = "diffusion";  // diffusion | coons
  std::string polyline_mesh;           // also write the polyline mesh (the network's faces) here
  std::string base_mesh;               // also write the base mesh here
  std::string network_output;          // also write the network as built (strokes fitted) here
  bool allow_defects = false;          // write a surface that crosses itself, has 2-sided faces, misses curves
  bool json = false;
};
int run_surface(const SurfaceCliOptions& options);

struct RenderCliOptions {
  std::string input;
  std::string output;
  std::string size = "1280x720";
  std::string camera;
  std::string device;
  unsigned samples = 4;
  bool no_grid = false;
  bool no_outlines = false;
  bool points = false;
  bool curvature = false;
  bool json = false;
  ViewCliOptions view;
  std::string hands;  // hand recording (.jsonl) whose frame at `at` is drawn as cues
  double at = 0;
};
int run_render(const RenderCliOptions& options);

struct ReplayOptions {
  std::string session;  // hand recording (.jsonl)
  std::string scene;    // scene .json or mesh file
  std::string output;   // scene .json to write (meshes beside it)
  bool json = false;
  std::string snapshot;  // PNG of the scene, hands and cues at `at` (optional)
  double at = -1;        // seconds; -1: the end
  std::string size = "1280x720";
  ViewCliOptions view;
};
int run_replay(const ReplayOptions& options);

struct RunOptions {
  std::string scene;  // empty: the default scene in assets/
  bool headless = false;
  int frames = -1;  // -1: until the window closes (headless: 1)
  std::string out = "airclay-frames";
  std::string size = "1280x720";
  std::string device;
  unsigned samples = 4;
  bool no_vsync = false;
  double max_fps = 0;  // > 0: the window draws at most this many frames a second
  bool json = false;
  ViewCliOptions view;
  std::string hands;  // a hand recording to play in the window (looping): its hands grab and show cues
  std::string record;  // where to write the session's hand frames, empty: nowhere
  std::string pen;     // "live": the pen's cameras and sensor unit; a pen recording folder; empty: none
  std::string sketch;  // a curve network file whose strokes are drawn in the sketch tool, one every 10 frames
  bool recover = false;  // open the work a crashed window left (its autosave) instead of a scene
};
int run_app(RunOptions options);

// Helpers shared by the verbs.
struct Size {
  unsigned width, height;
};
Size parse_size(const std::string& text);  // "WxH"; throws UsageError
std::string default_scene_path();
// Exit status 3 with a line on stderr if validation reported anything, else 0.
int validation_status(unsigned messages);

}  // namespace airclay::app
