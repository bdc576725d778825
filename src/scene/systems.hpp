// Systems run in a fixed order once a frame. The schedule is explicit (registration order), so what
// a system sees of the frame is defined: input before interaction, interaction before bounds.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace airclay {

using System = std::function<void(Scene&, double dt_seconds)>;

class SystemSchedule {
 public:
  void add(std::string name, System system) { systems_.push_back({std::move(name), std::move(system)}); }
  void run(Scene& scene, double dt_seconds) {
    for (auto& s : systems_) s.fn(scene, dt_seconds);
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (auto& s : systems_) out.push_back(s.name);
    return out;
  }

 private:
  struct Entry {
    std::string name;
    System fn;
  };
  std::vector<Entry> systems_;
};

// Recomputes LocalBounds for objects whose mesh revision changed.
void update_bounds_system(Scene& scene, double dt_seconds);

}  // namespace airclay
