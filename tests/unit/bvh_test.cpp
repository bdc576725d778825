// The face BVH answers exactly what a brute-force search over all faces answers.
#include <gtest/gtest.h>

#include <random>

#include "core/bvh.hpp"
#include "core/mesh_io.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

// Brute force: every fan triangle of every face.
template <class Fn>
void for_each_triangle(const Mesh& mesh, Fn&& fn) {
  for (auto f : mesh.faces()) {
    std::vector<Vec3> p;
    for (auto v : mesh.fv_range(f)) p.push_back(mesh.point(v));
    for (size_t i = 1; i + 1 < p.size(); ++i) fn(f, p[0], p[i], p[i + 1]);
  }
}

// Brute force: the nearest fan triangle along the ray (infinite where none is hit).
double nearest_hit(const Mesh& mesh, const Ray& ray) {
  double best = std::numeric_limits<double>::infinity();
  for_each_triangle(mesh, [&](Mesh::FaceHandle, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 e1 = b - a, e2 = c - a, p = OpenMesh::cross(ray.direction, e2);
    const double det = OpenMesh::dot(e1, p);
    if (std::abs(det) < 1e-300) return;
    const Vec3 s = ray.origin - a;
    const double uu = OpenMesh::dot(s, p) / det;
    const Vec3 q = OpenMesh::cross(s, e1);
    const double vv = OpenMesh::dot(ray.direction, q) / det;
    const double t = OpenMesh::dot(e2, q) / det;
    if (uu >= 0 && vv >= 0 && uu + vv <= 1 && t >= 0) best = std::min(best, t);
  });
  return best;
}

class BvhOnBunny : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { mesh_ = new Mesh(read_mesh(test::cgal("bunny00.off"))); }
  static void TearDownTestSuite() { delete mesh_; }
  static Mesh* mesh_;
};
Mesh* BvhOnBunny::mesh_ = nullptr;

TEST_F(BvhOnBunny, RayCastMatchesBruteForce) {
  const FaceBvh bvh(*mesh_);
  const Bounds box = mesh_bounds(*mesh_);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    Ray ray;
    const Vec3 target(box.min[0] + u(rng) * box.size()[0], box.min[1] + u(rng) * box.size()[1],
                      box.min[2] + u(rng) * box.size()[2]);
    ray.origin = box.center() + Vec3(u(rng) - 0.5, u(rng) - 0.5, 1.0) * box.size().norm() * 2;
    ray.direction = target - ray.origin;
    const double best = nearest_hit(*mesh_, ray);
    const auto hit = bvh.ray_cast(ray);
    ASSERT_EQ(hit.has_value(), std::isfinite(best)) << "ray " << i;
    if (hit) {
      ++hits;
      EXPECT_NEAR(hit->t, best, 1e-12);
    }
  }
  EXPECT_GT(hits, 50) << "the rays aim at the bunny's box: many must hit";
}

TEST_F(BvhOnBunny, ClosestPointMatchesBruteForceDistance) {
  const FaceBvh bvh(*mesh_);
  const Bounds box = mesh_bounds(*mesh_);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.25, 1.25);
  for (int i = 0; i < 30; ++i) {
    const Vec3 p(box.min[0] + u(rng) * box.size()[0], box.min[1] + u(rng) * box.size()[1],
                 box.min[2] + u(rng) * box.size()[2]);
    double best = std::numeric_limits<double>::infinity();
    // Brute force over vertices gives an upper bound; the BVH must not be farther, and its point must lie
    // on the face it names.
    for (auto v : mesh_->vertices()) best = std::min(best, (mesh_->point(v) - p).norm());
    const auto cp = bvh.closest_point(p);
    ASSERT_TRUE(cp.has_value());
    EXPECT_LE(cp->distance, best + 1e-12);
    EXPECT_NEAR((cp->point - p).norm(), cp->distance, 1e-12);
    std::vector<Vec3> corners;
    for (auto v : mesh_->fv_range(cp->face)) corners.push_back(mesh_->point(v));
    const Vec3 n = OpenMesh::cross(corners[1] - corners[0], corners[2] - corners[0]).normalized();
    EXPECT_NEAR(OpenMesh::dot(cp->point - corners[0], n), 0.0, 1e-9);
  }
}

TEST_F(BvhOnBunny, BoxQueryMatchesBruteForce) {
  const FaceBvh bvh(*mesh_);
  const Bounds box = mesh_bounds(*mesh_);
  Bounds query;
  query.extend(box.min + box.size() * 0.3);
  query.extend(box.min + box.size() * 0.55);
  std::vector<Mesh::FaceHandle> expected;
  for (auto f : mesh_->faces()) {
    Bounds fb;
    for (auto v : mesh_->fv_range(f)) fb.extend(mesh_->point(v));
    bool overlap = true;
    for (int k = 0; k < 3; ++k) overlap &= fb.min[k] <= query.max[k] && fb.max[k] >= query.min[k];
    if (overlap) expected.push_back(f);
  }
  EXPECT_EQ(bvh.faces_in_box(query), expected);
  EXPECT_GT(expected.size(), 100u);
}

TEST(Bvh, PolygonFacesAreNamedByTheirOriginalFace) {
  const Mesh mesh = read_mesh(test::cgal("cube_poly.off"));
  const FaceBvh bvh(mesh);
  EXPECT_EQ(bvh.triangle_count(), 2u + 5u * 2u);
  // Straight down onto the top (y = 1) face; cube_poly's quad "4 6 5 1 2" spans y = 1.
  Ray ray;
  ray.origin = Vec3(0.2, 5, 0.3);
  ray.direction = Vec3(0, -1, 0);
  const auto hit = bvh.ray_cast(ray);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 4.0, 1e-12);
  EXPECT_EQ(mesh.valence(hit->face), 4u);
  for (auto v : mesh.fv_range(hit->face)) EXPECT_DOUBLE_EQ(mesh.point(v)[1], 1.0);
}

TEST(Bvh, EmptyMeshAnswersNothing) {
  const FaceBvh bvh(Mesh{});
  EXPECT_FALSE(bvh.ray_cast(Ray{}).has_value());
  EXPECT_FALSE(bvh.closest_point(Vec3(0, 0, 0)).has_value());
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// Far from the origin (a survey model in metres: x, y near 7e6) float centroids of neighbouring
// faces coincide or sit one float apart; the build must still end (it once split a node into itself).
TEST(FaceBvh, BuildsForMeshesFarFromTheOrigin) {
  Mesh m;
  std::vector<Mesh::VertexHandle> v;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) v.push_back(m.add_vertex(Vec3(689295.2 + 0.01 * i, 7361610.0 + 0.01 * j, 1e-10 * i)));
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) m.add_face(v[i * 41 + j], v[(i + 1) * 41 + j], v[(i + 1) * 41 + j + 1], v[i * 41 + j + 1]);
  const FaceBvh bvh(m);
  EXPECT_EQ(bvh.triangle_count(), 2u * 40 * 40);
  Bounds all;
  for (auto u : m.vertices()) all.extend(m.point(u));
  EXPECT_EQ(bvh.faces_in_box(all).size(), m.n_faces());
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// Over 2^17 triangles the top of the tree is split here and its subtrees built on all cores, then
// renumbered into one array: the queries must still answer what a search over every face answers.
TEST(FaceBvh, ALargeMeshBuiltOnAllCoresAnswersAsBruteForce) {
  Mesh m;
  const int rows = 240, cols = 300;  // a bumpy torus of quads: 144 000 triangles
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);
  std::vector<Mesh::VertexHandle> v;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double a = 2 * M_PI * i / rows, b = 2 * M_PI * j / cols, r = 0.3 + 0.02 * std::sin(7 * a) + jitter(rng);
      v.push_back(m.add_vertex(Vec3((1 + r * std::cos(b)) * std::cos(a), (1 + r * std::cos(b)) * std::sin(a), r * std::sin(b))));
    }
  auto at = [&](int i, int j) { return v[std::size_t((i % rows) * cols + j % cols)]; };
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  const FaceBvh bvh(m);
  ASSERT_GT(bvh.triangle_count(), std::size_t(1) << 17);

  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int q = 0; q < 6; ++q) {
    Bounds query;
    query.extend(Vec3(u(rng), u(rng), u(rng) * 0.2));
    query.extend(query.min + Vec3(0.3, 0.3, 0.3));
    std::vector<Mesh::FaceHandle> expected;
    for (auto f : m.faces()) {
      Bounds fb;
      for (auto w : m.fv_range(f)) fb.extend(m.point(w));
      bool overlap = true;
      for (int k = 0; k < 3; ++k) overlap &= fb.min[k] <= query.max[k] && fb.max[k] >= query.min[k];
      if (overlap) expected.push_back(f);
    }
    EXPECT_EQ(bvh.faces_in_box(query), expected) << "box " << q;
  }
  int hits = 0;
  for (int i = 0; i < 40; ++i) {
    Ray ray;
    ray.origin = Vec3(u(rng), u(rng), 3.0);
    ray.direction = Vec3(u(rng), u(rng), -1.5) * 0.5 + Vec3(0, 0, -1) - Vec3(ray.origin[0], ray.origin[1], 0) * 0.3;
    const double best = nearest_hit(m, ray);
    const auto hit = bvh.ray_cast(ray);
    ASSERT_EQ(hit.has_value(), std::isfinite(best)) << "ray " << i;
    if (hit) {
      ++hits;
      EXPECT_NEAR(hit->t, best, 1e-12) << "ray " << i;
    }
  }
  EXPECT_GT(hits, 10);
}

}  // namespace
}  // namespace airclay
