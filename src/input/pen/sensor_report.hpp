// The pen's sensor unit report, our own definition (docs/pen-device.md): a 32-byte HID input report,
// little-endian, sent at the unit's rate (100-1000 Hz).
//
//   byte  0      report id, 0x01
//   bytes 1-4    uint32 device time, microseconds (wraps after 71 minutes)
//   byte  5      uint8 sequence number (wraps; a gap counts dropped reports)
//   byte  6      buttons: bit 0 tip switch, bit 1 side button
//   byte  7      reserved, 0
//   bytes 8-13   int16 accelerometer x, y, z: 1/2048 g per count (+-16 g)
//   bytes 14-19  int16 gyroscope x, y, z: 1/16.4 degree/s per count (+-2000 degree/s)
//   bytes 20-25  int16 magnetometer x, y, z: 0.15 uT per count
//   bytes 26-31  reserved, 0
//
// Axes are the pen's body frame: z along the pen from the tip toward the LEDs, x toward the buttons.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "input/pen/orientation_filter.hpp"

namespace airclay {

inline constexpr std::size_t sensor_report_size = 32;
inline constexpr std::uint8_t sensor_report_id = 0x01;

struct SensorReport {
  std::uint32_t device_us = 0;
  std::uint8_t sequence = 0;
  unsigned buttons = 0;
  glm::dvec3 accel{0.0};  // m/s^2
  glm::dvec3 gyro{0.0};   // rad/s
  glm::dvec3 mag{0.0};    // uT
};

// Nothing for a report of the wrong size or id (a corrupt or foreign report).
std::optional<SensorReport> parse_sensor_report(std::span<const std::uint8_t> bytes);
// The report's bytes (values rounded to counts, clamped to the int16 range): what a unit sends; the
// tests' and the simulator's side.
std::array<std::uint8_t, sensor_report_size> encode_sensor_report(const SensorReport& report);

}  // namespace airclay
