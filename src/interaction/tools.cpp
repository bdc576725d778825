#include "interaction/tools.hpp"

namespace airclay {

const char* to_string(Tool tool) {
  switch (tool) {
    case Tool::Grab: return "grab";
    case Tool::Navigate: return "navigate";
    case Tool::SelectPlane: return "select by plane";
    case Tool::SelectSphere: return "select by sphere";
    case Tool::Patch: return "patch transform";
    case Tool::Sculpt: return "sculpt";
    case Tool::Extrude: return "extrude";
    case Tool::Grasp: return "three-finger grasp";
    case Tool::Boolean: return "boolean";
    case Tool::Deform: return "deform";
  }
  return "?";
}

std::optional<Tool> tool_for_key(const std::string& key) {
  static constexpr Tool kTools[] = {Tool::Grab,  Tool::Navigate, Tool::SelectPlane, Tool::SelectSphere, Tool::Patch,
                                    Tool::Sculpt, Tool::Extrude, Tool::Grasp,       Tool::Boolean, Tool::Deform};
  if (key.size() == 2 && key[0] == 'f' && key[1] >= '1' && key[1] <= '9') return kTools[key[1] - '1'];
  if (key == "f10") return Tool::Deform;
  return std::nullopt;
}

}  // namespace airclay
