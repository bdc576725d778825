#include "input/pen/pen_settings.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace airclay {
namespace {

using nlohmann::json;

void read_positive(const json& j, const char* key, double& value, const std::string& where) {
  if (!j.contains(key)) return;
  if (!j[key].is_number() || !(j[key].get<double>() > 0))
    throw InputError(where + "." + key + ": must be a positive number");
  value = j[key].get<double>();
}

void read_int(const json& j, const char* key, int& value, int low, int high, const std::string& where) {
  if (!j.contains(key)) return;
  if (!j[key].is_number_integer() || j[key].get<long long>() < low || j[key].get<long long>() > high)
    throw InputError(where + "." + key + ": must be an integer from " + std::to_string(low) + " to " + std::to_string(high));
  value = j[key].get<int>();
}

void read_number(const json& j, const char* key, double& value, double low, double high, const std::string& where) {
  if (!j.contains(key)) return;
  if (!j[key].is_number() || !(j[key].get<double>() >= low && j[key].get<double>() <= high))
    throw InputError(where + "." + key + ": must be a number from " + std::to_string(int(low)) + " to " + std::to_string(int(high)));
  value = j[key].get<double>();
}

// A camera: a device index (a number) or a name OpenCV opens (a string).
void read_camera(const json& j, const char* key, std::string& value, const std::string& where) {
  if (!j.contains(key)) return;
  if (j[key].is_number_integer() && j[key].get<long long>() >= 0) value = std::to_string(j[key].get<long long>());
  else if (j[key].is_string()) value = j[key].get<std::string>();
  else throw InputError(where + "." + key + ": must be a device index or a device name");
}

}  // namespace

PenSettings pen_settings_from_json(const json& j, PenSettings s, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": must be an object");
  if (j.contains("kalman")) {
    const json& k = j["kalman"];
    const std::string at = where + ".kalman";
    if (!k.is_object()) throw InputError(at + ": must be an object");
    PenKalmanOptions& o = s.track.kalman;
    read_positive(k, "acceleration_sigma", o.acceleration_sigma, at);
    read_positive(k, "sensor_acceleration_sigma", o.sensor_acceleration_sigma, at);
    read_positive(k, "bias_sigma", o.bias_sigma, at);
    read_positive(k, "initial_bias_sigma", o.initial_bias_sigma, at);
    read_positive(k, "still_acceleration_sigma", o.still_acceleration_sigma, at);
    read_positive(k, "still_velocity_sigma", o.still_velocity_sigma, at);
    read_positive(k, "orientation_sigma", o.orientation_sigma, at);
    read_positive(k, "initial_orientation_sigma", o.initial_orientation_sigma, at);
    read_positive(k, "axis_floor_sigma", o.axis_floor_sigma, at);
    read_positive(k, "gravity_north_sigma", o.gravity_north_sigma, at);
    if (k.contains("measurement_sigma")) {
      const json& m = k["measurement_sigma"];
      if (!m.is_array() || m.size() != 3 || !m[0].is_number() || !m[1].is_number() || !m[2].is_number() ||
          !(m[0].get<double>() > 0 && m[1].get<double>() > 0 && m[2].get<double>() > 0))
        throw InputError(at + ".measurement_sigma: must be 3 positive numbers (mm: x, y, depth)");
      o.measurement_sigma = {m[0].get<double>(), m[1].get<double>(), m[2].get<double>()};
    }
  }
  if (j.contains("still")) {
    const json& k = j["still"];
    const std::string at = where + ".still";
    if (!k.is_object()) throw InputError(at + ": must be an object");
    read_positive(k, "accel_noise", s.track.still.accel_noise, at);
    read_positive(k, "k", s.track.still.k, at);
    read_positive(k, "max_rate", s.track.still.max_rate, at);
    read_positive(k, "window_seconds", s.track.still.window_seconds, at);
  }
  if (j.contains("coast_seconds")) read_positive(j, "coast_seconds", s.track.coast_seconds, where);
  read_positive(j, "gate_sigmas", s.track.gate_sigmas, where);
  read_positive(j, "gate_mm", s.track.gate_mm, where);
  if (j.contains("sensor_rate_samples")) {
    if (!j["sensor_rate_samples"].is_boolean()) throw InputError(where + ".sensor_rate_samples: must be true or false");
    s.track.sensor_rate_samples = j["sensor_rate_samples"].get<bool>();
  }
  if (j.contains("sensor_unit")) {
    const json& k = j["sensor_unit"];
    const std::string at = where + ".sensor_unit";
    if (!k.is_object()) throw InputError(at + ": must be an object");
    read_int(k, "vendor_id", s.devices.vendor_id, 0, 0xFFFF, at);
    read_int(k, "product_id", s.devices.product_id, 0, 0xFFFF, at);
    read_number(k, "offset_mm", s.track.sensor_offset_mm, -100, 300, at);
  }
  if (j.contains("cameras")) {
    const json& k = j["cameras"];
    const std::string at = where + ".cameras";
    if (!k.is_object()) throw InputError(at + ": must be an object");
    read_camera(k, "left", s.devices.left_camera, at);
    read_camera(k, "right", s.devices.right_camera, at);
    read_camera(k, "side_by_side", s.devices.side_by_side_camera, at);
    if (k.contains("calibration")) {
      if (!k["calibration"].is_string()) throw InputError(at + ".calibration: must be a file name");
      s.devices.calibration = k["calibration"].get<std::string>();
    }
  }
  return s;
}

json to_json(const PenKalmanOptions& k, const StillOptions& still) {
  return {{"kalman",
           {{"acceleration_sigma", k.acceleration_sigma},
            {"sensor_acceleration_sigma", k.sensor_acceleration_sigma},
            {"bias_sigma", k.bias_sigma},
            {"initial_bias_sigma", k.initial_bias_sigma},
            {"still_acceleration_sigma", k.still_acceleration_sigma},
            {"still_velocity_sigma", k.still_velocity_sigma},
            {"orientation_sigma", k.orientation_sigma},
            {"initial_orientation_sigma", k.initial_orientation_sigma},
            {"axis_floor_sigma", k.axis_floor_sigma},
            {"gravity_north_sigma", k.gravity_north_sigma},
            {"measurement_sigma", {k.measurement_sigma.x, k.measurement_sigma.y, k.measurement_sigma.z}}}},
          {"still",
           {{"accel_noise", still.accel_noise}, {"k", still.k}, {"max_rate", still.max_rate}, {"window_seconds", still.window_seconds}}}};
}

}  // namespace airclay
