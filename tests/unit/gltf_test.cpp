// glTF in and out (core/gltf_io, scene/scene_file) on files no one here wrote: the Khronos sample
// models Debian's assimp-testmodels ships (good and broken ones), a scene exported by Blender 3.4's own
// glTF exporter (tests/data/blender, made by scripts/make_blender_gltf.py) beside Blender's OBJ of the
// same scene; and airclay's own files read by a second reader, assimp.
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fstream>
#include <map>

#include "core/error.hpp"
#include "core/gltf_io.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "scene/scene_file.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

namespace fs = std::filesystem;
const fs::path kSamples = "/usr/share/assimp/models/glTF2";

double diagonal(const Mesh& m) {
  const Bounds b = mesh_stats(m).bbox;
  return (b.max - b.min).norm();
}

std::map<std::size_t, std::size_t> degrees(const Mesh& m) { return mesh_stats(m).face_degrees; }

std::vector<Vec3> points_of(const Mesh& m) {
  std::vector<Vec3> p;
  for (auto v : m.vertices()) p.push_back(m.point(v));
  return p;
}

// How far the farthest point of either set is from the other set.
double set_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  auto nearest = [](const std::vector<Vec3>& set, const Vec3& p) {
    double best = 1e300;
    for (const Vec3& q : set) best = std::min(best, (q - p).norm());
    return best;
  };
  double worst = 0;
  for (const Vec3& p : a) worst = std::max(worst, nearest(b, p));
  for (const Vec3& p : b) worst = std::max(worst, nearest(a, p));
  return worst;
}

// What assimp reads: every triangle of every mesh at every node, in the file's world frame (metres).
struct AssimpReading {
  std::size_t vertices = 0, triangles = 0;
  double area = 0;  // m^2
  glm::dvec3 min{1e300}, max{-1e300};
  std::map<std::string, std::vector<Vec3>> points_mm;  // each node's vertices in the world, millimetres
};
AssimpReading read_with_assimp(const fs::path& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate);
  if (!scene) throw std::runtime_error(path.string() + ": assimp: " + importer.GetErrorString());
  AssimpReading r;
  std::function<void(const aiNode*, aiMatrix4x4)> visit = [&](const aiNode* node, aiMatrix4x4 parent) {
    const aiMatrix4x4 world = parent * node->mTransformation;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
      r.vertices += mesh->mNumVertices;
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D q = world * mesh->mVertices[v];
        r.points_mm[node->mName.C_Str()].push_back(Vec3(q.x, q.y, q.z) * 1000.0);
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;
        glm::dvec3 p[3];
        for (int c = 0; c < 3; ++c) {
          const aiVector3D q = world * mesh->mVertices[face.mIndices[c]];
          p[c] = {q.x, q.y, q.z};
          r.min = glm::min(r.min, p[c]);
          r.max = glm::max(r.max, p[c]);
        }
        r.area += 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
        ++r.triangles;
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], world);
  };
  visit(scene->mRootNode, aiMatrix4x4());
  return r;
}

TEST(Gltf, PolygonMeshesComeBackWithTheirFaces) {
  const auto dir = test::output_dir("gltf_polygons");
  for (const char* name : {"cube_quad.off", "cross_quad.off", "cube_poly.off", "P.off", "corner_poly.off", "mpi.off",
                           "elephant.off"}) {
    const Mesh mesh = read_mesh(test::cgal(name));
    const MeshStats before = mesh_stats(mesh);
    for (const char* ext : {".glb", ".gltf"}) {
      const fs::path file = dir / (fs::path(name).stem().string() + ext);
      write_mesh(mesh, file);
      const Mesh back = read_mesh(file);
      SCOPED_TRACE(file.string());
      // The same vertices, in the same order, to float32's rounding of their metres.
      ASSERT_EQ(back.n_vertices(), mesh.n_vertices());
      double worst = 0;
      for (auto v : mesh.vertices()) worst = std::max(worst, (back.point(v) - mesh.point(v)).norm());
      EXPECT_LT(worst, 1e-6 * diagonal(mesh));
      const MeshStats after = mesh_stats(back);
      EXPECT_EQ(after.closed, before.closed);
      EXPECT_NEAR(after.volume, before.volume, 1e-5 * std::abs(before.volume));
      EXPECT_NEAR(after.area, before.area, 1e-5 * before.area);
      // The polygons come back: convex ones as the rule's fan, concave ones (P's, corner_poly's, most
      // of mpi's letters, flat but for their files' decimals) as the fan from a corner that sees the
      // whole face. A face no corner of which sees it all has no fan: 11 of mpi's 39 polygons come
      // back as their triangles.
      if (std::string(name) != "mpi.off") {
        EXPECT_EQ(after.face_degrees, before.face_degrees);
      } else {
        std::size_t polygons = 0;
        for (auto [degree, count] : after.face_degrees) polygons += degree > 3 ? count : 0;
        EXPECT_EQ(polygons, 28u);
      }
    }
  }
}

TEST(Gltf, AssimpReadsWhatAirclayWrites) {
  const auto dir = test::output_dir("gltf_assimp");
  for (const char* name : {"cross_quad.off", "mpi.off", "elephant.off"}) {
    const Mesh mesh = read_mesh(test::cgal(name));
    std::size_t triangles = 0;
    for (auto f : mesh.faces()) triangles += mesh.valence(f) - 2;
    for (const char* ext : {".glb", ".gltf"}) {
      const fs::path file = dir / (fs::path(name).stem().string() + ext);
      write_mesh(mesh, file);
      SCOPED_TRACE(file.string());
      const AssimpReading r = read_with_assimp(file);
      EXPECT_EQ(r.vertices, mesh.n_vertices());
      EXPECT_EQ(r.triangles, triangles);
      const MeshStats s = mesh_stats(mesh);
      EXPECT_NEAR(r.area * 1e6, s.area, 1e-5 * s.area);
      EXPECT_NEAR(r.min.x * 1000, s.bbox.min[0], 1e-5 * diagonal(mesh));
      EXPECT_NEAR(r.max.z * 1000, s.bbox.max[2], 1e-5 * diagonal(mesh));
    }
  }
}

TEST(Gltf, KhronosSampleModelsReadAsAssimpReadsThem) {
  ASSERT_TRUE(fs::exists(kSamples)) << "the samples come with Debian's assimp-testmodels (scripts/install-deps.sh)";
  const char* samples[] = {"BoxTextured-glTF-Binary/BoxTextured.glb", "BoxTextured-glTF-Embedded/BoxTextured.gltf",
                           "BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf",
                           "BoxBadNormals-glTF-Binary/BoxBadNormals.glb", "BoxTexcoords-glTF/boxTexcoords.gltf",
                           "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "ClearCoat-glTF/ClearCoatTest.gltf",
                           "simple_skin/simple_skin.gltf", "glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf",
                           "textureTransform/TextureTransformTest.gltf", "cameras/Cameras.gltf",
                           // triangle strips and fans, with and without indices
                           "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf",
                           "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf",
                           "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_11.gltf",
                           "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf",
                           "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_15.gltf"};
  const auto dir = test::output_dir("gltf_samples");
  for (const char* sample : samples) {
    const fs::path file = kSamples / sample;
    SCOPED_TRACE(file.string());
    const Mesh mesh = read_mesh(file);
    // Written by airclay and read again: the same vertices and faces.
    const fs::path again = dir / (fs::path(sample).stem().string() + ".glb");
    write_mesh(mesh, again);
    const Mesh back = read_mesh(again);
    EXPECT_EQ(back.n_vertices(), mesh.n_vertices());
    EXPECT_EQ(back.n_faces(), mesh.n_faces());
    EXPECT_NEAR(mesh_stats(back).area, mesh_stats(mesh).area, 1e-5 * mesh_stats(mesh).area);
    const AssimpReading r = read_with_assimp(file);
    const MeshStats s = mesh_stats(mesh);
    // The same surface where both put it: area (faces without any dropped change nothing) and box.
    EXPECT_NEAR(s.area, r.area * 1e6, 1e-5 * s.area);
    const double size = glm::length(r.max - r.min) * 1000;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(s.bbox.min[k], r.min[k] * 1000, 1e-5 * size);
      EXPECT_NEAR(s.bbox.max[k], r.max[k] * 1000, 1e-5 * size);
    }
  }
  // The box's 24 vertices (split at every seam) welded: a closed cube of 1 m side.
  const MeshStats box = mesh_stats(read_mesh(kSamples / "BoxTextured-glTF-Binary/BoxTextured.glb"));
  EXPECT_EQ(box.vertices, 8u);
  EXPECT_EQ(box.faces, 12u);
  EXPECT_TRUE(box.closed);
  EXPECT_NEAR(box.volume, 1e9, 1e-3);
}

TEST(Gltf, BrokenFilesAreOneLineErrors) {
  ASSERT_TRUE(fs::exists(kSamples)) << "the samples come with Debian's assimp-testmodels (scripts/install-deps.sh)";
  const auto dir = test::output_dir("gltf_broken");
  std::ofstream(dir / "empty.glb");
  { std::ofstream(dir / "garbage.glb") << "glTF\x02\0\0\0 not really a binary glTF"; }
  { std::ofstream(dir / "not.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [}"; }
  {  // a real file cut in half
    std::ifstream in(kSamples / "BoxTextured-glTF-Binary/BoxTextured.glb", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir / "truncated.glb", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const std::pair<fs::path, const char*> cases[] = {
      {kSamples / "IndexOutOfRange/IndexOutOfRange.gltf", "past the 24 vertices"},
      {kSamples / "IndexOutOfRange/AllIndicesOutOfRange.gltf", "past the"},
      {kSamples / "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "non-finite"},
      {kSamples / "MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
      {kSamples / "draco/2CylinderEngine.gltf", "compressed"},
      {kSamples / "RecursiveNodes/RecursiveNodes.gltf", "its own ancestor"},
      {kSamples / "TestNoRootNode/SceneWithoutNodes.gltf", "no triangles"},
      {kSamples / "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", "points or lines"},
      {dir / "empty.glb", "empty"},
      {dir / "garbage.glb", ""},
      {dir / "not.gltf", ""},
      {dir / "truncated.glb", ""},
      {dir / "missing.gltf", "no such file"},
  };
  for (const auto& [file, why] : cases) {
    SCOPED_TRACE(file.string());
    try {
      read_mesh(file);
      ADD_FAILURE() << "read without complaint";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_EQ(message.rfind(file.string(), 0), 0u) << message;
      EXPECT_NE(message.find(why), std::string::npos) << message;
    }
  }
}

// The objects of Blender's scene.obj (one mesh, metres): each object's vertices, by the "o" lines.
std::map<std::string, Mesh> blender_obj_objects() {
  std::ifstream in(test::test_data("blender/scene.obj"));
  std::map<std::string, Mesh> objects;
  std::vector<Vec3> points;
  std::vector<std::pair<std::string, std::size_t>> starts;  // object name, first vertex
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("o ", 0) == 0) starts.push_back({line.substr(2, line.find('_') - 2), points.size()});
    if (line.rfind("v ", 0) == 0) {
      double x, y, z;
      std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z);
      points.push_back(Vec3(x, y, z) * 1000.0);
    }
  }
  for (std::size_t k = 0; k < starts.size(); ++k) {
    Mesh& m = objects[starts[k].first];
    const std::size_t end = k + 1 < starts.size() ? starts[k + 1].second : points.size();
    for (std::size_t v = starts[k].second; v < end; ++v) m.add_vertex(points[v]);
  }
  return objects;
}

TEST(Gltf, BlendersExportIsBlendersScene) {
  const std::map<std::string, Mesh> reference = blender_obj_objects();
  ASSERT_EQ(reference.size(), 5u);
  // The cone hangs from a turned, unevenly scaled empty: its world matrix shears, which glTF's nodes
  // cannot hold. Blender's exporter writes the child's matrix as translation, rotation and scale
  // anyway, so its glTF puts the cone elsewhere than its OBJ (by up to 20 mm here); what the glTF
  // says is what assimp reads, and that is the cone's reference.
  const AssimpReading assimp = read_with_assimp(test::test_data("blender/scene.glb"));
  EXPECT_GT(set_distance(points_of(reference.at("Cone")), assimp.points_mm.at("Cone")), 10.0);
  const std::map<std::string, glm::vec3> colours{{"BevelledCube", {0.8f, 0.3f, 0.2f}}, {"Sphere", {0.2f, 0.5f, 0.8f}},
                                                 {"Suzanne", {0.9f, 0.8f, 0.3f}}, {"Cylinder", {0.3f, 0.8f, 0.4f}},
                                                 {"Cone", {0.7f, 0.4f, 0.9f}}};
  for (const char* name : {"scene.glb", "scene.gltf"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(test::test_data(std::string("blender/") + name));
    ASSERT_EQ(scene.objects().size(), 5u);
    for (Entity e : scene.objects()) {
      const std::string object = scene.registry.get<Name>(e)->value;
      SCOPED_TRACE(object);
      ASSERT_TRUE(reference.count(object));
      // The object's vertices where the scene puts them are Blender's, to its OBJ's 6 decimals of a
      // metre; the seams' copies welded (Suzanne's two points where surfaces only touch kept apart).
      const Mesh& local = scene.registry.get<MeshComponent>(e)->asset->mesh;
      Mesh world = local;
      const glm::dmat4 m = model_matrix(scene.registry, e);
      for (auto v : world.vertices()) world.set_point(v, to_vec3(glm::dvec3(m * glm::dvec4(to_glm(local.point(v)), 1.0))));
      if (object == "Cone") {
        EXPECT_LT(set_distance(points_of(world), assimp.points_mm.at("Cone")), 1e-3);
      } else {
        EXPECT_EQ(world.n_vertices(), reference.at(object).n_vertices());
        EXPECT_LT(set_distance(points_of(world), points_of(reference.at(object))), 1e-3);
      }
      const glm::vec3 c = scene.registry.get<Material>(e)->color;
      EXPECT_NEAR(glm::length(c - colours.at(object)), 0.f, 1e-3f);
      if (object != "Suzanne") {
        EXPECT_TRUE(mesh_stats(local).closed);
      }
    }
  }
  // The cone's shear is baked into its mesh, its transform the identity.
  const Scene scene = load_scene(test::test_data("blender/scene.glb"));
  for (Entity e : scene.objects())
    if (scene.registry.get<Name>(e)->value == "Cone") {
      EXPECT_EQ(*scene.registry.get<Transform>(e), Transform{});
    }
}

TEST(Gltf, SceneRoundTripKeepsObjectsTransformsColoursAndPolygons) {
  const Scene scene = load_scene(test::asset("default_scene.json"));
  const auto dir = test::output_dir("gltf_scene");
  for (const char* name : {"scene.glb", "scene.gltf"}) {
    SCOPED_TRACE(name);
    save_scene(scene, dir / name);
    const Scene back = load_scene(dir / name);
    ASSERT_EQ(back.objects().size(), scene.objects().size());
    for (std::size_t k = 0; k < scene.objects().size(); ++k) {
      const Entity a = scene.objects()[k], b = back.objects()[k];
      EXPECT_EQ(back.registry.get<Name>(b)->value, scene.registry.get<Name>(a)->value);
      EXPECT_NEAR(glm::length(back.registry.get<Material>(b)->color - scene.registry.get<Material>(a)->color), 0.f, 1e-6f);
      const Bounds wa = world_bounds(scene.registry, a), wb = world_bounds(back.registry, b);
      EXPECT_LT((wa.min - wb.min).norm() + (wa.max - wb.max).norm(), 1e-4);
      EXPECT_EQ(degrees(back.registry.get<MeshComponent>(b)->asset->mesh), degrees(scene.registry.get<MeshComponent>(a)->asset->mesh));
    }
  }
}

}  // namespace
}  // namespace airclay
