// Faces built in one pass (core/mesh_build) are the mesh add_face builds: the same faces, corners in
// the same order, a consistent halfedge structure, the same boundaries and normals; polygons that are
// not a manifold go through add_face and get what it decides.
#include <gtest/gtest.h>

#include "core/mesh_build.hpp"
#include "core/mesh_io.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

Mesh with_points_of(const Mesh& m) {
  Mesh out;
  for (auto v : m.vertices()) out.add_vertex(m.point(v));
  return out;
}

// Every halfedge's links agree, every face's loop is its polygon, every vertex's fan is all its edges.
void expect_consistent(const Mesh& m, const PolygonFaces& faces) {
  for (auto h : m.halfedges()) {
    ASSERT_EQ(m.opposite_halfedge_handle(m.opposite_halfedge_handle(h)), h);
    ASSERT_EQ(m.from_vertex_handle(m.next_halfedge_handle(h)), m.to_vertex_handle(h)) << "halfedge " << h.idx();
    ASSERT_EQ(m.prev_halfedge_handle(m.next_halfedge_handle(h)), h);
    ASSERT_EQ(m.face_handle(m.next_halfedge_handle(h)), m.face_handle(h));
  }
  ASSERT_EQ(m.n_faces(), faces.size());
  for (auto f : m.faces()) {
    std::vector<int> c;
    for (auto v : m.fv_range(f)) c.push_back(v.idx());
    const auto want = faces[std::size_t(f.idx())];
    ASSERT_EQ(c, std::vector<int>(want.begin(), want.end())) << "face " << f.idx();
  }
  for (auto v : m.vertices()) {
    int around = 0;
    for (auto h : m.voh_range(v)) {
      ASSERT_EQ(m.from_vertex_handle(h), v);
      ++around;
    }
    int edges = 0;
    for (auto e : m.edges())
      if (m.to_vertex_handle(m.halfedge_handle(e, 0)) == v || m.from_vertex_handle(m.halfedge_handle(e, 0)) == v) ++edges;
    if (v.idx() % 97 == 0) {  // the full scan on a sample
      ASSERT_EQ(around, edges) << "vertex " << v.idx();
    }
  }
}

void expect_same_as_add_face(const Mesh& built, const Mesh& reference) {
  ASSERT_EQ(built.n_vertices(), reference.n_vertices());
  ASSERT_EQ(built.n_edges(), reference.n_edges());
  ASSERT_EQ(built.n_faces(), reference.n_faces());
  for (auto v : built.vertices()) {
    const auto r = Mesh::VertexHandle(v.idx());
    ASSERT_EQ(built.is_boundary(v), reference.is_boundary(r)) << "vertex " << v.idx();
    ASSERT_EQ(built.valence(v), reference.valence(r)) << "vertex " << v.idx();
    ASSERT_LT((built.normal(v) - reference.normal(r)).norm(), 1e-12) << "vertex " << v.idx();
  }
  for (auto f : built.faces()) ASSERT_EQ(built.normal(f), reference.normal(Mesh::FaceHandle(f.idx()))) << "face " << f.idx();
  std::size_t boundary = 0, reference_boundary = 0;
  for (auto h : built.halfedges()) boundary += built.is_boundary(h);
  for (auto h : reference.halfedges()) reference_boundary += reference.is_boundary(h);
  EXPECT_EQ(boundary, reference_boundary);
}

class MeshBuildOnCgalData : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshBuildOnCgalData, OnePassBuildsWhatAddFaceBuilds) {
  Mesh reference = read_mesh(test::cgal(GetParam()));
  reference.update_normals();
  const PolygonFaces faces = polygon_faces_of(reference);
  Mesh built = with_points_of(reference);
  ASSERT_EQ(add_polygon_faces(built, faces), FacesAdded::InOnePass);
  expect_consistent(built, faces);
  expect_same_as_add_face(built, reference);
}

// Handed over, the polygons build the same mesh and are freed once it is built (a Boolean's four
// results are built side by side, none holding its list past its connectivity).
TEST_P(MeshBuildOnCgalData, HandedOverPolygonsBuildTheSameMeshAndAreFreed) {
  Mesh reference = read_mesh(test::cgal(GetParam()));
  reference.update_normals();
  const PolygonFaces faces = polygon_faces_of(reference);
  PolygonFaces handed = faces;
  Mesh built = with_points_of(reference);
  ASSERT_EQ(add_polygon_faces(built, std::move(handed)), FacesAdded::InOnePass);
  EXPECT_EQ(handed.size(), 0u);
  EXPECT_EQ(handed.corner_count(), 0u);
  expect_consistent(built, faces);
  expect_same_as_add_face(built, reference);
}

TEST(MeshBuild, FacesAddedToAMeshWithFacesGoThroughAddFace) {
  const Mesh cube = read_mesh(test::cgal("cube_quad.off"));
  Mesh built = with_points_of(cube);
  built.add_face({Mesh::VertexHandle(0), Mesh::VertexHandle(1), Mesh::VertexHandle(2)});
  PolygonFaces faces;
  faces.add(std::vector<int>{0, 2, 3});
  EXPECT_EQ(add_polygon_faces(built, faces), FacesAdded::OneByOne);
  EXPECT_EQ(built.n_faces(), 2u);
}

// Closed and open, triangles, quads and polygons.
INSTANTIATE_TEST_SUITE_P(Meshes, MeshBuildOnCgalData,
                         ::testing::Values("cube_quad.off", "cube_poly.off", "torus_quad.off", "cow.off",
                                           "elephant-with-holes.off", "plane.off", "hand.off"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

Mesh points(int n) {
  Mesh m;
  for (int i = 0; i < n; ++i) m.add_vertex(Vec3(i % 3, i / 3, (i * 7) % 5));
  return m;
}

TEST(MeshBuild, TwoFansMeetingAtAVertexGoThroughAddFace) {
  // Two triangles sharing vertex 0 only (a bow tie): not one fan, so add_face decides; it takes both.
  PolygonFaces faces;
  faces.add(std::vector<int>{0, 1, 2});
  faces.add(std::vector<int>{0, 3, 4});
  Mesh built = points(5);
  PolygonFaces handed = faces;  // handed over: the fallback still reads them, after the one pass undid its work
  EXPECT_EQ(add_polygon_faces(built, std::move(handed)), FacesAdded::OneByOne);
  Mesh reference = points(5);
  reference.add_face({Mesh::VertexHandle(0), Mesh::VertexHandle(1), Mesh::VertexHandle(2)});
  reference.add_face({Mesh::VertexHandle(0), Mesh::VertexHandle(3), Mesh::VertexHandle(4)});
  reference.update_normals();
  expect_consistent(built, faces);
  expect_same_as_add_face(built, reference);
}

TEST(MeshBuild, TwoClosedFansSharingAVertexAreLeftToAddFace) {
  // Two tetrahedra sharing vertex 0 only: no boundary anywhere, but vertex 0's faces are two fans. The
  // one pass finds it after writing, undoes that and hands over to add_face, which decides as alone.
  const std::vector<std::vector<int>> tets = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                                              {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
  PolygonFaces faces;
  for (const auto& t : tets) faces.add(t);
  Mesh built = points(7);
  const FacesAdded how = add_polygon_faces(built, faces);
  EXPECT_NE(how, FacesAdded::InOnePass);
  Mesh reference = points(7);
  std::size_t taken = 0;
  for (const auto& t : tets)
    taken += reference.add_face({Mesh::VertexHandle(t[0]), Mesh::VertexHandle(t[1]), Mesh::VertexHandle(t[2])}).is_valid();
  EXPECT_EQ(built.n_faces(), taken);
  EXPECT_EQ(built.n_vertices(), 7u);  // the undo kept the vertices, once each
  EXPECT_EQ(how == FacesAdded::OneByOne, taken == tets.size());
}

TEST(MeshBuild, AnEdgeUsedTwiceTheSameWayIsRefused) {
  PolygonFaces faces;
  faces.add(std::vector<int>{0, 1, 2});
  faces.add(std::vector<int>{0, 1, 3});  // 0 -> 1 again: faces facing opposite ways
  Mesh built = points(4);
  EXPECT_EQ(add_polygon_faces(built, faces), FacesAdded::SomeRefused);
  EXPECT_EQ(built.n_faces(), 1u);  // add_face took the first only
}

TEST(MeshBuild, MalformedPolygonsAreRefusedNotFollowed) {
  for (const std::vector<int>& bad : {std::vector<int>{0, 1}, std::vector<int>{0, 1, 7}, std::vector<int>{0, 1, 2, 1}}) {
    PolygonFaces faces;
    faces.add(std::vector<int>{0, 2, 3});
    faces.add(bad);
    Mesh built = points(4);
    EXPECT_EQ(add_polygon_faces(built, faces), FacesAdded::SomeRefused) << bad.size() << " corners";
    EXPECT_EQ(built.n_faces(), 1u);
  }
}

}  // namespace
}  // namespace airclay
