// The scene file (JSON, ../shared/design.md): objects with mesh path (relative to the scene file),
// translation (mm), rotation [w,x,y,z], scale, colour; camera; settings.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace airclay {

// Loads a scene file, a glTF file (its objects, transforms and base colours), or a single mesh file
// as a scene of that one object at the origin. Meshes are read with read_mesh. Throws InputError
// naming the file and the bad field.
Scene load_scene(const std::filesystem::path& path);

// Saves the scene to path (through a temporary file). Each object's mesh is referenced by its source
// file when unchanged since loading, else written beside the scene as "<scene>-<object>.off". A
// .gltf or .glb path gets the objects, their transforms and colours as glTF (no camera, no settings).
void save_scene(const Scene& scene, const std::filesystem::path& path);

// Writes a changed mesh for save_scene and returns its file, relative to the scene's folder (an
// autosave keeps the files of meshes that did not change since its last write).
using MeshPlacer = std::function<std::string(const MeshAssetPtr& mesh, const std::string& object_name)>;
// save_scene for a .json path with the changed meshes written by `place`.
void save_scene(const Scene& scene, const std::filesystem::path& path, const MeshPlacer& place);

bool is_scene_path(const std::filesystem::path& path);  // .json

// The files a loaded scene was read from besides the scene file itself: its objects' mesh files.
std::vector<std::filesystem::path> mesh_sources(const Scene& scene);

}  // namespace airclay
