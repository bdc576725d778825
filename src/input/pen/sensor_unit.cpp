#include "input/pen/sensor_unit.hpp"
#include "input/pen/steady_clock.hpp"

#include <hidapi.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "input/pen/sensor_report.hpp"

namespace airclay {
namespace {

class HidapiTransport final : public HidTransport {
 public:
  HidapiTransport() : initialised_(hid_init() == 0) {}
  ~HidapiTransport() override { close(); }
  bool open(int vendor_id, int product_id) override {
    close();
    if (!initialised_) return false;
    device_ = hid_open(std::uint16_t(vendor_id), std::uint16_t(product_id), nullptr);
    return device_ != nullptr;
  }
  int read(std::uint8_t* buffer, std::size_t size, int timeout_ms) override {
    return device_ ? hid_read_timeout(device_, buffer, size, timeout_ms) : -1;
  }
  void close() override {
    if (device_) hid_close(device_);
    device_ = nullptr;
  }

 private:
  bool initialised_;
  hid_device* device_ = nullptr;
};

constexpr std::size_t max_pending = 10000;  // about 10 s at 1 kHz: a caller that stopped taking loses the oldest

}  // namespace

std::unique_ptr<HidTransport> make_hidapi_transport() { return std::make_unique<HidapiTransport>(); }

const char* to_string(SensorStatus s) {
  switch (s) {
    case SensorStatus::Missing: return "missing";
    case SensorStatus::Connected: return "connected";
    case SensorStatus::Silent: return "silent";
  }
  return "?";
}

SensorUnit::SensorUnit(std::unique_ptr<HidTransport> transport, SensorUnitOptions options, std::function<double()> clock)
    : transport_(std::move(transport)), options_(options), clock_(clock ? std::move(clock) : steady_seconds) {
  thread_ = std::thread([this] { run(); });
}

SensorUnit::~SensorUnit() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  transport_->close();
}

std::vector<InertialSample> SensorUnit::take() {
  std::lock_guard lock(mutex_);
  std::vector<InertialSample> out;
  out.swap(pending_);
  return out;
}

void SensorUnit::run() {
  bool open = false;
  std::optional<std::uint8_t> last_sequence;
  std::uint64_t device_us = 0;       // unwrapped
  std::uint32_t last_raw = 0;
  double anchor = 0;                 // host time of device time 0
  bool anchored = false;
  double last_report = 0;
  std::uint8_t buffer[64];
  while (!stop_) {
    if (!open) {
      open = transport_->open(options_.vendor_id, options_.product_id);
      if (!open) {
        status_ = SensorStatus::Missing;
        wait_unless_stopped(stop_, clock_, options_.reconnect_seconds);
        continue;
      }
      ++connections_;
      status_ = SensorStatus::Connected;
      last_sequence.reset(), anchored = false;
      last_report = clock_();
    }
    const int n = transport_->read(buffer, sizeof buffer, 50);
    const double now = clock_();
    if (n < 0) {  // unplugged: close, and look for it again
      transport_->close();
      open = false;
      status_ = SensorStatus::Missing;
      continue;
    }
    if (n == 0) {
      if (now - last_report > 0.5) status_ = SensorStatus::Silent;
      continue;
    }
    const std::optional<SensorReport> report = parse_sensor_report({buffer, std::size_t(n)});
    if (!report) {
      ++corrupt_;
      continue;
    }
    last_report = now;
    status_ = SensorStatus::Connected;
    if (last_sequence) dropped_ += std::uint8_t(report->sequence - *last_sequence - 1);
    last_sequence = report->sequence;
    if (!anchored) device_us = report->device_us;
    else device_us += std::uint32_t(report->device_us - last_raw);  // modulo 2^32: the wrap unwrapped
    last_raw = report->device_us;
    const double device_seconds = double(device_us) * 1e-6;
    // The two clocks drift apart (100 ppm is 0.1 s in 17 minutes): follow slowly, jump only when far.
    if (!anchored || std::abs(anchor + device_seconds - now) > 0.1) anchor = now - device_seconds, anchored = true;
    else anchor += 0.001 * (now - (anchor + device_seconds));
    InertialSample s{anchor + device_seconds, report->gyro, report->accel, report->mag, report->buttons};
    std::lock_guard lock(mutex_);
    if (pending_.size() >= max_pending) pending_.erase(pending_.begin());
    pending_.push_back(s);
  }
}

}  // namespace airclay
