#include "core/gltf_io.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <span>
#include <unordered_map>
#include <map>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/mesh_file_scan.hpp"
#include "core/mesh_build.hpp"
#include "core/polygon.hpp"

namespace airclay {
namespace {

namespace fs = std::filesystem;
constexpr double kMillimetresPerUnit = 1000.0;  // glTF's unit is the metre
constexpr const char* kNgonEncoding = "FB_ngon_encoding";

[[noreturn]] void fail(const fs::path& path, const std::string& what) { throw InputError(path.string() + ": " + what); }

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line.empty() ? "not a glTF file" : line;
}

// Images are never used (airclay draws base colours only): not decoding them keeps a textured model
// readable when its pictures are missing or in a format stb does not know.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

tinygltf::Model load_model(const fs::path& path) {
  const std::string text = read_input_file(path, "a glTF file", kMaxMeshFileBytes, std::ios::binary);
  if (text.empty()) fail(path, "file is empty");
  for (const char* compression : {"KHR_draco_mesh_compression", "EXT_meshopt_compression"})
    if (text.find(compression) != std::string::npos)
      fail(path, std::string("its meshes are compressed (") + compression +
                     "), which airclay cannot read: write it uncompressed (e.g. gltf-transform copy --no-compress)");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = text.size() >= 4 && std::memcmp(text.data(), "glTF", 4) == 0;
  const std::string base = path.has_parent_path() ? path.parent_path().string() : ".";
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(text.data()),
                                                       unsigned(text.size()), base)
                         : loader.LoadASCIIFromString(&model, &err, &warn, text.data(), unsigned(text.size()), base);
  if (!ok) fail(path, first_line(err));
  for (const std::string& required : model.extensionsRequired)
    if (required != "KHR_materials_pbrSpecularGlossiness" && required != "KHR_texture_transform" &&
        required != "KHR_mesh_quantization" && required != "KHR_materials_unlit")
      fail(path, "needs the extension " + required + ", which airclay does not know");
  return model;
}

// One accessor's elements as doubles, every byte checked to lie inside its buffer.
class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, int index, int type, const fs::path& path, const std::string& what)
      : path_(path), what_(what) {
    if (index < 0 || std::size_t(index) >= model.accessors.size()) bad("names accessor " + std::to_string(index) + ", which is not there");
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    if (a.sparse.isSparse) bad("is a sparse accessor, which airclay does not read");
    if (a.type != type) bad("has the wrong element type");
    components_ = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    component_type_ = a.componentType;
    component_size_ = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (component_size_ <= 0) bad("has an unknown component type");
    normalized_ = a.normalized;
    count_ = a.count;
    if (a.bufferView < 0 || std::size_t(a.bufferView) >= model.bufferViews.size()) bad("has no buffer view");
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(a.bufferView)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size()) bad("names a buffer that is not there");
    const std::vector<unsigned char>& buffer = model.buffers[std::size_t(view.buffer)].data;
    const int stride = a.ByteStride(view);
    if (stride <= 0) bad("has an invalid byte stride");
    stride_ = std::size_t(stride);
    const std::size_t element = std::size_t(components_) * std::size_t(component_size_);
    const std::size_t end = count_ == 0 ? 0 : a.byteOffset + (count_ - 1) * stride_ + element;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset || end > view.byteLength)
      bad("runs past the end of its buffer");
    data_ = buffer.data() + view.byteOffset + a.byteOffset;
  }
  std::size_t size() const { return count_; }
  double component(std::size_t element, int k) const {
    const unsigned char* p = data_ + element * stride_ + std::size_t(k) * std::size_t(component_size_);
    switch (component_type_) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: return read<float>(p);
      case TINYGLTF_COMPONENT_TYPE_DOUBLE: return read<double>(p);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return scaled(read<uint8_t>(p), 255.0);
      case TINYGLTF_COMPONENT_TYPE_BYTE: return std::max(-1.0, scaled(read<int8_t>(p), 127.0));
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return scaled(read<uint16_t>(p), 65535.0);
      case TINYGLTF_COMPONENT_TYPE_SHORT: return std::max(-1.0, scaled(read<int16_t>(p), 32767.0));
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return read<uint32_t>(p);
      case TINYGLTF_COMPONENT_TYPE_INT: return read<int32_t>(p);
    }
    bad("has an unknown component type");
  }
  bool integral() const {
    return component_type_ != TINYGLTF_COMPONENT_TYPE_FLOAT && component_type_ != TINYGLTF_COMPONENT_TYPE_DOUBLE && !normalized_;
  }
  [[noreturn]] void bad(const std::string& why) const { fail(path_, what_ + " " + why); }

 private:
  template <class T>
  static double read(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return double(v);
  }
  double scaled(double v, double max) const { return normalized_ ? v / max : v; }

  const fs::path& path_;
  std::string what_;
  const unsigned char* data_ = nullptr;
  std::size_t count_ = 0, stride_ = 0;
  int components_ = 0, component_type_ = 0, component_size_ = 0;
  bool normalized_ = false;
};

bool has_extension(const tinygltf::ExtensionMap& extensions, const char* name) { return extensions.count(name) != 0; }
bool uses_extension(const tinygltf::Model& model, const char* name) {
  return std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), name) != model.extensionsUsed.end();
}

// The triangles of a primitive in any of the three triangle modes, as index triples.
std::vector<uint32_t> primitive_triangles(const std::vector<uint32_t>& indices, int mode) {
  std::vector<uint32_t> t;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    t.assign(indices.begin(), indices.begin() + std::ptrdiff_t(indices.size() / 3 * 3));
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t k = 2; k < indices.size(); ++k) {
      const bool even = k % 2 == 0;  // every other triangle is listed the other way round
      t.insert(t.end(), {indices[k - 2], even ? indices[k - 1] : indices[k], even ? indices[k] : indices[k - 1]});
    }
  } else {  // fan
    for (std::size_t k = 2; k < indices.size(); ++k) t.insert(t.end(), {indices[0], indices[k - 1], indices[k]});
  }
  return t;
}

// FB_ngon_encoding: the triangles of one polygon follow each other, all starting at the polygon's
// first corner, as a fan. A run that does not chain as a fan is kept as its triangles.
void decode_polygons(const std::vector<uint32_t>& t, bool ngons, std::vector<std::vector<uint32_t>>& out) {
  for (std::size_t k = 0; k < t.size();) {
    std::size_t end = k + 3;
    if (ngons)
      while (end < t.size() && t[end] == t[k]) end += 3;
    bool fan = true;
    for (std::size_t j = k + 3; j < end && fan; j += 3) fan = t[j + 1] == t[j - 1];
    if (fan) {
      std::vector<uint32_t> polygon{t[k], t[k + 1]};
      for (std::size_t j = k; j < end; j += 3) polygon.push_back(t[j + 2]);
      out.push_back(std::move(polygon));
    } else {
      for (std::size_t j = k; j < end; j += 3) out.push_back({t[j], t[j + 1], t[j + 2]});
    }
    k = end;
  }
}

// Faces the welding made non-manifold (a vertex where two surfaces only touch, as Suzanne's eyes touch
// her head): added one by one, a face that does not fit gets a copy of one of its corners (the same
// copy for every face that needs one there), or of all of them; counts the copies and the faces left out.
struct Unwelded {
  std::size_t copies = 0, refused = 0;
};
Unwelded add_faces_unwelding(Mesh& mesh, const PolygonFaces& faces) {
  silence_openmesh_messages();
  Unwelded u;
  std::map<int, Mesh::VertexHandle> copy;
  auto copy_of = [&](int v) {
    auto [it, added] = copy.emplace(v, Mesh::VertexHandle());
    if (added) it->second = mesh.add_vertex(mesh.point(Mesh::VertexHandle(v)));
    return it->second;
  };
  std::vector<Mesh::VertexHandle> corners;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::span<const int> face = faces[f];
    corners.assign(face.size(), Mesh::VertexHandle());
    auto with = [&](std::ptrdiff_t copied) {  // -1: none copied; face.size(): all
      for (std::size_t k = 0; k < face.size(); ++k)
        corners[k] = copied == std::ptrdiff_t(face.size()) || copied == std::ptrdiff_t(k) ? copy_of(face[k]) : Mesh::VertexHandle(face[k]);
      return mesh.add_face(corners).is_valid();
    };
    bool added = with(-1);
    for (std::size_t k = 0; k <= face.size() && !added; ++k) added = with(std::ptrdiff_t(k));
    if (!added) ++u.refused;
  }
  // Copies no face took stay out of the mesh.
  for (auto [original, v] : copy) {
    if (mesh.is_isolated(v)) mesh.delete_vertex(v, false);
    else ++u.copies;
  }
  mesh.garbage_collection();
  mesh.update_normals();
  return u;
}

// A position's bits hashed: welding finds equal positions, not near ones.
struct PositionHash {
  std::size_t operator()(const std::array<double, 3>& q) const {
    std::size_t h = 0;
    for (double x : q) {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h ^= std::hash<std::uint64_t>()(bits) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
  }
};

// One glTF mesh's primitives as one polygon mesh, equal positions welded.
void build_mesh(const tinygltf::Model& model, std::size_t index, const fs::path& path, Mesh& mesh,
                std::vector<std::string>& notes) {
  const tinygltf::Mesh& source = model.meshes[index];
  const std::string name = "mesh " + std::to_string(index) + (source.name.empty() ? "" : " ('" + source.name + "')");
  std::unordered_map<std::array<double, 3>, int, PositionHash> welded;
  PolygonFaces faces;
  std::size_t skipped = 0, degenerate = 0;
  for (std::size_t p = 0; p < source.primitives.size(); ++p) {
    const tinygltf::Primitive& primitive = source.primitives[p];
    const std::string where = name + " primitive " + std::to_string(p);
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    const auto position = primitive.attributes.find("POSITION");
    if ((mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) ||
        position == primitive.attributes.end()) {
      ++skipped;
      continue;
    }
    const AccessorReader points(model, position->second, TINYGLTF_TYPE_VEC3, path, where + ": POSITION");
    welded.reserve(welded.size() + points.size());
    std::vector<int> vertex(points.size());
    for (std::size_t v = 0; v < points.size(); ++v) {
      std::array<double, 3> q;
      for (int k = 0; k < 3; ++k) {
        q[std::size_t(k)] = points.component(v, k) * kMillimetresPerUnit + 0.0;  // -0 welds with +0
        if (!std::isfinite(q[std::size_t(k)])) points.bad("has a non-finite coordinate at vertex " + std::to_string(v));
      }
      auto [it, added] = welded.emplace(q, int(mesh.n_vertices()));
      if (added) mesh.add_vertex(Vec3(q[0], q[1], q[2]));
      vertex[v] = it->second;
    }
    std::vector<uint32_t> indices;
    if (primitive.indices >= 0) {
      const AccessorReader list(model, primitive.indices, TINYGLTF_TYPE_SCALAR, path, where + ": indices");
      if (!list.integral()) list.bad("are not integers");
      indices.resize(list.size());
      for (std::size_t k = 0; k < list.size(); ++k) {
        const double i = list.component(k, 0);
        if (i < 0 || i >= double(points.size()))
          list.bad("hold " + std::to_string(std::int64_t(i)) + " at " + std::to_string(k) + ", past the " +
                   std::to_string(points.size()) + " vertices");
        indices[k] = uint32_t(i);
      }
    } else {
      indices.resize(points.size());
      for (std::size_t k = 0; k < indices.size(); ++k) indices[k] = uint32_t(k);
    }
    std::vector<std::vector<uint32_t>> polygons;
    const bool ngons = uses_extension(model, kNgonEncoding) && has_extension(primitive.extensions, kNgonEncoding);
    decode_polygons(primitive_triangles(indices, mode), ngons && mode == TINYGLTF_MODE_TRIANGLES, polygons);
    std::vector<int> corners;
    for (const std::vector<uint32_t>& polygon : polygons) {
      corners.clear();
      for (uint32_t i : polygon) corners.push_back(vertex[i]);
      // Welding can make corners of one face meet (a sliver, a triangle of two points): such a face
      // has no surface and is left out.
      std::vector<int> sorted = corners;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
        ++degenerate;
        continue;
      }
      faces.add(corners);
    }
  }
  if (skipped) notes.push_back(name + ": " + std::to_string(skipped) + " primitive(s) of points or lines left out");
  if (degenerate) notes.push_back(name + ": " + std::to_string(degenerate) + " face(s) without area left out");
  if (faces.size() == 0) return;
  const std::size_t vertices = mesh.n_vertices();
  if (add_polygon_faces(mesh, faces) != FacesAdded::SomeRefused) return;
  // Welding joined what the file keeps apart: built again, unwelding where it must.
  mesh.clear();
  std::vector<Vec3> points(vertices);
  for (const auto& [q, v] : welded) points[std::size_t(v)] = Vec3(q[0], q[1], q[2]);
  for (const Vec3& q : points) mesh.add_vertex(q);
  const Unwelded u = add_faces_unwelding(mesh, faces);
  if (u.copies) notes.push_back(name + ": " + std::to_string(u.copies) + " vertices where surfaces only touch kept apart");
  if (u.refused)
    notes.push_back(name + ": " + std::to_string(u.refused) + " of " + std::to_string(faces.size()) +
                    " faces left out: they would join an edge that has two faces already");
}

glm::dmat4 local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[std::size_t(c * 4 + r)];
    return m;
  }
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) m[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  if (node.rotation.size() == 4)
    m = m * glm::dmat4(glm::mat3_cast(glm::normalize(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]))));
  if (node.scale.size() == 3) m = m * glm::dmat4(glm::dmat3(glm::dvec3(node.scale[0], 0, 0), glm::dvec3(0, node.scale[1], 0), glm::dvec3(0, 0, node.scale[2])));
  return m;
}

struct SceneReader {
  const tinygltf::Model& model;
  const fs::path& path;
  GltfScene& scene;
  std::vector<int> mesh_of;      // glTF mesh -> index in scene.meshes, -1 not built yet
  std::vector<char> on_path;     // nodes on the way from the root to the node visited
  std::vector<char> visited;

  void visit(int index, const glm::dmat4& parent) {
    if (index < 0 || std::size_t(index) >= model.nodes.size()) fail(path, "names node " + std::to_string(index) + ", which is not there");
    if (on_path[std::size_t(index)]) {
      scene.notes.push_back("node " + std::to_string(index) + " is its own ancestor: the cycle is cut there");
      return;
    }
    const tinygltf::Node& node = model.nodes[std::size_t(index)];
    glm::dmat4 world = parent * local_matrix(node);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(world[c][r]) || !std::isfinite(world[3][r])) fail(path, "node " + std::to_string(index) + " has a non-finite transform");
    visited[std::size_t(index)] = 1;
    if (node.mesh >= 0) {
      if (std::size_t(node.mesh) >= model.meshes.size()) fail(path, "node " + std::to_string(index) + " names a mesh that is not there");
      int& built = mesh_of[std::size_t(node.mesh)];
      if (built < 0) {
        built = int(scene.meshes.size());
        build_mesh(model, std::size_t(node.mesh), path, scene.meshes.emplace_back(), scene.notes);
      }
      GltfObject o;
      o.name = !node.name.empty() ? node.name : !model.meshes[std::size_t(node.mesh)].name.empty()
                                                    ? model.meshes[std::size_t(node.mesh)].name
                                                    : "object " + std::to_string(scene.objects.size() + 1);
      o.mesh = std::size_t(built);
      o.transform = world;
      o.transform[3] = glm::dvec4(glm::dvec3(world[3]) * kMillimetresPerUnit, 1.0);
      o.color = base_color(model.meshes[std::size_t(node.mesh)]);
      scene.objects.push_back(o);
    }
    on_path[std::size_t(index)] = 1;
    for (int child : node.children) visit(child, world);
    on_path[std::size_t(index)] = 0;
  }

  glm::vec3 base_color(const tinygltf::Mesh& mesh) const {
    for (const tinygltf::Primitive& p : mesh.primitives)
      if (p.material >= 0 && std::size_t(p.material) < model.materials.size()) {
        const std::vector<double>& f = model.materials[std::size_t(p.material)].pbrMetallicRoughness.baseColorFactor;
        if (f.size() >= 3) return glm::clamp(glm::vec3(float(f[0]), float(f[1]), float(f[2])), 0.f, 1.f);
      }
    return glm::vec3(0.8f);
  }
};

// Whether every corner lies on the face's plane to 1e-5 of the face's size (0.01 mm on a metre;
// files printed with a few decimals leave their flat faces 1e-7 to 1e-5 off): then every
// triangulation of it is the same surface to that.
bool planar(const std::vector<Vec3>& points, const Vec3& normal) {
  const double length = normal.norm();
  if (!(length > 0)) return false;
  double size = 0;
  for (const Vec3& p : points) size = std::max(size, (p - points[0]).norm());
  for (const Vec3& p : points)
    if (std::abs(OpenMesh::dot(p - points[0], normal)) > 1e-5 * size * length) return false;
  return true;
}

// A mesh's faces as triangles laid out FB_ngon_encoding's way: each polygon a fan from one of its
// corners, consecutive fans from different corners. A face's fan is the rule's where its surface is
// one (core/polygon), or, where the face is flat, the fan from any corner that sees the whole face
// (a concave face's). A face whose every fan would start where the previous one did waits until
// another face has gone between (the faces of a subdivided mesh often share the least corner
// around a face point); one that no fan fits, or still waits at the end, goes as its surface
// triangles one by one, each from a corner other than the previous start (read back: triangles).
class NgonEncoder {
 public:
  explicit NgonEncoder(const Mesh& mesh) : mesh_(mesh) {}

  std::vector<uint32_t> encode() {
    std::deque<Face> waiting;
    for (auto f : mesh_.faces()) {
      Face face = fans_of(f);
      if (face.starts.empty()) emit_triangles(face);
      else if (!emit_fan(face)) waiting.push_back(std::move(face));
      // Each fan emitted may free one that waits for a start other than the last.
      for (auto it = waiting.begin(); it != waiting.end();)
        if (emit_fan(*it)) it = waiting.erase(it), it = waiting.begin();
        else ++it;
    }
    for (const Face& face : waiting) emit_triangles(face);
    return std::move(out_);
  }

 private:
  struct Face {
    std::vector<uint32_t> corner;
    std::vector<uint32_t> triangles;  // the rule's, into corner
    std::vector<std::size_t> starts;  // corners whose fan is the face's surface, the rule's first
  };

  Face fans_of(Mesh::FaceHandle f) const {
    Face face;
    std::vector<Vec3> points;
    for (auto v : mesh_.fv_range(f)) {
      face.corner.push_back(uint32_t(v.idx()));
      points.push_back(mesh_.point(v));
    }
    const std::size_t n = face.corner.size();
    face.triangles = surface_triangles(points);
    bool fan = true;
    for (std::size_t k = 3; k < face.triangles.size() && fan; k += 3) fan = face.triangles[k] == face.triangles[0];
    const Vec3 normal = newell_normal(points);
    auto fan_fits = [&](std::size_t s) {
      for (std::size_t k = 1; k + 1 < n; ++k)
        if (turns_against_or_flat(points[s], points[(s + k) % n], points[(s + k + 1) % n], normal)) return false;
      return true;
    };
    const bool any_corner = n == 3 || planar(points, normal);  // another corner's fan: the same surface
    const std::size_t rule = fan && !face.triangles.empty() ? face.triangles[0] : 0;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t s = (rule + j) % n;
      if ((fan && j == 0) || n == 3 || (any_corner && fan_fits(s))) face.starts.push_back(s);
    }
    return face;
  }

  bool emit_fan(const Face& face) {
    const std::size_t n = face.corner.size();
    for (std::size_t s : face.starts) {
      if (face.corner[s] == last_start_) continue;
      for (std::size_t k = 1; k + 1 < n; ++k)
        out_.insert(out_.end(), {face.corner[s], face.corner[(s + k) % n], face.corner[(s + k + 1) % n]});
      last_start_ = face.corner[s];
      return true;
    }
    return false;
  }

  void emit_triangles(const Face& face) {
    for (std::size_t k = 0; k + 2 < face.triangles.size(); k += 3) {
      std::array<uint32_t, 3> t{face.corner[face.triangles[k]], face.corner[face.triangles[k + 1]],
                                face.corner[face.triangles[k + 2]]};
      while (t[0] == last_start_) std::rotate(t.begin(), t.begin() + 1, t.end());
      out_.insert(out_.end(), t.begin(), t.end());
      last_start_ = t[0];
    }
  }

  const Mesh& mesh_;
  std::vector<uint32_t> out_;
  uint32_t last_start_ = ~0u;
};

int add_view(tinygltf::Model& model, const std::vector<unsigned char>& bytes, int target) {
  std::vector<unsigned char>& data = model.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = bytes.size();
  view.target = target;
  data.insert(data.end(), bytes.begin(), bytes.end());
  while (data.size() % 4) data.push_back(0);
  model.bufferViews.push_back(view);
  return int(model.bufferViews.size() - 1);
}

template <class T>
std::vector<unsigned char> as_bytes(const std::vector<T>& values) {
  std::vector<unsigned char> bytes(values.size() * sizeof(T));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

struct MeshAccessors {
  int positions = -1, indices = -1;
};

MeshAccessors add_mesh_data(tinygltf::Model& model, const Mesh& mesh) {
  std::vector<float> positions;
  positions.reserve(mesh.n_vertices() * 3);
  tinygltf::Accessor p;
  p.minValues.assign(3, std::numeric_limits<double>::infinity());
  p.maxValues.assign(3, -std::numeric_limits<double>::infinity());
  for (auto v : mesh.vertices())
    for (int k = 0; k < 3; ++k) {
      const float x = float(mesh.point(v)[k] / kMillimetresPerUnit);
      positions.push_back(x);
      p.minValues[std::size_t(k)] = std::min(p.minValues[std::size_t(k)], double(x));
      p.maxValues[std::size_t(k)] = std::max(p.maxValues[std::size_t(k)], double(x));
    }
  const std::vector<uint32_t> indices = NgonEncoder(mesh).encode();
  p.bufferView = add_view(model, as_bytes(positions), TINYGLTF_TARGET_ARRAY_BUFFER);
  p.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  p.count = mesh.n_vertices();
  p.type = TINYGLTF_TYPE_VEC3;
  model.accessors.push_back(p);
  tinygltf::Accessor i;
  i.bufferView = add_view(model, as_bytes(indices), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  i.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  i.count = indices.size();
  i.type = TINYGLTF_TYPE_SCALAR;
  model.accessors.push_back(i);
  return {int(model.accessors.size() - 2), int(model.accessors.size() - 1)};
}

// A node's transform: translation, rotation and scale where the matrix is one, else the matrix
// baked into a copy of the mesh (glTF allows no shear).
bool set_node_transform(tinygltf::Node& node, const glm::dmat4& m) {
  glm::dvec3 t, s;
  glm::dquat r;
  if (!decompose_trs(m, t, r, s)) return false;
  t /= kMillimetresPerUnit;
  if (glm::length(t) > 0) node.translation = {t.x, t.y, t.z};
  if (std::abs(r.w) < 1 - 1e-15) node.rotation = {r.x, r.y, r.z, r.w};
  if (s != glm::dvec3(1.0)) node.scale = {s.x, s.y, s.z};
  return true;
}

}  // namespace

bool is_gltf_path(const fs::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

GltfScene read_gltf(const fs::path& path) {
  const tinygltf::Model model = load_model(path);
  GltfScene scene;
  SceneReader reader{model, path, scene, std::vector<int>(model.meshes.size(), -1), std::vector<char>(model.nodes.size(), 0),
                     std::vector<char>(model.nodes.size(), 0)};
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const std::size_t chosen = model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size() ? std::size_t(model.defaultScene) : 0;
    roots = model.scenes[chosen].nodes;
  } else {  // no scene: every node that is nobody's child
    std::vector<char> child(model.nodes.size(), 0);
    for (const tinygltf::Node& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && std::size_t(c) < child.size()) child[std::size_t(c)] = 1;
    for (std::size_t k = 0; k < model.nodes.size(); ++k)
      if (!child[k]) roots.push_back(int(k));
  }
  for (int root : roots) reader.visit(root, glm::dmat4(1.0));
  // Objects whose mesh kept no face (lines, points) are not objects of a polygon model.
  std::erase_if(scene.objects, [&](const GltfObject& o) { return scene.meshes[o.mesh].n_faces() == 0; });
  if (scene.objects.empty())
    fail(path, "holds no triangles (" + std::to_string(model.nodes.size()) + " nodes, " + std::to_string(model.meshes.size()) +
                   " meshes" + (scene.notes.empty() ? "" : "; " + scene.notes.front()) + ")");
  return scene;
}

void write_gltf(const GltfScene& scene, const fs::path& path) {
  if (!is_gltf_path(path)) fail(path, "not a glTF path (expected .gltf or .glb)");
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "airclay";
  model.buffers.emplace_back();
  model.extensionsUsed.push_back(kNgonEncoding);
  std::map<std::size_t, MeshAccessors> data;           // airclay mesh -> its accessors
  std::map<std::pair<std::size_t, std::array<float, 3>>, int> meshes;  // (mesh, colour) -> glTF mesh
  std::map<std::array<float, 3>, int> materials;
  std::deque<Mesh> baked;  // meshes of objects whose transform shears
  tinygltf::Scene root;
  auto glTF_mesh = [&](const Mesh& mesh, std::size_t key, glm::vec3 color, const std::string& name) {
    const std::array<float, 3> rgb{color.r, color.g, color.b};
    auto [it, added] = meshes.emplace(std::pair{key, rgb}, int(model.meshes.size()));
    if (!added) return it->second;
    auto [accessors, fresh] = data.emplace(key, MeshAccessors{});
    if (fresh) accessors->second = add_mesh_data(model, mesh);
    auto [material, new_material] = materials.emplace(rgb, int(model.materials.size()));
    if (new_material) {
      tinygltf::Material m;
      m.name = "colour " + std::to_string(model.materials.size() + 1);
      m.pbrMetallicRoughness.baseColorFactor = {rgb[0], rgb[1], rgb[2], 1.0};
      m.pbrMetallicRoughness.metallicFactor = 0.0;
      m.pbrMetallicRoughness.roughnessFactor = 0.7;
      model.materials.push_back(m);
    }
    tinygltf::Primitive p;
    p.attributes["POSITION"] = accessors->second.positions;
    p.indices = accessors->second.indices;
    p.material = material->second;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    p.extensions[kNgonEncoding] = tinygltf::Value(tinygltf::Value::Object());
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(p);
    model.meshes.push_back(m);
    return it->second;
  };
  for (const GltfObject& o : scene.objects) {
    if (o.mesh >= scene.meshes.size()) throw std::logic_error("write_gltf: an object names a mesh that is not there");
    const Mesh& mesh = scene.meshes[o.mesh];
    if (mesh.n_faces() == 0) continue;
    tinygltf::Node node;
    node.name = o.name;
    if (set_node_transform(node, o.transform)) {
      node.mesh = glTF_mesh(mesh, o.mesh, o.color, o.name);
    } else {
      Mesh& copy = baked.emplace_back(mesh);
      for (auto v : copy.vertices()) copy.set_point(v, to_vec3(glm::dvec3(o.transform * glm::dvec4(to_glm(copy.point(v)), 1.0))));
      node.mesh = glTF_mesh(copy, scene.meshes.size() + baked.size(), o.color, o.name);
    }
    root.nodes.push_back(int(model.nodes.size()));
    model.nodes.push_back(node);
  }
  if (model.nodes.empty()) fail(path, "nothing to write: no object has a face");
  model.scenes.push_back(root);
  model.defaultScene = 0;
  const bool binary = lower_extension(path) == ".glb";
  write_atomically(path, [&](const fs::path& tmp) {
    tinygltf::TinyGLTF writer;
    return writer.WriteGltfSceneToFile(&model, tmp.string(), true, true, !binary, binary);
  });
}

Mesh merged_mesh(const GltfScene& scene) {
  if (scene.objects.size() == 1 && scene.objects[0].transform == glm::dmat4(1.0)) return scene.meshes[scene.objects[0].mesh];
  Mesh out;
  PolygonFaces faces;
  std::vector<int> corners;
  for (const GltfObject& o : scene.objects) {
    const Mesh& mesh = scene.meshes[o.mesh];
    const int base = int(out.n_vertices());
    for (auto v : mesh.vertices()) out.add_vertex(to_vec3(glm::dvec3(o.transform * glm::dvec4(to_glm(mesh.point(v)), 1.0))));
    const bool mirrored = glm::determinant(glm::dmat3(o.transform)) < 0;  // a mirror turns the faces inside out
    for (auto f : mesh.faces()) {
      corners.clear();
      for (auto v : mesh.fv_range(f)) corners.push_back(base + v.idx());
      if (mirrored) std::reverse(corners.begin(), corners.end());
      faces.add(corners);
    }
  }
  add_polygon_faces(out, faces);
  return out;
}

}  // namespace airclay
