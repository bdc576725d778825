// A stand-in libLeapC.so for tests (loaded through AIRCLAY_LEAPC): it speaks the LeapC connection
// calls airclay uses and plays a scripted right hand (id 7): pointing, palm at (100 t, 250, 0) mm
// moving +x at 100 mm/s, one tracking frame every 5 ms. AIRCLAY_FAKE_LEAP_LOST_S: after that many
// seconds the device is reported lost once and no more frames come.
#include <chrono>
#include <cstdlib>

#include "input/leapc_abi.hpp"

namespace {

using namespace airclay::leapc;
using Clock = std::chrono::steady_clock;

struct FakeConnection {
  bool opened = false, greeted = false, lost = false;
  Clock::time_point start, last_frame;
  TrackingEvent event{};
  Hand hand{};
  int64_t frame = 0;
};

Vector v(float x, float y, float z) { return {x, y, z}; }

void bone(Bone& b, Vector from, Vector to) {
  b.prev_joint = from;
  b.next_joint = to;
  b.width = 15;
  b.rotation = {0, 0, 0, 1};
}

void fill_hand(Hand& h, double t) {
  h = Hand{};
  h.id = 7;
  h.type = 1;
  h.confidence = 1;
  const float px = float(100 * t), py = 250, pz = 0;
  h.palm.position = h.palm.stabilized_position = v(px, py, pz);
  h.palm.normal = v(0, -1, 0);
  h.palm.direction = v(0, 0, -1);
  h.palm.orientation = {0, 0, 0, 1};
  h.palm.width = 80;
  bone(h.arm, v(px, py, pz + 250), v(px, py, pz + 40));
  for (int k = 0; k < 5; ++k) {
    Digit& d = h.digits[k];
    d.finger_id = 70 + k;
    const float x = px + 20.f * (float(k) - 2.f);
    const bool extended = k == 1;
    d.is_extended = extended;
    bone(d.bones[0], v(x, py, pz + 30), v(x, py, pz - 20));
    if (extended) {
      bone(d.bones[1], v(x, py, pz - 20), v(x, py, pz - 60));
      bone(d.bones[2], v(x, py, pz - 60), v(x, py, pz - 85));
      bone(d.bones[3], v(x, py, pz - 85), v(x, py, pz - 105));
    } else {
      bone(d.bones[1], v(x, py, pz - 20), v(x, py - 30, pz - 40));
      bone(d.bones[2], v(x, py - 30, pz - 40), v(x, py - 40, pz - 20));
      bone(d.bones[3], v(x, py - 40, pz - 20), v(x, py - 30, pz - 5));
    }
  }
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) Result LeapCreateConnection(const void*, Connection* out) {
  *out = new FakeConnection;
  return kSuccess;
}

__attribute__((visibility("default"))) Result LeapOpenConnection(Connection c) {
  auto* f = static_cast<FakeConnection*>(c);
  f->opened = true;
  f->start = f->last_frame = Clock::now();
  return kSuccess;
}

__attribute__((visibility("default"))) Result LeapPollConnection(Connection c, uint32_t, ConnectionMessage* m) {
  auto* f = static_cast<FakeConnection*>(c);
  *m = ConnectionMessage{sizeof(ConnectionMessage), kNone, nullptr, 0};
  if (!f->opened) return 0xE2010005;  // not connected
  if (!f->greeted) {
    f->greeted = true;
    m->type = kConnection;
    return kSuccess;
  }
  const auto now = Clock::now();
  const double t = std::chrono::duration<double>(now - f->start).count();
  const char* lost_s = std::getenv("AIRCLAY_FAKE_LEAP_LOST_S");
  if (lost_s && t > std::atof(lost_s)) {
    if (f->lost) return kTimeout;
    f->lost = true;
    m->type = kDeviceLost;
    return kSuccess;
  }
  if (now - f->last_frame < std::chrono::milliseconds(5)) return kTimeout;
  f->last_frame = now;
  fill_hand(f->hand, t);
  f->event = TrackingEvent{};
  f->event.info.frame_id = f->event.tracking_frame_id = ++f->frame;
  f->event.nHands = 1;
  f->event.pHands = &f->hand;
  f->event.framerate = 200;
  m->type = kTracking;
  m->pointer = &f->event;
  return kSuccess;
}

__attribute__((visibility("default"))) void LeapCloseConnection(Connection c) {
  static_cast<FakeConnection*>(c)->opened = false;
}

__attribute__((visibility("default"))) void LeapDestroyConnection(Connection c) { delete static_cast<FakeConnection*>(c); }

}  // extern "C"
