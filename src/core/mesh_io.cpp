#include "core/mesh_io.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/gltf_io.hpp"
#include "core/log.hpp"
#include "core/mesh_build.hpp"
#include "core/mesh_file_scan.hpp"

namespace airclay {
namespace {

// OpenMesh 9's ASCII OFF and OBJ writers convert points to single precision; these keep all 17
// significant digits so a write-read round trip is exact (docs/architecture.md).
bool write_text_polygons(const Mesh& mesh, const std::filesystem::path& path, MeshFormat format) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  if (format == MeshFormat::Off) std::fprintf(f, "OFF\n%zu %zu 0\n", mesh.n_vertices(), mesh.n_faces());
  else std::fprintf(f, "# airclay\n");
  const char* vertex = format == MeshFormat::Off ? "%.17g %.17g %.17g\n" : "v %.17g %.17g %.17g\n";
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    std::fprintf(f, vertex, p[0], p[1], p[2]);
  }
  const int base = format == MeshFormat::Off ? 0 : 1;
  for (auto face : mesh.faces()) {
    if (format == MeshFormat::Off) std::fprintf(f, "%u", mesh.valence(face));
    else std::fputc('f', f);
    for (auto v : mesh.fv_range(face)) std::fprintf(f, " %d", v.idx() + base);
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  return std::fclose(f) == 0 && ok;
}

}  // namespace

Mesh read_mesh(const std::filesystem::path& path) {
  Mesh mesh;
  read_mesh(path, mesh);
  return mesh;
}

[[noreturn]] void throw_faces_dropped(const std::filesystem::path& path, const DeclaredContent& declared, const Mesh& mesh) {
  const std::size_t dropped = declared.faces - std::min(declared.faces, mesh.n_faces());
  throw InputError(path.string() + ": " + std::to_string(dropped) + " of " + std::to_string(declared.faces) +
                   " faces dropped: non-manifold (complex) edges, repeated or degenerate vertices");
}

namespace {
std::optional<Mesh::VertexHandle> first_non_finite_vertex(const Mesh& mesh) {
  for (auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return v;
  }
  return std::nullopt;
}
}  // namespace

// An OFF or OBJ file as the scan parsed it: its points in full precision, its faces in one pass.
void build_scanned(const std::filesystem::path& path, const DeclaredContent& declared, Mesh& mesh) {
  reserve_vertices_on_huge_pages(mesh, declared.points.size());
  for (const auto& q : declared.points) mesh.add_vertex(Vec3(q[0], q[1], q[2]));
  if (add_polygon_faces(mesh, declared.polygons) == FacesAdded::SomeRefused) throw_faces_dropped(path, declared, mesh);
}

// An STL as the scan parsed it: a triangle soup whose corners at one position were merged. A
// triangle the merged vertices cannot take (an edge used twice the same way, where soups of several
// shells touch) gets copies of its corners, as OpenMesh's own STL reader does; one with a repeated
// corner has no area and is left out (said once).
void build_triangle_soup(const std::filesystem::path& path, const DeclaredContent& declared, Mesh& mesh) {
  reserve_vertices_on_huge_pages(mesh, declared.points.size());
  for (const auto& q : declared.points) mesh.add_vertex(Vec3(q[0], q[1], q[2]));
  std::size_t degenerate = 0, copied = 0;
  for (std::size_t f = 0; f < declared.polygons.size(); ++f) {
    const std::span<const int> c = declared.polygons[f];
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
      ++degenerate;
      continue;
    }
    std::array<Mesh::VertexHandle, 3> corners{Mesh::VertexHandle(c[0]), Mesh::VertexHandle(c[1]), Mesh::VertexHandle(c[2])};
    if (mesh.add_face(corners.data(), 3).is_valid()) continue;
    for (auto& v : corners) {
      const Vec3 p = mesh.point(v);  // a copy: adding a vertex may move the points
      v = mesh.add_vertex(p);
    }
    mesh.add_face(corners.data(), 3);
    ++copied;
  }
  if (degenerate)
    log::warn(path.string() + ": " + std::to_string(degenerate) + " triangles with a repeated corner (no area) left out");
  if (degenerate || copied) {  // corners only those triangles had are left without a face
    mesh.delete_isolated_vertices();
    mesh.garbage_collection();
  }
  mesh.update_normals();
}

void read_mesh(const std::filesystem::path& path, Mesh& mesh) {
  silence_openmesh_messages();
  if (is_gltf_path(path)) {  // a glTF scene read as one mesh: every object's faces where the scene puts them
    const GltfScene scene = read_gltf(path);
    for (const std::string& note : scene.notes) log::warn(path.string() + ": " + note);
    mesh = merged_mesh(scene);
    return;
  }
  const DeclaredContent declared = scan_mesh_file(path);
  mesh.clear();
  for (const std::string& note : declared.notes) log::warn(path.string() + ": " + note);
  if (declared.format == MeshFormat::Stl) {
    build_triangle_soup(path, declared, mesh);
    return;
  }
  if (declared.format != MeshFormat::Ply) {  // OFF and OBJ, parsed by the scan
    build_scanned(path, declared, mesh);
    return;
  }
  // PLY: OpenMesh reads it, and what it read is checked against what the scan found.
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::read_mesh(mesh, path.string(), options))
    throw InputError(path.string() + ": OpenMesh could not read the file");

  if (declared.vertices && mesh.n_vertices() > *declared.vertices) {
    // OpenMesh keeps a face it cannot attach (complex edge or vertex) by giving it copies of its
    // vertices: the model is no longer what the file says.
    std::size_t split = 0;
    for (auto f : mesh.faces())
      for (auto v : mesh.fv_range(f))
        if (std::size_t(v.idx()) >= *declared.vertices) {
          ++split;
          break;
        }
    throw InputError(path.string() + ": " + std::to_string(split) + " of " + std::to_string(declared.faces) +
                     " faces have non-manifold (complex) edges or vertices; OpenMesh could only keep them by "
                     "duplicating " + std::to_string(mesh.n_vertices() - *declared.vertices) + " vertices");
  }
  if (declared.vertices && mesh.n_vertices() != *declared.vertices)
    throw InputError(path.string() + ": read " + std::to_string(mesh.n_vertices()) + " of the " +
                     std::to_string(*declared.vertices) + " vertices the file declares");
  if (mesh.n_faces() != declared.faces) throw_faces_dropped(path, declared, mesh);
  if (const auto v = first_non_finite_vertex(mesh))
    throw InputError(path.string() + ": vertex " + std::to_string(v->idx()) + " has a non-finite coordinate");
  mesh.update_normals();
}

void check_mesh_output(const std::filesystem::path& path) {
  if (!is_gltf_path(path)) mesh_format_from_path(path);
}

void write_mesh(const Mesh& mesh, const std::filesystem::path& path) {
  silence_openmesh_messages();
  // A result with a non-finite point is broken, never written as if it were one.
  if (const auto v = first_non_finite_vertex(mesh)) {
    const Vec3& p = mesh.point(*v);
    throw InputError(path.string() + ": not written: vertex " + std::to_string(v->idx()) + " of the result is not finite (" +
                     std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")");
  }
  if (is_gltf_path(path)) {
    GltfScene scene;
    scene.meshes.push_back(mesh);
    scene.objects.push_back({path.stem().string(), 0, glm::dmat4(1.0), glm::vec3(0.8f)});
    write_gltf(scene, path);
    return;
  }
  const MeshFormat format = mesh_format_from_path(path);
  OpenMesh::IO::Options options;
  if (format == MeshFormat::Stl) {
    // STL holds triangles only: the user asked for that format, so the copy written is triangulated.
    options += OpenMesh::IO::Options::Binary;
    Mesh triangles = mesh;
    triangles.triangulate();
    triangles.update_face_normals();
    write_atomically(path, [&](const std::filesystem::path& tmp) {
      return OpenMesh::IO::write_mesh(triangles, tmp.string(), options, 17);
    });
    return;
  }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    if (format == MeshFormat::Off || format == MeshFormat::Obj) return write_text_polygons(mesh, tmp, format);
    return OpenMesh::IO::write_mesh(mesh, tmp.string(), options, 17);
  });
}

}  // namespace airclay
