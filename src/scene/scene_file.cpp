#include "scene/scene_file.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "core/atomic_file.hpp"
#include "core/input_file.hpp"
#include "core/json_text.hpp"
#include "core/error.hpp"
#include "core/gltf_io.hpp"
#include "core/log.hpp"
#include "core/mesh_io.hpp"
#include "core/output_paths.hpp"

namespace airclay {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

[[noreturn]] void bad(const fs::path& path, const std::string& where, const std::string& what) {
  throw InputError(path.string() + ": " + where + ": " + what);
}

glm::dvec3 read_vec3(const fs::path& path, const std::string& where, const json& j, glm::dvec3 fallback) {
  if (j.is_null()) return fallback;
  if (!j.is_array() || j.size() != 3) bad(path, where, "expected an array of 3 numbers");
  glm::dvec3 v;
  for (int k = 0; k < 3; ++k) {
    if (!j[k].is_number()) bad(path, where, "expected an array of 3 numbers");
    v[k] = j[k].get<double>();
    if (!std::isfinite(v[k])) bad(path, where, "non-finite number");
  }
  return v;
}

json write_vec3(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

std::string sanitised(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "object" : out;
}

// A glTF file's objects: their meshes shared as the file shares them, each transform as translation,
// rotation and scale where it is one, else baked into a copy of the mesh (a shear from a parent's
// uneven scale). The meshes have no source file: saving a scene writes them beside it.
Scene load_gltf_scene(const fs::path& path) {
  Scene scene;
  const GltfScene gltf = read_gltf(path);
  for (const std::string& note : gltf.notes) log::warn(path.string() + ": " + note);
  std::vector<MeshAssetPtr> assets(gltf.meshes.size());
  for (const GltfObject& o : gltf.objects) {
    ObjectSpec spec;
    spec.name = o.name;
    spec.color = o.color;
    Transform t;
    if (decompose_trs(o.transform, t.translation, t.rotation, t.scale)) {
      spec.transform = t;
      if (!assets[o.mesh]) {
        assets[o.mesh] = std::make_shared<MeshAsset>();
        assets[o.mesh]->mesh = gltf.meshes[o.mesh];
      }
      spec.mesh = assets[o.mesh];
    } else {
      spec.mesh = std::make_shared<MeshAsset>();
      GltfScene one;
      one.meshes.push_back(gltf.meshes[o.mesh]);
      one.objects.push_back({o.name, 0, o.transform, o.color});
      spec.mesh->mesh = merged_mesh(one);
    }
    assign_object(scene.registry, scene.registry.create(), spec);
  }
  return scene;
}

void save_gltf_scene(const Scene& scene, const fs::path& path) {
  GltfScene gltf;
  std::map<const MeshAsset*, std::size_t> index;
  for (Entity e : scene.objects()) {
    const ObjectSpec spec = snapshot_object(scene.registry, e);
    auto [it, added] = index.emplace(spec.mesh.get(), gltf.meshes.size());
    if (added) gltf.meshes.push_back(spec.mesh->mesh);
    gltf.objects.push_back({spec.name, it->second, model_matrix(scene.registry, e), spec.color});
  }
  write_gltf(gltf, path);
}

}  // namespace

bool is_scene_path(const fs::path& path) { return path.extension() == ".json"; }

std::vector<fs::path> mesh_sources(const Scene& scene) {
  std::vector<fs::path> out;
  for (Entity e : scene.objects())
    if (const auto* m = scene.registry.get<MeshComponent>(e); m && m->asset && !m->asset->source.empty())
      out.push_back(m->asset->source);
  return out;
}

namespace {
Scene load_checked_scene(const fs::path& path) {
  Scene scene;
  if (is_gltf_path(path)) return load_gltf_scene(path);
  if (!is_scene_path(path)) {
    auto asset = std::make_shared<MeshAsset>();
    read_mesh(path, asset->mesh);
    asset->source = fs::absolute(path);
    assign_object(scene.registry, scene.registry.create(),
                  ObjectSpec{path.stem().string(), asset, Transform{}, {0.8f, 0.8f, 0.8f}, false});
    return scene;
  }
  std::ifstream in = open_input_file(path, "a scene file");
  const json doc = parse_json(in, path.string());
  if (!doc.is_object() || !doc.contains("objects") || !doc["objects"].is_array())
    bad(path, "top level", "expected an object with an \"objects\" array");
  const fs::path base = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::map<fs::path, MeshAssetPtr> loaded;  // objects naming one file share one mesh
  std::size_t index = 0;
  for (const json& o : doc["objects"]) {
    const std::string where = "objects[" + std::to_string(index++) + "]";
    if (!o.is_object() || !o.contains("mesh") || !o["mesh"].is_string())
      bad(path, where, "expected an object with a \"mesh\" path");
    const fs::path mesh_path = fs::absolute(base / o["mesh"].get<std::string>()).lexically_normal();
    auto& asset = loaded[mesh_path];
    if (!asset) {
      asset = std::make_shared<MeshAsset>();
      read_mesh(mesh_path, asset->mesh);
      asset->source = mesh_path;
    }
    ObjectSpec spec;
    spec.mesh = asset;
    if (o.contains("name") && !o["name"].is_string()) bad(path, where + ".name", "expected a string");
    spec.name = o.value("name", mesh_path.stem().string());
    spec.transform.translation = read_vec3(path, where + ".translation", o.value("translation", json()), glm::dvec3(0.0));
    spec.transform.scale = read_vec3(path, where + ".scale", o.value("scale", json()), glm::dvec3(1.0));
    if (o.contains("rotation")) {
      const json& r = o["rotation"];
      if (!r.is_array() || r.size() != 4 || !std::all_of(r.begin(), r.end(), [](const json& v) { return v.is_number(); }))
        bad(path, where + ".rotation", "expected [w, x, y, z]");
      glm::dquat q(r[0].get<double>(), r[1].get<double>(), r[2].get<double>(), r[3].get<double>());
      if (glm::length(q) < 1e-12) bad(path, where + ".rotation", "zero quaternion");
      spec.transform.rotation = glm::normalize(q);
    }
    if (o.contains("color")) spec.color = glm::vec3(read_vec3(path, where + ".color", o["color"], glm::dvec3(0.8)));
    if (o.contains("selected") && !o["selected"].is_boolean()) bad(path, where + ".selected", "expected true or false");
    spec.selected = o.value("selected", false);
    assign_object(scene.registry, scene.registry.create(), spec);
  }
  if (doc.contains("camera") && doc["camera"].is_object()) {
    const json& c = doc["camera"];
    CameraState camera;
    camera.eye = read_vec3(path, "camera.eye", c.value("eye", json()), camera.eye);
    camera.target = read_vec3(path, "camera.target", c.value("target", json()), camera.target);
    if (c.contains("fov") && !c["fov"].is_number()) bad(path, "camera.fov", "expected a number");
    camera.fov_deg = c.value("fov", camera.fov_deg);
    if (!(camera.fov_deg > 1 && camera.fov_deg < 179)) bad(path, "camera.fov", "must be between 1 and 179 degrees");
    if (c.contains("orthographic")) {
      if (!c["orthographic"].is_boolean()) bad(path, "camera.orthographic", "expected true or false");
      camera.orthographic = c["orthographic"].get<bool>();
    }
    scene.camera = camera;
  }
  if (doc.contains("settings")) {
    if (!doc["settings"].is_object()) bad(path, "settings", "expected an object");
    scene.settings = doc["settings"];
  }
  return scene;
}

}  // namespace

Scene load_scene(const fs::path& path) {
  try {
    return load_checked_scene(path);
  } catch (const json::exception& e) {  // a value of a kind no check expected: still the file's fault
    throw InputError(path.string() + ": " + json_error_text(e));
  }
}

void save_scene(const Scene& scene, const fs::path& path) {
  if (is_gltf_path(path)) return save_gltf_scene(scene, path);
  const fs::path base = fs::absolute(path.has_parent_path() ? path.parent_path() : fs::path("."));
  std::set<std::string> used_names;
  const std::vector<fs::path> sources = mesh_sources(scene);
  // A changed mesh is written beside the scene under a name of its own, never over a file the scene
  // reads (another object's source).
  auto taken = [&](const std::string& file) {
    if (!used_names.insert(file).second) return true;
    const fs::path target = base / (file + ".off");
    return std::any_of(sources.begin(), sources.end(), [&](const fs::path& s) { return same_file(target, s); });
  };
  save_scene(scene, path, [&](const MeshAssetPtr& mesh, const std::string& object) {
    std::string file = path.stem().string() + "-" + sanitised(object);
    while (taken(file)) file += "_";
    write_mesh(mesh->mesh, base / (file + ".off"));
    return file + ".off";
  });
}

void save_scene(const Scene& scene, const fs::path& path, const MeshPlacer& place) {
  const fs::path base = fs::absolute(path.has_parent_path() ? path.parent_path() : fs::path("."));
  json doc;
  doc["objects"] = json::array();
  std::map<const MeshAsset*, std::string> written;
  for (Entity e : scene.objects()) {
    const ObjectSpec spec = snapshot_object(scene.registry, e);
    std::string& rel = written[spec.mesh.get()];
    if (rel.empty()) {
      if (spec.mesh->matches_source()) {
        rel = spec.mesh->source.lexically_relative(base).string();
        if (rel.empty()) rel = spec.mesh->source.string();
      } else {
        rel = place(spec.mesh, spec.name);
      }
    }
    json o;
    o["name"] = spec.name;
    o["mesh"] = rel;
    o["translation"] = write_vec3(spec.transform.translation);
    const auto& q = spec.transform.rotation;
    o["rotation"] = json::array({q.w, q.x, q.y, q.z});
    o["scale"] = write_vec3(spec.transform.scale);
    o["color"] = json::array({spec.color.r, spec.color.g, spec.color.b});
    if (spec.selected) o["selected"] = true;
    doc["objects"].push_back(o);
  }
  if (scene.camera) {
    doc["camera"] = {{"eye", write_vec3(scene.camera->eye)},
                     {"target", write_vec3(scene.camera->target)},
                     {"fov", scene.camera->fov_deg}};
    if (scene.camera->orthographic) doc["camera"]["orthographic"] = true;
  }
  doc["settings"] = scene.settings;
  write_text_atomically(path, doc.dump(2) + "\n");
}

}  // namespace airclay
