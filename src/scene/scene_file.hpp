// The scene file (JSON, ../shared/design.md): objects with mesh path (relative to the scene file),
// translation (mm), rotation [w,x,y,z], scale, colour; camera; settings.
#pragma once

#include <filesystem>

#include "scene/scene.hpp"

namespace airclay {

// Loads a scene file, or a single mesh file as a scene of that one object at the origin. Meshes are
// read with read_mesh. Throws InputError naming the file and the bad field.
Scene load_scene(const std::filesystem::path& path);

// Saves the scene to path (through a temporary file). Each object's mesh is referenced by its source
// file when unchanged since loading, else written beside the scene as "<scene>-<object>.off".
void save_scene(const Scene& scene, const std::filesystem::path& path);

bool is_scene_path(const std::filesystem::path& path);  // .json

}  // namespace airclay
