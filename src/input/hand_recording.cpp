#include "input/hand_recording.hpp"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/input_file.hpp"
#include "core/json_text.hpp"
#include "core/error.hpp"

namespace airclay {
namespace {

using nlohmann::json;

const char* kFingerNames[] = {"thumb", "index", "middle", "ring", "pinky"};

struct Bad {
  std::string what;
};

glm::dvec3 vec3(const json& j, const char* key) {
  if (!j.contains(key)) throw Bad{std::string("missing \"") + key + "\""};
  const json& v = j[key];
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    throw Bad{std::string("\"") + key + "\" must be [x, y, z]"};
  glm::dvec3 out(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  if (!std::isfinite(out.x) || !std::isfinite(out.y) || !std::isfinite(out.z))
    throw Bad{std::string("\"") + key + "\" is not finite"};
  return out;
}

HandFrame parse_frame(const json& j) {
  if (!j.is_object()) throw Bad{"expected a JSON object"};
  HandFrame f;
  if (!j.contains("t")) throw Bad{"missing time \"t\""};
  if (!j["t"].is_number()) throw Bad{"time \"t\" is not a number"};
  f.t = j["t"].get<double>();
  if (j.contains("keys")) {
    if (!j["keys"].is_array()) throw Bad{"\"keys\" must be an array of key names"};
    for (const json& k : j["keys"]) {
      if (!k.is_string()) throw Bad{"\"keys\" must be an array of key names"};
      f.keys.push_back(k.get<std::string>());
    }
  }
  if (!j.contains("hands")) return f;
  if (!j["hands"].is_array()) throw Bad{"\"hands\" must be an array"};
  for (const json& h : j["hands"]) {
    Hand hand;
    hand.id = h.value("id", 0);
    const std::string side = h.value("side", "right");
    if (side != "left" && side != "right") throw Bad{"hand \"side\" must be left or right"};
    hand.side = side == "left" ? HandSide::Left : HandSide::Right;
    if (!h.contains("palm") || !h["palm"].is_object()) throw Bad{"hand without \"palm\""};
    const json& palm = h["palm"];
    hand.palm_position = vec3(palm, "position");
    hand.stabilized_position = palm.contains("stabilized") ? vec3(palm, "stabilized") : hand.palm_position;
    if (palm.contains("normal")) hand.palm_normal = vec3(palm, "normal");
    if (palm.contains("direction")) hand.direction = vec3(palm, "direction");
    if (h.contains("fingers")) {
      if (!h["fingers"].is_array()) throw Bad{"\"fingers\" must be an array"};
      for (const json& fj : h["fingers"]) {
        Finger finger;
        const std::string type = fj.value("type", "");
        const auto it = std::find(std::begin(kFingerNames), std::end(kFingerNames), type);
        if (it == std::end(kFingerNames)) throw Bad{"finger \"type\" must be thumb, index, middle, ring or pinky"};
        finger.type = FingerType(it - std::begin(kFingerNames));
        finger.tip = vec3(fj, "tip");
        if (fj.contains("direction")) finger.direction = vec3(fj, "direction");
        finger.extended = fj.value("extended", true);
        hand.fingers.push_back(finger);
      }
    }
    f.hands.push_back(hand);
  }
  return f;
}

json vec_json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

const HandFrame* HandRecording::at(double t) const {
  if (frames.empty()) return nullptr;
  auto it = std::upper_bound(frames.begin(), frames.end(), t, [](double v, const HandFrame& f) { return v < f.t; });
  return it == frames.begin() ? &frames.front() : &*(it - 1);
}

HandRecording read_hand_recording(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path, "a hand recording");
  HandRecording rec;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      HandFrame f = parse_frame(parse_json(line, path.string() + ":" + std::to_string(number)));
      if (!rec.frames.empty() && f.t < rec.frames.back().t) throw Bad{"time goes backwards"};
      rec.frames.push_back(std::move(f));
    } catch (const json::parse_error&) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": not valid JSON");
    } catch (const json::type_error& e) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": " + json_error_text(e));
    } catch (const Bad& e) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": " + e.what);
    }
  }
  if (rec.frames.empty()) throw InputError(path.string() + ": no frames");
  return rec;
}

void write_hand_recording(const HandRecording& recording, const std::filesystem::path& path) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp);
    for (const HandFrame& f : recording.frames) {
      json j{{"t", f.t}, {"hands", json::array()}, {"keys", f.keys}};
      for (const Hand& h : f.hands) {
        json hj{{"id", h.id},
                {"side", h.side == HandSide::Left ? "left" : "right"},
                {"palm",
                 {{"position", vec_json(h.palm_position)},
                  {"stabilized", vec_json(h.stabilized_position)},
                  {"normal", vec_json(h.palm_normal)},
                  {"direction", vec_json(h.direction)}}},
                {"fingers", json::array()}};
        for (const Finger& fi : h.fingers)
          hj["fingers"].push_back({{"type", kFingerNames[int(fi.type)]},
                                   {"tip", vec_json(fi.tip)},
                                   {"direction", vec_json(fi.direction)},
                                   {"extended", fi.extended}});
        j["hands"].push_back(hj);
      }
      out << j.dump() << '\n';
    }
    return bool(out);
  });
}

}  // namespace airclay
