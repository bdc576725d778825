// airclay: the application and its command-line verbs (../shared/design.md, "The command line is the
// contract"). Errors print one line on stderr; exit 1 for bad input, 2 for bad usage.
#include <iostream>

#include <CLI/CLI.hpp>

#include "input/live_sources.hpp"
#include "app/commands.hpp"
#include "app/window_app.hpp"
#include "core/error.hpp"
#include "core/message_text.hpp"
#include "core/memory_policy.hpp"
#include "render/vk/check.hpp"
#include "render/vk/context.hpp"

namespace {

using namespace airclay;

void add_device_options(CLI::App& cmd, std::string& device, unsigned& samples) {
  cmd.add_option("--device", device, "Vulkan device name substring (default: best; env AIRCLAY_DEVICE)");
  cmd.add_option("--samples", samples, "multisample count, clamped to the device (1 or 4 on lavapipe)")
      ->check(CLI::IsMember({1u, 2u, 4u, 8u}));
}

int dispatch(int argc, char** argv) {
  CLI::App cli{"airclay: immersive 3D modelling for people who have never used CAD.\n\n" +
               app::window_bindings_help() + "\n"};
  cli.require_subcommand(0, 1);
  cli.failure_message(CLI::FailureMessage::simple);

  app::BooleanCliOptions boolean;
  auto* boolean_cmd = cli.add_subcommand("boolean", "Booleans of two polygon meshes, faces kept: union, intersection, differences");
  boolean_cmd->add_option("a", boolean.a, "mesh A")->required();
  boolean_cmd->add_option("b", boolean.b, "mesh B")->required();
  boolean_cmd->add_option("--op", boolean.op, "union, intersection, a-minus-b, b-minus-a or all (default union)");
  boolean_cmd->add_option("-o,--output", boolean.output, "mesh file to write; with --op all a folder")->required();
  boolean_cmd->add_flag("--json", boolean.json, "one JSON object on stdout: each result's counts, closed, manifold, volume");
  boolean_cmd->add_flag("--allow-self-intersections", boolean.allow_self_intersections,
                        "skip checking that neither input crosses itself (the crossings are then carried into the results)");

  app::DeformCliOptions deform;
  auto* deform_cmd = cli.add_subcommand("deform", "variational deformation: fix a region, move a handle, the rest follows");
  deform_cmd->add_option("mesh", deform.mesh, "mesh file")->required();
  deform_cmd->add_option("--fixed", deform.fixed, "the region that stays: sphere:x,y,z,r | plane:nx,ny,nz,d | indices:FILE | sel:FILE:LABEL")->required();
  deform_cmd->add_option("--handle", deform.handles, "a region moved, in the same forms (repeat for several handles, each with its --transform)")->required()->take_all()->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  deform_cmd->add_option("--transform", deform.transforms, "a handle's motion, in the order of the handles: translate:x,y,z | rotate:ax,ay,az,deg[,cx,cy,cz] | def:FILE")->required()->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  deform_cmd->add_option("--energy", deform.energy, "membrane, bending, combined, total (default: total curvature, symmetrised) or total-thesis (the thesis's L² − 2LG)");
  deform_cmd->add_option("--constraints", deform.constraints, "detail (default: details keep their orientation, stretching resisted), detail-thesis (the thesis's rotations and scales) or linear");
  deform_cmd->add_option("--fixed-transform", deform.fixed_transform, "move F too (same forms as --transform): e.g. a sheet bent at both sides");
  deform_cmd->add_option("--steps", deform.steps, "detail: reach the transform in this many steps (large twists and bends)");
  deform_cmd->add_option("--solver", deform.solver, "direct (prefactored, the default) or cg (conjugate gradients to a relative residual of 1e-10: slower, for comparison)");
  deform_cmd->add_option("--soft", deform.soft, "soft positional constraints of this weight (relative to the system's diagonal) instead of hard ones");
  deform_cmd->add_option("--tolerance", deform.tolerance, "detail: converged when no vertex moves more than this share of the mesh's size in an alternation (default 1e-5)");
  deform_cmd->add_option("--max-iterations", deform.max_iterations, "detail: at most this many alternations a step (default 500)");
  deform_cmd->add_flag("--allow-defects", deform.allow_defects, "write the result and exit 0 even when the alternation did not converge or the result crosses itself");
  deform_cmd->add_option("-o,--output", deform.output, "mesh file to write")->required();
  deform_cmd->add_flag("--json", deform.json, "one JSON object on stdout: times, constraint residuals, measures");

  app::TrackCliOptions track;
  auto* track_cmd = cli.add_subcommand("track", "the pen's samples (tip, orientation, quality) from a pen recording");
  track_cmd->add_option("recording", track.recording, "recording folder (cameras.json, frames.jsonl, sensors.jsonl)")->required();
  track_cmd->add_option("-o,--output", track.output, "JSON Lines file of PenSamples to write")->required();
  track_cmd->add_flag("--sensor-rate", track.sensor_rate, "a sample at each sensor sample between camera frames too (config pen.sensor_rate_samples)");
  track_cmd->add_flag("--json", track.json, "one JSON object on stdout: counts, and errors against truth.jsonl if present");

  app::PenRigCliOptions rig;
  auto* rig_cmd = cli.add_subcommand("pen-rig", "a synthetic pen recording with ground truth (the stereo rig's frames)");
  rig_cmd->add_option("-o,--output", rig.output, "recording folder to write")->required();
  rig_cmd->add_option("--path", rig.path,
                      "static (held still), square (a 60 mm square traced four times), poses (still in five "
                      "directions, for pen-align), pivot (pivoting on a 25 mm bent tip, for pen-tip) or line (a level line "
                      "drawn with that tip pointing along it, for pen-tip --line)");
  rig_cmd->add_option("--depth", rig.depth, "distance from the cameras, mm (default 500)");
  rig_cmd->add_option("--seconds", rig.seconds, "length (default 2; 30 frame pairs a second)");
  rig_cmd->add_option("--tremor", rig.tremor, "hand tremor amplitude, mm (default 0)");
  rig_cmd->add_option("--rest", rig.rest, "square: seconds held still at the first corner before it is traced (default 0)");
  rig_cmd->add_option("--occlude", rig.occlude, "LEDs hidden, e.g. 1,3");
  rig_cmd->add_option("--chessboards", rig.chessboards, "also write this many chessboard pairs (9x6, 25 mm) into OUTPUT/calibration");
  rig_cmd->add_option("--frames", rig.frames, "the frames' image format: png (default) or pgm (uncompressed: decodes 20x faster, 2.2x larger)");
  rig_cmd->add_option("--camera-offset-ms", rig.camera_offset_ms, "the right camera exposes this long after the left (default 0, at most 50)");
  rig_cmd->add_flag("--json", rig.json, "one JSON object on stdout");

  app::CalibrateCliOptions calibrate;
  auto* calibrate_cmd = cli.add_subcommand("calibrate", "stereo calibration of the pen cameras from chessboard image pairs");
  calibrate_cmd->add_option("folder", calibrate.folder, "folder of left_*.png / right_*.png pairs")->required();
  calibrate_cmd->add_option("-o,--output", calibrate.output, "cameras.json to write")->required();
  calibrate_cmd->add_option("--board", calibrate.board, "inner corners, COLSxROWS (default 9x6)");
  calibrate_cmd->add_option("--square", calibrate.square, "square size, mm (default 25)");
  calibrate_cmd->add_option("--config", calibrate.config, "also make the live cameras use it: the config file to record it in (e.g. config/airclay.json)");
  calibrate_cmd->add_flag("--json", calibrate.json, "one JSON object on stdout: pairs used, reprojection errors");

  app::PenTuneCliOptions tune;
  auto* tune_cmd = cli.add_subcommand("pen-tune", "tune the pen's Kalman filter (Q, R) offline from recordings into a config file");
  tune_cmd->add_option("--still", tune.still, "a recording of the pen standing still (repeatable; at least one)")
      ->required()
      ->allow_extra_args(false);  // one folder per --still: the moving recordings are positional
  tune_cmd->add_option("moving", tune.moving, "recordings of strokes");
  tune_cmd->add_option("-o,--output", tune.output, "config file to write the \"pen\" section into (e.g. config/airclay.json)")->required();
  tune_cmd->add_flag("--json", tune.json, "one JSON object on stdout: the tuned values and the innovation costs");

  app::PenSetupCliOptions align, tip;
  auto* align_cmd = cli.add_subcommand("pen-align", "align the pen cameras to the world from a recording of the pen held still in a few directions");
  auto* tip_cmd = cli.add_subcommand("pen-tip", "calibrate the bent tip from a recording of the pen pivoting on it, or (--line) of a level line drawn with it");
  for (auto [cmd, o] : {std::pair{align_cmd, &align}, std::pair{tip_cmd, &tip}}) {
    cmd->add_option("recording", o->recording, "pen recording folder (with the sensor unit's stream)")->required();
    cmd->add_option("-o,--output", o->output, "cameras.json to write (the recording's, with the result in it)")->required();
    cmd->add_flag("--json", o->json, "one JSON object on stdout");
  }
  tip_cmd->add_flag("--line", tip.line, "the recording is a level line drawn with the bent tip pointing along it (the thesis's step); needs --offset");
  tip_cmd->add_option("--offset", tip.offset_mm, "with --line: the bent tip's distance from the pen's axis, mm");

  app::PenAccuracyCliOptions accuracy;
  auto* accuracy_cmd = cli.add_subcommand("pen-accuracy", "the pen chain's accuracy on the synthetic rig, as a Markdown report");
  accuracy_cmd->add_option("-o,--output", accuracy.output, "Markdown file to write (docs/pen-accuracy.md)")->required();
  accuracy_cmd->add_flag("--print", accuracy.print, "also print the report");

  app::SubdivideCliOptions subdivide;
  auto* subdivide_cmd = cli.add_subcommand("subdivide", "Catmull-Clark subdivision (OpenSubdiv), optional sharp creases");
  subdivide_cmd->add_option("mesh", subdivide.mesh, "mesh file")->required();
  subdivide_cmd->add_option("--levels", subdivide.levels, "subdivision steps, 1 to 6 (default 1)");
  subdivide_cmd->add_option("--crease-angle", subdivide.crease_angle,
                            "keep edges bent more than this many degrees as sharp creases (default: none)");
  subdivide_cmd->add_option("-o,--output", subdivide.output, "mesh file to write")->required();
  subdivide_cmd->add_flag("--json", subdivide.json, "one JSON object on stdout");

  app::SurfaceCliOptions surface;
  auto* surface_cmd = cli.add_subcommand("surface", "sketch surfacing: a curve network to a smooth surface");
  surface_cmd->add_option("curves", surface.curves, "curve network .json (curves, strokes, symmetry, holes)")->required();
  surface_cmd->add_option("-o,--output", surface.output, "mesh file to write")->required();
  surface_cmd->add_option("--levels", surface.levels, "Catmull-Clark steps, 0 to 6 (default 3)");
  surface_cmd->add_option("--segments", surface.segments, "base-mesh edges along each curve, even (default 4)");
  surface_cmd->add_option("--smoother", surface.smoother, "diffusion (default) or coons")->check(CLI::IsMember({"diffusion", "coons"}));
  surface_cmd->add_option("--polyline-mesh", surface.polyline_mesh, "also write the polyline mesh (one polygon a network face)");
  surface_cmd->add_option("--base-mesh", surface.base_mesh, "also write the base mesh before subdivision");
  surface_cmd->add_option("--save-network", surface.network_output, "also write the network as built (strokes fitted and joined)");
  surface_cmd->add_flag("--allow-defects", surface.allow_defects,
                        "write the surface even when it crosses itself, has a face of fewer than three sides or misses "
                        "its curves by more than 2 mm (it is refused otherwise, exit 1)");
  surface_cmd->add_flag("--json", surface.json, "one JSON object on stdout");

  app::InfoOptions info;
  auto* info_cmd = cli.add_subcommand("info", "mesh measures: counts, face degrees, boundary, manifold, volume, genus");
  info_cmd->add_option("mesh", info.mesh, "mesh file (.off .obj .ply .stl)")->required();
  info_cmd->add_flag("--json", info.json, "one JSON object on stdout");

  app::RenderCliOptions render;
  auto* render_cmd = cli.add_subcommand("render", "headless render of a mesh or scene to PNG");
  render_cmd->add_option("input", render.input, "mesh file or scene .json")->required();
  render_cmd->add_option("-o,--output", render.output, "PNG file to write")->required();
  render_cmd->add_option("--size", render.size, "WIDTHxHEIGHT (default 1280x720)");
  render_cmd->add_option("--camera", render.camera, "eye:x,y,z,target:x,y,z,fov:deg (each part optional)");
  render_cmd->add_flag("--no-grid", render.no_grid, "leave out the ground grid");
  render_cmd->add_flag("--no-outlines", render.no_outlines, "leave out the polygon outlines");
  render_cmd->add_flag("--points", render.points, "draw the vertices");
  render_cmd->add_flag("--curvature", render.curvature, "colour faces by Gaussian curvature (red positive, blue saddles)");
  render_cmd->add_flag("--json", render.json, "one JSON object on stdout");
  add_device_options(*render_cmd, render.device, render.samples);
  app::add_view_options(*render_cmd, render.view);
  render_cmd->add_option("--hands", render.hands, "hand recording (.jsonl): draw its fingertip cues and avatar");
  render_cmd->add_option("--at", render.at, "time in the hand recording, seconds (default 0)");

  app::RunOptions run;
  auto* run_cmd = cli.add_subcommand("run", "the interactive application (the default verb)");
  run_cmd->add_option("scene", run.scene, "scene .json or mesh file (default: assets/default_scene.json)");
  run_cmd->add_flag("--headless", run.headless, "render offscreen to PNG files instead of a window");
  run_cmd->add_option("--frames", run.frames, "quit after N frames (headless default 1)");
  run_cmd->add_option("--out", run.out, "folder for headless frames (default airclay-frames)");
  run_cmd->add_option("--size", run.size, "WIDTHxHEIGHT (default 1280x720)");
  run_cmd->add_flag("--no-vsync", run.no_vsync, "present without waiting for vertical sync");
  run_cmd->add_option("--max-fps", run.max_fps, "draw at most this many frames a second (saves power; tests a slow machine)")
      ->check(CLI::Range(1.0, 1000.0));
  run_cmd->add_flag("--json", run.json, "headless: one JSON object on stdout");
  add_device_options(*run_cmd, run.device, run.samples);
  app::add_view_options(*run_cmd, run.view);
  run_cmd->add_option("--hands", run.hands,
                      "play a hand recording (.jsonl) in the window, looping; 'sensor': a live hand sensor "
                      "(falls back to the simulated hand)");
  run_cmd->add_option("--record", run.record, "write the hand frames of the session to this recording (.jsonl)");
  run_cmd->add_option("--sketch", run.sketch, "sketch: draw this curve network file's strokes (and curves) in the sketch tool, one every 10 frames");
  run_cmd->add_flag("--recover", run.recover,
                    "open the unsaved work the last crashed window left (its autosave), without asking");
  run_cmd->add_option("--pen", run.pen, "the pen: 'live' (its cameras and sensor unit, from the config) or a pen recording folder");

  app::ReplayOptions replay;
  auto* replay_cmd = cli.add_subcommand("replay", "replay a recorded hand session against a scene, write the result");
  replay_cmd->add_option("session", replay.session, "hand recording (.jsonl)")->required();
  replay_cmd->add_option("--scene", replay.scene, "scene .json or mesh file")->required();
  replay_cmd->add_option("-o,--output", replay.output, "scene .json to write")->required();
  replay_cmd->add_flag("--json", replay.json, "one JSON object on stdout");
  replay_cmd->add_option("--snapshot", replay.snapshot, "also render the scene, hands and cues at --at to this PNG");
  replay_cmd->add_option("--at", replay.at, "time of the snapshot in seconds (default: the end); replay stops there");
  replay_cmd->add_option("--size", replay.size, "snapshot size WIDTHxHEIGHT");
  app::add_view_options(*replay_cmd, replay.view);

  auto* devices_cmd = cli.add_subcommand("devices", "list the Vulkan devices, best first");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "airclay: " << e.what() << " (see airclay --help)\n";
    return 2;
  }
  if (*info_cmd) return app::run_info(info);
  if (*boolean_cmd) return app::run_boolean(boolean);
  if (*deform_cmd) return app::run_deform(deform);
  if (*subdivide_cmd) return app::run_subdivide(subdivide);
  if (*surface_cmd) return app::run_surface(surface);
  if (*track_cmd) return app::run_track(track);
  if (*rig_cmd) return app::run_pen_rig(rig);
  if (*accuracy_cmd) return app::run_pen_accuracy(accuracy);
  if (*tune_cmd) return app::run_pen_tune(tune);
  if (*align_cmd) return app::run_pen_align(align);
  if (*tip_cmd) return app::run_pen_tip(tip);
  if (*calibrate_cmd) return app::run_calibrate(calibrate);
  if (*render_cmd) return app::run_render(render);
  if (*replay_cmd) return app::run_replay(replay);
  if (*devices_cmd) {
    for (const auto& name : vk::list_devices()) std::cout << name << '\n';
    for (const SensorProbe& p : probe_hand_sensors())
      std::cout << "hand sensor " << p.name << ": " << (p.present ? "present, " : "absent, ") << p.detail << '\n';
    return 0;
  }
  return app::run_app(run);  // `airclay` alone runs the application
}

}  // namespace

int main(int argc, char** argv) {
  airclay::keep_freed_memory_for_reuse();
  // Messages carry text from files and arguments: printed escaped and cut to one sane line.
  auto say = [](const std::string& prefix, const char* what) { std::cerr << "airclay: " << prefix << airclay::printable(what, 1000) << '\n'; };
  try {
    return dispatch(argc, argv);
  } catch (const airclay::UsageError& e) {
    say("", e.what());
    return 2;
  } catch (const airclay::InputError& e) {
    say("", e.what());
    return 1;
  } catch (const airclay::vk::VulkanError& e) {
    say("vulkan: ", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    say("", "out of memory: the input asks for more than this machine has");
    return 1;
  } catch (const std::exception& e) {
    say("internal error: ", e.what());
    return 1;
  }
}
