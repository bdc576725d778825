// The pen's sensor unit: its HID report (docs/pen-device.md) and the reader thread, against a fake
// device that can drop, corrupt and be unplugged.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "input/pen/sensor_report.hpp"
#include "input/pen/sensor_unit.hpp"
#include "fake_sensor_unit.hpp"

namespace airclay {
namespace {

using test::FakeUnit;

TEST(SensorReport, RoundTripsToTheCountsResolution) {
  SensorReport r;
  r.device_us = 0xFEDCBA98u, r.sequence = 200, r.buttons = 3;
  r.accel = {0.1, -0.2, 9.81}, r.gyro = {0.5, -1.0, 0.01}, r.mag = {20, 0, -40};
  const auto bytes = encode_sensor_report(r);
  EXPECT_EQ(bytes[0], sensor_report_id);
  const auto back = parse_sensor_report(bytes);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->device_us, r.device_us);
  EXPECT_EQ(back->sequence, 200);
  EXPECT_EQ(back->buttons, 3u);
  EXPECT_LT(glm::length(back->accel - r.accel), 9.81 / 2048);
  EXPECT_LT(glm::length(back->gyro - r.gyro), M_PI / 180 / 16.4);
  EXPECT_LT(glm::length(back->mag - r.mag), 0.15);
  // Out of range: clamped to the int16 counts, not wrapped round to the other sign.
  r.accel = {1000, -1000, 0};
  const auto clamped = parse_sensor_report(encode_sensor_report(r));
  EXPECT_NEAR(clamped->accel.x, 32767 * 9.80665 / 2048, 1e-9);
  EXPECT_NEAR(clamped->accel.y, -32768 * 9.80665 / 2048, 1e-9);
  // Wrong size or id: not a report.
  EXPECT_FALSE(parse_sensor_report(std::span(bytes).first(31)));
  auto foreign = bytes;
  foreign[0] = 0x02;
  EXPECT_FALSE(parse_sensor_report(foreign));
}

template <typename Condition>
bool wait_for(Condition&& condition, double seconds = 3.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(SensorUnit, ReadsOnItsThreadCountsDropsAndCorruptionAndSurvivesAnUnplug) {
  auto owned = std::make_unique<FakeUnit>();
  FakeUnit* device = owned.get();
  SensorUnitOptions options;
  options.reconnect_seconds = 0.05;
  SensorUnit unit(std::move(owned), options);
  std::vector<InertialSample> got;
  ASSERT_TRUE(wait_for([&] {
    for (const auto& s : unit.take()) got.push_back(s);
    return got.size() >= 120;  // past the device clock's wrap
  }));
  EXPECT_EQ(unit.status(), SensorStatus::Connected);
  for (std::size_t i = 1; i < got.size(); ++i)
    ASSERT_NEAR(got[i].t - got[i - 1].t, 0.001, 1e-4) << "the device clock, unwrapped, at " << i;
  EXPECT_NEAR(got.back().accel.z, 9.81, 0.005);

  device->drop_next = true;
  ASSERT_TRUE(wait_for([&] { return unit.dropped() == 1; }));
  device->corrupt_next = true;  // unreadable, so lost as well
  ASSERT_TRUE(wait_for([&] { return unit.corrupt() == 1 && unit.dropped() == 2; }));

  device->plugged = false;
  ASSERT_TRUE(wait_for([&] { return unit.status() == SensorStatus::Missing; }));
  unit.take();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(unit.take().empty()) << "nothing while unplugged";
  const double before = got.back().t;
  device->plugged = true;
  std::vector<InertialSample> after;
  ASSERT_TRUE(wait_for([&] {
    for (const auto& s : unit.take()) after.push_back(s);
    return after.size() >= 10;
  }));
  EXPECT_EQ(unit.status(), SensorStatus::Connected);
  EXPECT_EQ(unit.connections(), 2u);
  EXPECT_GT(after.front().t, before + 0.1) << "re-anchored to the host's clock after the gap";
}

TEST(SensorUnit, AMissingUnitIsMissingAndStopsPromptly) {
  auto owned = std::make_unique<FakeUnit>();
  owned->plugged = false;
  const auto start = std::chrono::steady_clock::now();
  {
    SensorUnit unit(std::move(owned));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(unit.status(), SensorStatus::Missing);
    EXPECT_TRUE(unit.take().empty());
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
  // The real transport, with no such device here: it does not open.
  EXPECT_FALSE(make_hidapi_transport()->open(0x1209, 0xA1C1));
}

}  // namespace
}  // namespace airclay
