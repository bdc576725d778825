#include "input/pen/sensor_report.hpp"

#include <algorithm>
#include <cmath>

namespace airclay {
namespace {

constexpr double g = 9.80665;
constexpr double accel_per_count = g / 2048.0;                    // m/s^2
constexpr double gyro_per_count = (M_PI / 180.0) / 16.4;          // rad/s
constexpr double mag_per_count = 0.15;                            // uT

std::int16_t i16(std::span<const std::uint8_t> b, std::size_t at) {
  return std::int16_t(std::uint16_t(b[at]) | std::uint16_t(b[at + 1]) << 8);
}

glm::dvec3 vec(std::span<const std::uint8_t> b, std::size_t at, double scale) {
  return scale * glm::dvec3(i16(b, at), i16(b, at + 2), i16(b, at + 4));
}

void put(std::array<std::uint8_t, sensor_report_size>& b, std::size_t at, const glm::dvec3& v, double scale) {
  for (int k = 0; k < 3; ++k) {
    const long count = std::clamp(std::lround(v[k] / scale), -32768L, 32767L);
    const auto u = std::uint16_t(std::int16_t(count));
    b[at + 2 * k] = std::uint8_t(u & 0xFF), b[at + 2 * k + 1] = std::uint8_t(u >> 8);
  }
}

}  // namespace

std::optional<SensorReport> parse_sensor_report(std::span<const std::uint8_t> b) {
  if (b.size() != sensor_report_size || b[0] != sensor_report_id) return std::nullopt;
  SensorReport r;
  r.device_us = std::uint32_t(b[1]) | std::uint32_t(b[2]) << 8 | std::uint32_t(b[3]) << 16 | std::uint32_t(b[4]) << 24;
  r.sequence = b[5];
  r.buttons = b[6] & 0x3u;
  r.accel = vec(b, 8, accel_per_count);
  r.gyro = vec(b, 14, gyro_per_count);
  r.mag = vec(b, 20, mag_per_count);
  return r;
}

std::array<std::uint8_t, sensor_report_size> encode_sensor_report(const SensorReport& r) {
  std::array<std::uint8_t, sensor_report_size> b{};
  b[0] = sensor_report_id;
  for (int k = 0; k < 4; ++k) b[1 + k] = std::uint8_t(r.device_us >> (8 * k));
  b[5] = r.sequence;
  b[6] = std::uint8_t(r.buttons & 0x3u);
  put(b, 8, r.accel, accel_per_count);
  put(b, 14, r.gyro, gyro_per_count);
  put(b, 20, r.mag, mag_per_count);
  return b;
}

}  // namespace airclay
