// Pen recordings (docs/pen-recording.md): a folder with the cameras' calibration and the pen's
// geometry (`cameras.json`), the stereo frame pairs as grey PNGs listed with their times
// (`frames.jsonl`), the sensor unit's samples (`sensors.jsonl`, optional) and, for synthetic
// recordings, where the tip really was (`truth.jsonl`). `airclay track` reads them; `airclay pen-rig`
// writes synthetic ones from the rig.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "input/pen/bent_tip.hpp"
#include "input/pen/orientation_filter.hpp"
#include "input/pen/pen_tip.hpp"
#include "input/pen/stereo_cameras.hpp"
#include "input/pen/synthetic_rig.hpp"

namespace airclay {

struct PenRecording {
  std::filesystem::path folder;
  StereoCameras cameras;
  PenGeometry pen;
  std::optional<BentTip> bent_tip;  // cameras.json "bent_tip": {"offset_mm", "angle_deg"}
  struct Frames {
    double t = 0;                       // the pair's: halfway between its cameras' times
    double t_left = 0, t_right = 0;     // each camera's exposure
    std::filesystem::path left, right;  // relative to the folder
  };
  std::vector<Frames> frames;            // in time order
  std::vector<InertialSample> inertial;  // in time order
  struct Truth {
    double t = 0;
    glm::dvec3 tip{0.0};
  };
  std::vector<Truth> truth;
};

// Reads a recording's lists (not the images). Throws InputError naming the file (and line) for a
// missing folder or file, bad JSON, a missing field, times going backwards.
PenRecording read_pen_recording(const std::filesystem::path& folder);
// Two cameras' frames further apart than this are not one pair (s).
constexpr double kMaxExposureApart = 0.1;

// Reads a cameras.json alone (the live cameras' calibration): cameras, pen and bent tip filled in.
PenRecording read_pen_camera_file(const std::filesystem::path& file);

// Writes a recording's cameras.json (what `airclay calibrate` produces), atomically.
void write_camera_file(const std::filesystem::path& file, const StereoCameras& cameras, const PenGeometry& pen = {},
                       const std::optional<BentTip>& bent_tip = std::nullopt);

// A path for the synthetic rig: "static" (held still), "square" (a 60 mm square traced four times,
// as figures 2.8 and 2.12, in what is left after `rest_seconds`), "poses" (the tip on one point, the
// pen held still in five directions 25 degrees apart for a fifth of the time each, turning between
// them: what `airclay pen-align` needs), "pivot" (the bent tip `bent_tip` held on one point while the
// pen is rolled about itself and tilted: what `airclay pen-tip` needs), "line" (the bent tip drawn
// 80 mm along a horizontal line, pointing along it, after `rest_seconds` at its start: what
// `airclay pen-tip --line` needs), at `depth` mm in front of the cameras.
struct RigPath {
  std::string kind = "static";
  double depth = 500;
  double seconds = 2;
  double fps = 30;
  double tremor_mm = 0;              // hand tremor: an 8 Hz wobble of this amplitude
  double rest_seconds = 0;           // the square: held still at its first corner this long first
  std::array<bool, 4> lit{true, true, true, true};
  double hide_after = 0;  // s: the LEDs that `lit` hides are all lit before this (the pen came into view)
  unsigned seed = 1;
  BentTip bent_tip{25.0, 0.6981317007977318};  // "pivot": 25 mm at 40 degrees
  RigOptions room;                   // the LEDs' brightness, the room's lamps and glints (none by default)
  double drift_mm_s = 2;             // "drift": the tip's speed along x
  std::array<bool, 4> half_covered{};  // LEDs half hidden throughout
  double camera_offset_s = 0;          // the right camera exposes this long after the left
};
// The pose at time t; the turning paths need the cameras' world_to_camera (the rig's by default).
PenPose rig_pose(const RigPath& path, double t);
PenPose rig_pose(const RigPath& path, double t, const glm::dmat3& world_to_camera);
// The pen's body frame in the world at a pose (its body_to_world, or body z along the pen with body x
// level): the orientation the rig's sensor unit turns with, the truth its filters are measured against.
glm::dquat rig_body_to_world(const PenPose& pose, const glm::dmat3& world_to_camera);

// The sensor unit's samples along `path` at `rate` Hz, from the pose's second derivative and the pen's
// orientation (body z along the pen, from the tip toward the LEDs): gravity plus the hand's acceleration
// as specific force (m/s^2), the gyroscope's rates with a bias of `gyro_bias` rad/s, a magnetic field
// pointing north and down, each with noise.
struct SensorOptions {
  double rate = 120;
  double gyro_bias = 0.01, gyro_noise = 0.005;  // rad/s
  double accel_noise = 0.05;                     // m/s^2
  double mag_noise = 0.3;                        // uT
  double offset_mm = 0;  // the unit's place: mm from the straight tip along the pen toward the LEDs
};
std::vector<InertialSample> synthetic_inertial(const RigPath& path, const StereoCameras& cameras,
                                               const SensorOptions& options = {});

// Writes a synthetic recording of `path` into `folder` (created; its files replaced), with the sensor
// unit's stream (sensors.jsonl) unless `sensors` is false, its frames as `frame_format` images ("png",
// or "pgm": uncompressed, 2.2x the size of the rig's noisy PNGs, decoded 20x faster). Throws
// InputError when the folder cannot be written.
void write_synthetic_recording(const std::filesystem::path& folder, const RigPath& path,
                               const StereoCameras& cameras = StereoCameras::example(), const PenGeometry& pen = {},
                               bool sensors = true, const std::string& frame_format = "png");

}  // namespace airclay
