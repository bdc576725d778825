// A stand-in for the pen's sensor unit behind HidTransport: the tests drop, corrupt and unplug it.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "input/pen/sensor_report.hpp"
#include "input/pen/sensor_unit.hpp"

namespace airclay::test {

// A unit sending 1 kHz reports of a still pen, its clock just short of the 32-bit wrap.
class FakeUnit final : public HidTransport {
 public:
  std::atomic<bool> plugged{true}, drop_next{false}, corrupt_next{false};
  bool open(int vendor_id, int product_id) override { return plugged && vendor_id == 0x1209 && product_id == 0xA1C1; }
  int read(std::uint8_t* buffer, std::size_t size, int) override {
    if (!plugged) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    SensorReport r;
    device_us_ += 1000;
    r.device_us = device_us_;
    if (drop_next.exchange(false)) ++sequence_;
    r.sequence = ++sequence_;
    r.accel = {0, 0, 9.81}, r.mag = {20, 0, -40};
    auto bytes = encode_sensor_report(r);
    if (corrupt_next.exchange(false)) bytes[0] = 0x7F;
    std::copy(bytes.begin(), bytes.end(), buffer);
    return int(std::min(size, bytes.size()));
  }
  void close() override {}

 private:
  std::uint32_t device_us_ = 0xFFFFFFFFu - 50000;  // wraps 50 ms in
  std::uint8_t sequence_ = 250;
};

}  // namespace airclay::test
