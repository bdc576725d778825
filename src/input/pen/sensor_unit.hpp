// The pen's sensor unit over HID (hidapi; report layout in sensor_report.hpp and docs/pen-device.md),
// read on its own thread. Reports become InertialSamples on the host's clock (the device's microsecond
// clock, unwrapped, anchored to the host at the first report after each connection and re-anchored
// when the two part by more than 0.1 s). Unplugging is a read error: the unit closes the device,
// reports Missing, and tries to open it again every `reconnect_seconds` until it is back.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "input/pen/orientation_filter.hpp"

namespace airclay {

// The device side, behind an interface so tests can unplug it.
class HidTransport {
 public:
  virtual ~HidTransport() = default;
  virtual bool open(int vendor_id, int product_id) = 0;
  // Bytes read into `buffer` (0 when nothing came within timeout_ms); negative on an error (unplugged).
  virtual int read(std::uint8_t* buffer, std::size_t size, int timeout_ms) = 0;
  virtual void close() = 0;
};
std::unique_ptr<HidTransport> make_hidapi_transport();

enum class SensorStatus { Missing, Connected, Silent };  // Silent: open, but no report for 0.5 s
const char* to_string(SensorStatus s);

struct SensorUnitOptions {
  int vendor_id = 0x1209, product_id = 0xA1C1;
  double reconnect_seconds = 0.5;
};

class SensorUnit {
 public:
  // `clock`: the host's time in seconds (the application's frame clock); steady_clock when empty.
  SensorUnit(std::unique_ptr<HidTransport> transport, SensorUnitOptions options = {}, std::function<double()> clock = {});
  ~SensorUnit();
  SensorUnit(const SensorUnit&) = delete;
  SensorUnit& operator=(const SensorUnit&) = delete;

  // The samples since the last call, in order.
  std::vector<InertialSample> take();
  SensorStatus status() const { return status_.load(); }
  std::size_t dropped() const { return dropped_.load(); }      // lost, by sequence gaps (corrupt ones too)
  std::size_t corrupt() const { return corrupt_.load(); }      // reports of the wrong size or id
  std::size_t connections() const { return connections_.load(); }

 private:
  void run();

  std::unique_ptr<HidTransport> transport_;
  SensorUnitOptions options_;
  std::function<double()> clock_;
  std::atomic<bool> stop_{false};
  std::atomic<SensorStatus> status_{SensorStatus::Missing};
  std::atomic<std::size_t> dropped_{0}, corrupt_{0}, connections_{0};
  std::mutex mutex_;
  std::vector<InertialSample> pending_;
  std::thread thread_;
};

}  // namespace airclay
