#include "input/leapc_source.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <vector>

#include "input/leapc_abi.hpp"

namespace airclay {
namespace {

glm::dvec3 vec(const leapc::Vector& v) { return {v.x, v.y, v.z}; }

}  // namespace

std::vector<std::string> leapc_library_names() {
  std::vector<std::string> names;
  if (const char* path = std::getenv("AIRCLAY_LEAPC")) names.emplace_back(path);
  for (const char* n : {"libLeapC.so", "libLeapC.so.5", "/usr/lib/ultraleap-hand-tracking-service/libLeapC.so"})
    names.emplace_back(n);
  return names;
}

Hand hand_from_leapc(const leapc::Hand& in) {
  Hand h;
  h.id = int(in.id);
  h.side = in.type == 0 ? HandSide::Left : HandSide::Right;
  h.palm_position = vec(in.palm.position);
  h.stabilized_position = vec(in.palm.stabilized_position);
  h.palm_normal = vec(in.palm.normal);
  h.direction = vec(in.palm.direction);
  h.joints[0] = h.palm_position;         // XR_HAND_JOINT_PALM_EXT
  h.joints[1] = vec(in.arm.next_joint);  // XR_HAND_JOINT_WRIST_EXT
  for (int k = 0; k < 5; ++k) {
    const leapc::Digit& d = in.digits[k];
    Finger f;
    f.type = FingerType(k);
    f.tip = vec(d.bones[3].next_joint);
    const glm::dvec3 along = f.tip - vec(d.bones[3].prev_joint);
    if (glm::length(along) > 1e-9) f.direction = glm::normalize(along);
    f.extended = d.is_extended != 0;
    h.fingers.push_back(f);
    // OpenXR's joints: the thumb has metacarpal, proximal, distal, tip (LeapC's thumb metacarpal is
    // empty, so its bones start one later); the fingers metacarpal ... tip.
    const int first = k == 0 ? 2 : 1 + 5 * k;
    const int from_bone = k == 0 ? 1 : 0;
    int joint = first;
    for (int b = from_bone; b < 4; ++b) h.joints[joint++] = vec(d.bones[b].prev_joint);
    h.joints[joint] = f.tip;
  }
  return h;
}

struct LeapcHandSource::State {
  void* library = nullptr;
  leapc::Connection connection = nullptr;
  leapc::PollConnection poll = nullptr;
  leapc::CloseConnection close = nullptr;
  leapc::DestroyConnection destroy = nullptr;
  std::vector<Hand> hands;  // of the newest tracking frame

  ~State() {
    if (connection) {
      if (close) close(connection);
      if (destroy) destroy(connection);
    }
    if (library) dlclose(library);
  }
};

LeapcHandSource::LeapcHandSource(std::unique_ptr<State> state) : state_(std::move(state)) {}
LeapcHandSource::~LeapcHandSource() = default;

std::unique_ptr<LeapcHandSource> LeapcHandSource::open(std::string& why_not) {
  auto s = std::make_unique<State>();
  std::string found;
  for (const std::string& name : leapc_library_names())
    if ((s->library = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL))) {
      found = name;
      break;
    }
  if (!s->library) {
    why_not = "libLeapC.so not installed (Ultraleap's Hand Tracking Software; or set AIRCLAY_LEAPC)";
    return nullptr;
  }
  auto create = reinterpret_cast<leapc::CreateConnection>(dlsym(s->library, "LeapCreateConnection"));
  auto open = reinterpret_cast<leapc::OpenConnection>(dlsym(s->library, "LeapOpenConnection"));
  s->poll = reinterpret_cast<leapc::PollConnection>(dlsym(s->library, "LeapPollConnection"));
  s->close = reinterpret_cast<leapc::CloseConnection>(dlsym(s->library, "LeapCloseConnection"));
  s->destroy = reinterpret_cast<leapc::DestroyConnection>(dlsym(s->library, "LeapDestroyConnection"));
  if (!create || !open || !s->poll || !s->destroy) {
    why_not = found + " lacks the LeapC connection functions";
    return nullptr;
  }
  if (leapc::failed(create(nullptr, &s->connection)) || !s->connection ||
      leapc::failed(open(s->connection))) {
    why_not = found + ": cannot connect to the Ultraleap tracking service";
    return nullptr;
  }
  // The service answers the first polls with its connection; give it a moment.
  for (int i = 0; i < 20; ++i) {
    leapc::ConnectionMessage m{};
    const leapc::Result r = s->poll(s->connection, 50, &m);
    if (r == leapc::kSuccess && m.type == leapc::kConnection) {
      return std::unique_ptr<LeapcHandSource>(new LeapcHandSource(std::move(s)));
    }
    if (leapc::failed(r) && r != leapc::kTimeout) break;
  }
  why_not = found + ": the Ultraleap tracking service did not answer";
  return nullptr;
}

std::optional<HandFrame> LeapcHandSource::poll(double now) {
  State& s = *state_;
  // Drain what is queued; keep the newest tracking frame (its pointers die at the next poll).
  for (int i = 0; i < 64; ++i) {
    leapc::ConnectionMessage m{};
    if (s.poll(s.connection, 0, &m) != leapc::kSuccess || m.type == leapc::kNone) break;
    if (m.type == leapc::kTracking && m.pointer) {
      const auto& e = *static_cast<const leapc::TrackingEvent*>(m.pointer);
      s.hands.clear();
      for (uint32_t k = 0; k < e.nHands; ++k) s.hands.push_back(hand_from_leapc(e.pHands[k]));
    } else if (m.type == leapc::kDeviceLost || m.type == leapc::kConnectionLost) {
      s.hands.clear();  // the tools let go of what the hands held
    }
  }
  HandFrame frame;
  frame.t = now;
  frame.hands = s.hands;
  return frame;
}

}  // namespace airclay
