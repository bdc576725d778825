#include "interaction/boolean_hand_system.hpp"

#include <utility>

#include "input/working_volume.hpp"
#include "interaction/grab_system.hpp"
#include "interaction/hand_space.hpp"
#include "scene/scene_commands.hpp"

namespace airclay {
namespace {

constexpr double kAimMemory = 0.6;      // s: a tap picks what the ray met this recently
constexpr double kMarkerRadius = 6.0;   // mm: seen at arm's length

}  // namespace

void BooleanHandSystem::update(const HandFrame& frame, const std::vector<Gesture>& gestures, Scene& scene,
                               CommandStack& commands, BooleanTool& tool) {
  shapes_.clear();
  const double yaw = scene_yaw(scene);
  for (const Hand& hand : frame.hands) {
    const Finger* index = hand.finger(FingerType::Index);
    if (!index || !index->extended) continue;
    const auto hit = picker_.pick(scene, device_to_scene(index->tip, yaw), pointing_axis(hand, yaw));
    if (!hit) continue;
    aimed_ = hit->entity;
    aimed_at_ = frame.t;
    shapes_.push_back({ToolShape::Kind::Sphere, hit->point, {0, 1, 0}, kMarkerRadius, tool.state() == BooleanTool::State::Idle});
    break;
  }
  for (const Gesture& g : gestures) {
    if (g.type == GestureType::KeyTap || g.type == GestureType::ScreenTap) tap(scene, commands, tool, frame.t);
    if (g.type == GestureType::Circle) circle(scene, tool);
    if (g.type == GestureType::Swipe && tool.state() != BooleanTool::State::Idle) {
      tool.cancel();
      notices_.push_back("Boolean: cancelled");
    }
  }
}

void BooleanHandSystem::tap(Scene& scene, CommandStack& commands, BooleanTool& tool, double t) {
  if (tool.state() == BooleanTool::State::Ready) {
    notices_.push_back(std::string("Boolean: applied the ") + to_string(tool.shown()) + "; Ctrl+Z undoes it");
    tool.apply(scene, commands);
    return;
  }
  if (tool.state() != BooleanTool::State::Idle) return;
  if (t - aimed_at_ > kAimMemory || !scene.registry.alive(aimed_)) return;
  std::set<Entity> picked = selected_entities(scene);
  if (!picked.erase(aimed_)) picked.insert(aimed_);  // a tap on a selected object lets it go
  commands.execute(std::make_unique<SelectCommand>(picked), scene);
}

void BooleanHandSystem::circle(Scene& scene, BooleanTool& tool) {
  if (tool.state() == BooleanTool::State::Ready) {
    tool.show_next();
    return;
  }
  if (tool.state() != BooleanTool::State::Idle) return;
  const std::set<Entity> picked = selected_entities(scene);
  if (picked.size() != 2) {
    notices_.push_back("Boolean: point and tap to select two objects, then draw a circle (" +
                       std::to_string(picked.size()) + " selected)");
    return;
  }
  tool.start(scene, *picked.begin(), *picked.rbegin());
  notices_.push_back("Boolean: computing...");
}

std::vector<std::string> BooleanHandSystem::take_notices() { return std::exchange(notices_, {}); }

}  // namespace airclay
