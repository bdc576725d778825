// The pen's settings in the config (config/airclay.json, "pen"): the Kalman filter's Q and R and the
// still detector, as `airclay pen-tune` writes them, and the devices (cameras, sensor unit).
//
//   "pen": {"kalman": {"acceleration_sigma": 340, "sensor_acceleration_sigma": 42, "bias_sigma": 80,
//                      "measurement_sigma": [0.011, 0.014, 0.051], ...},
//           "still": {"accel_noise": 0.05, ...},
//           "sensor_unit": {"vendor_id": 4660, "product_id": 22136},
//           "cameras": {"left": 0, "right": 1, "calibration": "cameras.json"}}   (or "side_by_side": 0)
// Every key is optional; what is missing keeps its default.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>

#include "input/pen/pen_samples.hpp"

namespace airclay {

struct PenDeviceSettings {
  int vendor_id = 0x1209, product_id = 0xA1C1;  // the sensor unit (docs/pen-device.md)
  // The cameras as StereoCaptureOptions names them: a device index, a path or URL, an image pattern.
  std::string left_camera = "0", right_camera = "1";
  std::string side_by_side_camera;  // not empty: one stream with both views side by side
  std::string calibration;          // cameras.json of `airclay calibrate`; empty: the rig's example cameras
};

struct PenSettings {
  TrackOptions track;
  PenDeviceSettings devices;
};

// Reads `j` (the "pen" object) over `base`. Throws InputError naming `where` and the key for a value
// of the wrong type or out of range (sigmas must be positive).
PenSettings pen_settings_from_json(const nlohmann::json& j, PenSettings base, const std::string& where);
// The filter's part ("kalman" and "still") as pen-tune writes it.
nlohmann::json to_json(const PenKalmanOptions& kalman, const StillOptions& still);

}  // namespace airclay
