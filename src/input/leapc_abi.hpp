// The part of Ultraleap's LeapC interface (version 5) that airclay uses, declared here because no
// LeapC header is packaged for Debian: the library is loaded with dlopen at run time. Layouts follow
// LeapC.h, which packs every struct to 1 byte; the sizes are checked below so a mistake fails the
// build, not a user's session.
#pragma once

#include <cstdint>

namespace airclay::leapc {

#pragma pack(push, 1)
struct Vector {
  float x, y, z;
};
struct Quaternion {
  float x, y, z, w;
};
struct Bone {
  Vector prev_joint, next_joint;  // base (towards the heart) and end, mm
  float width;
  Quaternion rotation;
};
struct Digit {
  int32_t finger_id;
  Bone bones[4];  // metacarpal (zero length for the thumb), proximal, intermediate, distal
  uint32_t is_extended;
};
struct Palm {
  Vector position, stabilized_position, velocity, normal;
  float width;
  Vector direction;
  Quaternion orientation;
};
struct Hand {
  uint32_t id, flags, type;  // type: 0 left, 1 right
  float confidence;
  uint64_t visible_time;
  float pinch_distance, grab_angle, pinch_strength, grab_strength;
  Palm palm;
  Digit digits[5];  // thumb, index, middle, ring, pinky
  Bone arm;
};
struct FrameHeader {
  void* reserved;
  int64_t frame_id, timestamp;
};
struct TrackingEvent {
  FrameHeader info;
  int64_t tracking_frame_id;
  uint32_t nHands;
  Hand* pHands;
  float framerate;
};
struct ConnectionMessage {
  uint32_t size;
  uint32_t type;
  const void* pointer;  // the event, by type
  uint32_t device_id;
};
#pragma pack(pop)

static_assert(sizeof(Bone) == 44 && sizeof(Digit) == 184 && sizeof(Palm) == 80 && sizeof(Hand) == 1084);
static_assert(sizeof(TrackingEvent) == 48 && sizeof(ConnectionMessage) == 20);

using Connection = void*;
using Result = uint32_t;
inline constexpr Result kSuccess = 0, kTimeout = 0xE2010004;
inline bool failed(Result r) { return (r & 0x80000000u) != 0; }

enum EventType : uint32_t {
  kNone = 0,
  kConnection = 1,
  kConnectionLost = 2,
  kDevice = 3,
  kTracking = 0x100,
  kDeviceLost = 0x104,
};

using CreateConnection = Result (*)(const void* config, Connection* connection);
using OpenConnection = Result (*)(Connection connection);
using PollConnection = Result (*)(Connection connection, uint32_t timeout_ms, ConnectionMessage* message);
using CloseConnection = void (*)(Connection connection);
using DestroyConnection = void (*)(Connection connection);

}  // namespace airclay::leapc
