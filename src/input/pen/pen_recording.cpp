#include "input/pen/pen_recording.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "core/atomic_file.hpp"
#include "core/json_text.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "input/pen/opencv_io.hpp"

namespace airclay {
namespace {

using nlohmann::json;

std::string where(const std::filesystem::path& file, std::size_t line) {
  // Appended, not `":" + to_string(line)`: GCC 12 warns falsely (-Wrestrict) on that operator+.
  std::string out = file.string();
  if (line) out.append(":").append(std::to_string(line));
  return out;
}

glm::dvec3 vec3(const json& j, const char* key) {
  const json& v = j.at(key);
  if (!v.is_array() || v.size() != 3) throw std::invalid_argument(std::string("'") + key + "' is not 3 numbers");
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

json to_json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

// Each non-empty line of a JSON Lines file, parsed, with its line number.
template <typename Each>
void for_each_line(const std::filesystem::path& file, bool required, Each&& each) {
  if (!required && !std::filesystem::exists(file)) return;
  std::ifstream in = open_input_file(file, "a pen recording's " + file.filename().string());
  std::string text;
  for (std::size_t n = 1; std::getline(in, text); ++n) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      each(parse_json(text, where(file, n)), n);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(where(file, n) + ": " + json_error_text(e));
    }
  }
}

// The pen files' format: 2 (each camera's own frame time, frames.jsonl's t_left and t_right); 1 (one
// time a frame pair) is still read, and files without a version are read as 1.
constexpr int kPenFormatVersion = 2;

// What a camera file must hold for the chain to track with it: said in one line, not found later as an
// OpenCV assertion or a tracker that tracks nothing.
void check_cameras(const StereoCameras& c, const PenGeometry& pen) {
  auto finite = [](const auto& values) {
    for (double v : values)
      if (!std::isfinite(v)) return false;
    return true;
  };
  for (int k = 0; k < 2; ++k) {
    const cv::Matx33d& m = c.camera_matrix[k];
    const std::string which = k ? "the second camera's" : "the first camera's";
    if (!finite(std::vector<double>(m.val, m.val + 9)) || !(m(0, 0) > 0) || !(m(1, 1) > 0) || m(1, 0) != 0 || m(2, 0) != 0 ||
        m(2, 1) != 0 || m(2, 2) != 1)
      throw std::invalid_argument(which + " camera matrix is not fx s cx / 0 fy cy / 0 0 1 with fx, fy > 0");
    const int n = c.distortion[k].cols;
    if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
      throw std::invalid_argument(which + " distortion has " + std::to_string(n) + " coefficients (OpenCV takes 4, 5, 8, 12 or 14)");
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(c.distortion[k].at<double>(0, i))) throw std::invalid_argument(which + " distortion is not finite");
  }
  const cv::Matx33d r = c.rotation;
  if (!finite(std::vector<double>(r.val, r.val + 9)) || cv::norm(r * r.t() - cv::Matx33d::eye()) > 1e-6 || cv::determinant(r) < 0)
    throw std::invalid_argument("'rotation' is not a rotation");
  if (!finite(std::vector<double>{c.translation[0], c.translation[1], c.translation[2]}) || !(cv::norm(c.translation) > 1))
    throw std::invalid_argument("'translation' puts the cameras less than 1 mm apart (or is not finite)");
  for (double s : pen.spacing)
    if (!(s > 0) || !std::isfinite(s)) throw std::invalid_argument("the pen's spacings must be positive (mm)");
  if (!std::isfinite(pen.tip_extension)) throw std::invalid_argument("the pen's tip extension is not finite");
}

// A frame's file, inside the recording's folder: relative, no "..".
void check_frame_path(const std::string& path) {
  const std::filesystem::path p(path);
  if (path.empty() || p.is_absolute() || p.has_root_name()) throw std::invalid_argument("'" + path + "' is not a path inside the recording");
  for (const auto& part : p)
    if (part == "..") throw std::invalid_argument("'" + path + "' leaves the recording's folder");
}

json cameras_json(const StereoCameras& c, const PenGeometry& pen) {
  json j;
  j["version"] = kPenFormatVersion;
  j["size"] = {c.size.width, c.size.height};
  for (int k = 0; k < 2; ++k) {
    json m = json::array(), d = json::array();
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) m.push_back(c.camera_matrix[k](r, col));
    for (int i = 0; i < c.distortion[k].cols; ++i) d.push_back(c.distortion[k].at<double>(0, i));
    j["camera_matrix"].push_back(m);
    j["distortion"].push_back(d);
  }
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) j["rotation"].push_back(c.rotation(r, col));
  j["translation"] = {c.translation[0], c.translation[1], c.translation[2]};
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) j["world_to_camera"].push_back(c.world_to_camera[col][r]);  // row-major
  j["pen"] = {{"spacing", pen.spacing}, {"tip_extension", pen.tip_extension}};
  return j;
}

void read_cameras(const std::filesystem::path& file, PenRecording& r) {
  if (!std::filesystem::exists(file)) throw InputError(file.string() + ": no such file (a pen recording needs its cameras)");
  std::ifstream in = open_input_file(file, "a camera file");
  try {
    const json j = parse_json(in, file.string());
    if (j.contains("version") && !(j["version"] == 1 || j["version"] == kPenFormatVersion))
      throw std::invalid_argument("version " + j["version"].dump() + " (this airclay reads versions 1 to " +
                                  std::to_string(kPenFormatVersion) + ")");
    r.cameras.size = cv::Size(j.at("size").at(0).get<int>(), j.at("size").at(1).get<int>());
    for (int k = 0; k < 2; ++k) {
      const json& m = j.at("camera_matrix").at(std::size_t(k));
      if (m.size() != 9) throw std::invalid_argument("a camera matrix is not 9 numbers");
      for (int i = 0; i < 9; ++i) r.cameras.camera_matrix[k](i / 3, i % 3) = m.at(std::size_t(i)).get<double>();
      const json& d = j.at("distortion").at(std::size_t(k));
      r.cameras.distortion[k] = cv::Mat(1, int(d.size()), CV_64F);
      for (std::size_t i = 0; i < d.size(); ++i) r.cameras.distortion[k].at<double>(0, int(i)) = d[i].get<double>();
    }
    const json& rot = j.at("rotation");
    if (rot.size() != 9) throw std::invalid_argument("'rotation' is not 9 numbers");
    for (int i = 0; i < 9; ++i) r.cameras.rotation(i / 3, i % 3) = rot.at(std::size_t(i)).get<double>();
    for (int i = 0; i < 3; ++i) r.cameras.translation[i] = j.at("translation").at(std::size_t(i)).get<double>();
    if (j.contains("world_to_camera")) {
      const json& w = j["world_to_camera"];
      if (w.size() != 9) throw std::invalid_argument("'world_to_camera' is not 9 numbers");
      for (int i = 0; i < 9; ++i) r.cameras.world_to_camera[i % 3][i / 3] = w.at(std::size_t(i)).get<double>();
    }
    if (j.contains("bent_tip"))
      r.bent_tip = BentTip{j["bent_tip"].at("offset_mm").get<double>(), j["bent_tip"].at("angle_deg").get<double>() * M_PI / 180};
    if (j.contains("pen")) {
      r.pen.spacing = j["pen"].at("spacing").get<std::array<double, 4>>();
      r.pen.tip_extension = j["pen"].value("tip_extension", 0.0);
    }
    check_cameras(r.cameras, r.pen);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": " + json_error_text(e));
  }
  if (r.cameras.size.width <= 0 || r.cameras.size.height <= 0) throw InputError(file.string() + ": the image size is not positive");
}

}  // namespace

PenRecording read_pen_camera_file(const std::filesystem::path& file) {
  PenRecording r;
  read_cameras(file, r);
  return r;
}

PenRecording read_pen_recording(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder))
    throw InputError(folder.string() + ": not a pen recording (a folder with cameras.json and frames.jsonl)");
  PenRecording r;
  r.folder = folder;
  read_cameras(folder / "cameras.json", r);
  double last = -1e300;
  for_each_line(folder / "frames.jsonl", true, [&](const json& j, std::size_t n) {
    // Version 2: each camera's time; version 1: one for both.
    const bool apart = j.contains("t_left") || j.contains("t_right");
    const double t_left = j.at(apart ? "t_left" : "t").get<double>(), t_right = j.at(apart ? "t_right" : "t").get<double>();
    PenRecording::Frames f{0.5 * (t_left + t_right), t_left, t_right, j.at("left").get<std::string>(), j.at("right").get<std::string>()};
    if (!std::isfinite(t_left) || !std::isfinite(t_right) || std::abs(t_left - t_right) > kMaxExposureApart)
      throw InputError(where(folder / "frames.jsonl", n) + ": the cameras' times " + std::to_string(t_left) + " and " +
                       std::to_string(t_right) + " are not of one frame pair (more than " +
                       std::to_string(int(kMaxExposureApart * 1000)) + " ms apart)");
    try {
      check_frame_path(f.left), check_frame_path(f.right);
    } catch (const std::invalid_argument& e) {
      throw InputError(where(folder / "frames.jsonl", n) + ": " + e.what());
    }
    if (!std::isfinite(f.t) || f.t < last)
      throw InputError(where(folder / "frames.jsonl", n) + ": time " + std::to_string(f.t) + " is not after the last");
    last = f.t;
    r.frames.push_back(std::move(f));
  });
  last = -1e300;
  for_each_line(folder / "sensors.jsonl", false, [&](const json& j, std::size_t n) {
    InertialSample s{j.at("t").get<double>(), vec3(j, "gyro"), vec3(j, "accel"), vec3(j, "mag"), j.value("buttons", 0u)};
    if (!std::isfinite(s.t) || s.t < last)
      throw InputError(where(folder / "sensors.jsonl", n) + ": time " + std::to_string(s.t) + " is not after the last");
    last = s.t;
    r.inertial.push_back(s);
  });
  for_each_line(folder / "truth.jsonl", false, [&](const json& j, std::size_t) {
    r.truth.push_back({j.at("t").get<double>(), vec3(j, "tip")});
  });
  return r;
}

void write_camera_file(const std::filesystem::path& file, const StereoCameras& cameras, const PenGeometry& pen,
                       const std::optional<BentTip>& bent_tip) {
  json j = cameras_json(cameras, pen);
  if (bent_tip) j["bent_tip"] = {{"offset_mm", bent_tip->offset_mm}, {"angle_deg", bent_tip->angle * 180 / M_PI}};
  write_text_atomically(file, j.dump(2) + "\n");
}

namespace {

double minimum_jerk(double f) {
  f = std::clamp(f, 0.0, 1.0);
  return f * f * f * (10 - 15 * f + 6 * f * f);
}

// Body z along `axis_world`, body x level, then rolled by `roll` about body z.
glm::dquat level_body(const glm::dvec3& axis_world, double roll) {
  const glm::dvec3 z = glm::normalize(axis_world);
  glm::dvec3 x = glm::cross(glm::dvec3(0, 0, 1), z);
  x = glm::length(x) > 1e-9 ? glm::normalize(x) : glm::dvec3(1, 0, 0);
  return glm::angleAxis(roll, z) * glm::quat_cast(glm::dmat3(x, glm::cross(z, x), z));
}

}  // namespace

glm::dquat rig_body_to_world(const PenPose& pose, const glm::dmat3& world_to_camera) {
  return pose.body_to_world ? *pose.body_to_world : level_body(glm::transpose(world_to_camera) * pose.axis, 0);
}

PenPose rig_pose(const RigPath& path, double t) {
  static const glm::dmat3 rig_world_to_camera = StereoCameras::example().world_to_camera;
  return rig_pose(path, t, rig_world_to_camera);
}

PenPose rig_pose(const RigPath& path, double t, const glm::dmat3& world_to_camera) {
  PenPose pose;
  pose.axis = glm::normalize(glm::dvec3(0.2, -1.0, 0.3));
  if (t >= path.hide_after) pose.lit = path.lit;
  pose.half_covered = path.half_covered;
  pose.tip = glm::dvec3(-20, 40, path.depth);
  if (path.kind == "square") {  // 60 mm sides, four times round in the recording's length
    // Each side a minimum-jerk stroke (10u^3 - 15u^4 + 6u^5, Flash and Hogan's model of a hand's point
    // to point motion): the hand stops at the corners, as it does. A square at constant speed turns
    // with an infinite acceleration no sensor samples.
    const double moving = std::max(0.0, t - path.rest_seconds);
    const double sides = std::min(16 * moving / std::max(path.seconds - path.rest_seconds, 1e-9), 16.0 - 1e-12);
    const int edge = int(std::fmod(std::floor(sides), 4.0));
    const double side = 60, f = sides - std::floor(sides), u = side * f * f * f * (10 - 15 * f + 6 * f * f);
    const glm::dvec3 corner[4] = {{-30, -10, 0}, {30, -10, 0}, {30, 50, 0}, {-30, 50, 0}};
    pose.tip = glm::dvec3(0, 0, path.depth) + corner[edge] + (corner[(edge + 1) % 4] - corner[edge]) * (u / side);
  }
  if (path.kind == "drift")  // a slow, steady stroke along x after `rest_seconds` still (eased in over 0.2 s)
    pose.tip.x += path.drift_mm_s * std::max(0.0, t - path.rest_seconds - 0.1 + 0.1 * std::exp(-std::max(0.0, t - path.rest_seconds) / 0.1));
  const glm::dmat3 camera_to_world = glm::transpose(world_to_camera);
  const glm::dvec3 base = glm::normalize(camera_to_world * pose.axis);  // the default direction, world
  // A direction 25 degrees off the base, toward azimuth k (of five) about it.
  auto tilted = [&](double tilt, double towards) {
    const glm::dvec3 side = glm::normalize(glm::cross(base, glm::dvec3(std::cos(towards), std::sin(towards), 0)));
    return glm::angleAxis(tilt, side) * base;
  };
  if (path.kind == "poses") {
    const double hold = path.seconds / 5, turn = std::min(0.4, 0.5 * hold);
    const int k = std::min(4, int(t / hold));
    const glm::dquat from = level_body(k == 0 ? base : tilted(glm::radians(25.0), 2 * M_PI * k / 5), 0.3 * k);
    const glm::dquat to = level_body(tilted(glm::radians(25.0), 2 * M_PI * (k + 1) / 5), 0.3 * (k + 1));
    const double into = t - k * hold - (hold - turn);  // the last `turn` seconds of each hold turn to the next
    pose.body_to_world = k < 4 && into > 0 ? glm::slerp(from, to, minimum_jerk(into / turn)) : from;
  } else if (path.kind == "pivot") {
    // Rolled a quarter turn a second, tilted 10-30 degrees toward a slowly turning azimuth.
    pose.body_to_world = level_body(tilted(glm::radians(20.0 + 10.0 * std::sin(0.9 * t)), 1.3 * t), 0.5 * M_PI * t);
    const glm::dvec3 pivot(10, 60, path.depth);
    const BentTip& b = path.bent_tip;
    pose.tip = pivot - world_to_camera * (*pose.body_to_world * b.in_body());
  } else if (path.kind == "line") {
    // The thesis's bent-tip step: the bent tip drawn along a horizontal line, pointing along it (the
    // hand holds the roll within a couple of degrees), after `rest_seconds` held at its start.
    const glm::dvec3 along = glm::normalize(glm::dvec3(1.0, 0.3, 0.0));  // world, level
    const BentTip& b = path.bent_tip;
    const glm::dvec3 side = glm::normalize(along - glm::dot(along, base) * base);  // the tip's way, across the pen
    const double phi = b.angle + glm::radians(2.0) * std::sin(2.3 * t);
    // Body z along the pen, the body direction (cos phi, sin phi, 0) along `side`.
    const glm::dvec3 x = std::cos(phi) * side - std::sin(phi) * glm::cross(base, side);
    pose.body_to_world = glm::quat_cast(glm::dmat3(x, glm::cross(base, x), base));
    const double moving = std::max(0.0, t - path.rest_seconds);
    const double u = minimum_jerk(moving / std::max(path.seconds - path.rest_seconds, 1e-9));
    const glm::dvec3 start(-40, 30, path.depth);
    const glm::dvec3 bent = start + world_to_camera * (along * (80.0 * u));
    pose.tip = bent - world_to_camera * (*pose.body_to_world * b.in_body());
  }
  if (pose.body_to_world) pose.axis = glm::normalize(world_to_camera * (*pose.body_to_world * glm::dvec3(0, 0, 1)));
  const double w = 2 * M_PI * 8;  // tremor: about 8 Hz, a little different on each axis
  pose.tip += path.tremor_mm * glm::dvec3(std::sin(w * t), std::sin(1.3 * w * t + 1), std::sin(0.7 * w * t + 2));
  return pose;
}

std::vector<InertialSample> synthetic_inertial(const RigPath& path, const StereoCameras& cameras,
                                               const SensorOptions& options) {
  std::mt19937 rng(path.seed + 1000);
  std::normal_distribution<double> unit(0.0, 1.0);
  auto noise = [&](double sigma) { return sigma * glm::dvec3(unit(rng), unit(rng), unit(rng)); };
  const glm::dmat3 camera_to_world = glm::transpose(cameras.world_to_camera);
  const double h = 1.0 / options.rate;
  std::vector<InertialSample> out;
  for (int i = 0; i * h <= path.seconds + 1e-9; ++i) {
    const double t = i * h;
    const PenPose pose = rig_pose(path, t, cameras.world_to_camera);
    // The pen's body frame in the world (z along the pen; x level unless the path turns it), and its
    // body-frame rates over the turn since the last sample (what the orientation filter integrates).
    auto body = [&](const PenPose& p) { return rig_body_to_world(p, cameras.world_to_camera); };
    const glm::dquat q = body(pose);
    const glm::dquat step = i == 0 ? glm::dquat(1, 0, 0, 0) : glm::inverse(body(rig_pose(path, t - h, cameras.world_to_camera))) * q;
    const glm::dvec3 rates = rotation_vector(step) / h;
    const glm::dmat3 world_to_body = glm::transpose(glm::mat3_cast(q));
    // The unit's acceleration by central differences (mm/s^2, cameras' frame), in the world, in m/s^2.
    // The paths are defined before 0 too (held, or moving on as they do): a one-sided difference at
    // the first sample read a moving pen's velocity / h as acceleration (4.7 m/s^2 on the pivot) and
    // started the orientation filter 0.7 rad off.
    auto unit_at = [&](double time) {
      const PenPose p = rig_pose(path, time, cameras.world_to_camera);
      return p.tip + p.axis * options.offset_mm;
    };
    const glm::dvec3 a_camera = (unit_at(t + h) - 2.0 * (pose.tip + pose.axis * options.offset_mm) + unit_at(t - h)) / (h * h);
    const glm::dvec3 a_world = camera_to_world * a_camera / 1000.0 + glm::dvec3(0, 0, 9.81);
    InertialSample s;
    s.t = t;
    s.gyro = rates + glm::dvec3(options.gyro_bias) + noise(options.gyro_noise);
    s.accel = world_to_body * a_world + noise(options.accel_noise);
    s.mag = world_to_body * glm::dvec3(20, 0, -40) + noise(options.mag_noise);
    out.push_back(s);
  }
  return out;
}

void write_synthetic_recording(const std::filesystem::path& folder, const RigPath& path, const StereoCameras& cameras,
                               const PenGeometry& pen, bool sensors, const std::string& frame_format) {
  if (frame_format != "png" && frame_format != "pgm") throw InputError("frame format '" + frame_format + "': png or pgm");
  std::error_code error;
  std::filesystem::create_directories(folder / "frames", error);
  if (error) throw InputError(folder.string() + ": cannot be created (" + error.message() + ")");
  std::mt19937 rng(path.seed);
  std::string frames, truth;
  std::vector<double> truth_times;  // the frame pairs' and the sensor samples'
  const int count = std::max(1, int(std::lround(path.seconds * path.fps)));
  for (int i = 0; i < count; ++i) {
    const double t_left = i / path.fps, t_right = t_left + path.camera_offset_s;
    const FramePair pair = render_pen_frames(cameras, pen, rig_pose(path, t_left, cameras.world_to_camera),
                                             rig_pose(path, t_right, cameras.world_to_camera), path.room, rng);
    char name[64];
    std::snprintf(name, sizeof name, "frames/%06d_", i);
    const std::string left = std::string(name) + "left." + frame_format, right = std::string(name) + "right." + frame_format;
    if (!opencv_io::write_image(folder / left, pair.left) || !opencv_io::write_image(folder / right, pair.right))
      throw InputError((folder / left).string() + ": cannot be written");
    frames += json{{"t_left", t_left}, {"t_right", t_right}, {"left", left}, {"right", right}}.dump() + "\n";
    truth_times.push_back(0.5 * (t_left + t_right));
  }
  const std::vector<InertialSample> inertial = sensors ? synthetic_inertial(path, cameras) : std::vector<InertialSample>{};
  for (const InertialSample& s : inertial) truth_times.push_back(s.t);
  std::sort(truth_times.begin(), truth_times.end());
  truth_times.erase(std::unique(truth_times.begin(), truth_times.end(), [](double a, double b) { return b - a < 1e-9; }),
                    truth_times.end());
  for (double t : truth_times) truth += json{{"t", t}, {"tip", to_json(rig_pose(path, t, cameras.world_to_camera).tip)}}.dump() + "\n";
  write_camera_file(folder / "cameras.json", cameras, pen);
  write_text_atomically(folder / "frames.jsonl", frames);
  write_text_atomically(folder / "truth.jsonl", truth);
  if (sensors) {
    std::string lines;
    for (const InertialSample& s : inertial)
      lines += json{{"t", s.t}, {"gyro", to_json(s.gyro)}, {"accel", to_json(s.accel)}, {"mag", to_json(s.mag)}}.dump() + "\n";
    write_text_atomically(folder / "sensors.jsonl", lines);
  } else {
    std::filesystem::remove(folder / "sensors.jsonl", error);
  }
}

}  // namespace airclay
