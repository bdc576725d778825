// Reading and writing real meshes: counts equal the files' headers, polygons survive round trips.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

struct MeshCase {
  std::string file;
  std::size_t vertices = 0, faces = 0;
  bool closed = false;
  std::size_t boundary_loops = 0;
  long genus = 0;
  std::map<std::size_t, std::size_t> degrees;
};

std::vector<MeshCase> load_table() {
  std::ifstream in(test::test_data("cgal_meshes.tsv"));
  std::vector<MeshCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    MeshCase c;
    int closed = 0;
    std::string degrees;
    row >> c.file >> c.vertices >> c.faces >> closed >> c.boundary_loops >> c.genus >> degrees;
    c.closed = closed != 0;
    std::istringstream d(degrees);
    std::string item;
    while (std::getline(d, item, ',')) {
      const auto colon = item.find(':');
      c.degrees[std::stoul(item.substr(0, colon))] = std::stoul(item.substr(colon + 1));
    }
    cases.push_back(c);
  }
  return cases;
}

class CgalMeshes : public ::testing::TestWithParam<MeshCase> {};

TEST_P(CgalMeshes, ReadMatchesHeaderAndModel) {
  const MeshCase& c = GetParam();
  const Mesh mesh = read_mesh(test::cgal(c.file));
  const MeshStats s = mesh_stats(mesh);
  EXPECT_EQ(s.vertices, c.vertices);
  EXPECT_EQ(s.faces, c.faces);
  EXPECT_EQ(s.face_degrees, c.degrees);
  EXPECT_EQ(s.closed, c.closed);
  EXPECT_EQ(s.boundary_loops, c.boundary_loops);
  EXPECT_EQ(s.genus, c.genus);
  EXPECT_TRUE(s.manifold);
  if (c.closed) {
    EXPECT_GT(s.volume, 0.0) << "closed meshes are outward oriented";
  }
  EXPECT_GT(s.area, 0.0);
  EXPECT_FALSE(s.bbox.empty);
}

TEST_P(CgalMeshes, OffRoundTripKeepsFacesAndPoints) {
  const MeshCase& c = GetParam();
  const Mesh mesh = read_mesh(test::cgal(c.file));
  // One folder per file (not per stem: sphere.ply and sphere.stl run in parallel).
  const std::string stem = std::filesystem::path(c.file).stem().string();
  const auto out = test::output_dir("roundtrip_" + c.file) / (stem + ".off");
  write_mesh(mesh, out);
  const Mesh again = read_mesh(out);
  ASSERT_EQ(again.n_vertices(), mesh.n_vertices());
  EXPECT_EQ(mesh_stats(again).face_degrees, c.degrees);
  for (auto v : mesh.vertices()) ASSERT_EQ(again.point(v), mesh.point(v)) << "17 digits round-trip exactly";
}

void PrintTo(const MeshCase& c, std::ostream* os) { *os << c.file; }

INSTANTIATE_TEST_SUITE_P(Table, CgalMeshes, ::testing::ValuesIn(load_table()),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// The n-gons of cube_poly.off and the quads of cube_quad.off survive every polygon format.
class PolygonRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(PolygonRoundTrip, KeepsFaceDegrees) {
  for (const char* name : {"cube_quad.off", "cube_poly.off", "mpi.off"}) {
    const Mesh mesh = read_mesh(test::cgal(name));
    const auto out = test::output_dir("polygon_roundtrip_" + GetParam()) / ("m." + GetParam());
    write_mesh(mesh, out);
    const Mesh again = read_mesh(out);
    EXPECT_EQ(mesh_stats(again).face_degrees, mesh_stats(mesh).face_degrees) << name << " as " << GetParam();
    EXPECT_NEAR(mesh_stats(again).volume, mesh_stats(mesh).volume, 1e-4 * std::abs(mesh_stats(mesh).volume));
  }
}
INSTANTIATE_TEST_SUITE_P(Formats, PolygonRoundTrip, ::testing::Values("off", "obj", "ply"));

TEST(MeshIo, StlWriteTriangulatesBecauseStlHoldsOnlyTriangles) {
  const Mesh mesh = read_mesh(test::cgal("cube_quad.off"));
  const auto out = test::output_dir("stl") / "cube.stl";
  write_mesh(mesh, out);
  const MeshStats s = mesh_stats(read_mesh(out));
  EXPECT_EQ(s.faces, 12u);
  EXPECT_TRUE(s.closed);
  EXPECT_NEAR(s.volume, 8.0, 1e-5);
}

TEST(MeshIo, FailedWriteLeavesNoFileAndKeepsTheOldOne) {
  const auto dir = test::output_dir("atomic");
  const auto target = dir / "keep.off";
  { std::ofstream(target) << "precious"; }
  EXPECT_THROW(write_mesh(read_mesh(test::cgal("cube_quad.off")), dir / "missing-folder" / "x.off"), std::exception);
  std::ifstream in(target);
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "precious");
  std::size_t files = 0;
  for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u) << "no temporary left behind";
}

TEST(MeshIo, CoordinatesKeepDoublePrecision) {
  const auto path = test::output_dir("precision") / "tri.off";
  { std::ofstream(path) << "OFF\n3 1 0\n0.1234567890123 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"; }
  const Mesh mesh = read_mesh(path);
  EXPECT_DOUBLE_EQ(mesh.point(Mesh::VertexHandle(0))[0], 0.1234567890123);
}

}  // namespace
}  // namespace airclay
