#include "core/bvh.hpp"

#include <algorithm>
#include <cmath>

namespace airclay {
namespace {

constexpr std::uint32_t kLeafSize = 4;

inline Vec3 vmin(const Vec3& a, const Vec3& b) {
  return {std::min(a[0], b[0]), std::min(a[1], b[1]), std::min(a[2], b[2])};
}
inline Vec3 vmax(const Vec3& a, const Vec3& b) {
  return {std::max(a[0], b[0]), std::max(a[1], b[1]), std::max(a[2], b[2])};
}

// Slab test; returns the entry distance or +inf when the ray misses the box within [t0, t1].
inline double ray_box(const Vec3& origin, const Vec3& inv_dir, const Vec3& lo, const Vec3& hi, double t0,
                      double t1) {
  for (int k = 0; k < 3; ++k) {
    double near = (lo[k] - origin[k]) * inv_dir[k];
    double far = (hi[k] - origin[k]) * inv_dir[k];
    if (near > far) std::swap(near, far);
    // NaN from 0 * inf (ray in the slab's plane) must not reject the box.
    if (!(near <= t1) && !std::isnan(near)) return std::numeric_limits<double>::infinity();
    if (near > t0) t0 = near;
    if (far < t1) t1 = far;
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

// Möller–Trumbore; returns t or a negative value on a miss.
inline double ray_triangle(const Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = OpenMesh::cross(ray.direction, e2);
  const double det = OpenMesh::dot(e1, p);
  if (std::abs(det) < 1e-300) return -1;
  const double inv = 1.0 / det;
  const Vec3 s = ray.origin - a;
  const double u = OpenMesh::dot(s, p) * inv;
  if (u < 0 || u > 1) return -1;
  const Vec3 q = OpenMesh::cross(s, e1);
  const double v = OpenMesh::dot(ray.direction, q) * inv;
  if (v < 0 || u + v > 1) return -1;
  return OpenMesh::dot(e2, q) * inv;
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

inline double box_distance_sq(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  double d = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::max({lo[k] - p[k], 0.0, p[k] - hi[k]});
    d += e * e;
  }
  return d;
}

}  // namespace

FaceBvh::FaceBvh(const Mesh& mesh) {
  points_.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) points_.push_back(mesh.point(v));
  triangles_.reserve(mesh.n_faces() * 2);
  for (auto f : mesh.faces()) {
    auto fv = mesh.cfv_iter(f);
    const std::uint32_t first = std::uint32_t(fv->idx());
    ++fv;
    std::uint32_t prev = std::uint32_t(fv->idx());
    for (++fv; fv.is_valid(); ++fv) {
      const std::uint32_t cur = std::uint32_t(fv->idx());
      triangles_.push_back({first, prev, cur, std::uint32_t(f.idx())});
      prev = cur;
    }
  }
  build();
}

void FaceBvh::build() {
  const std::size_t n = triangles_.size();
  if (n == 0) return;
  std::vector<Vec3> centroid(n), lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = triangles_[i];
    const Vec3 &a = points_[t.a], &b = points_[t.b], &c = points_[t.c];
    lo[i] = vmin(vmin(a, b), c);
    hi[i] = vmax(vmax(a, b), c);
    centroid[i] = (lo[i] + hi[i]) * 0.5;
  }
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = std::uint32_t(i);
  nodes_.reserve(2 * n / kLeafSize + 1);

  struct Task {
    std::uint32_t node, begin, end;
  };
  std::vector<Task> stack;
  nodes_.push_back({});
  stack.push_back({0, 0, std::uint32_t(n)});
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    Vec3 bmin = lo[order[task.begin]], bmax = hi[order[task.begin]];
    Vec3 cmin = centroid[order[task.begin]], cmax = cmin;
    for (std::uint32_t i = task.begin; i < task.end; ++i) {
      const std::uint32_t t = order[i];
      bmin = vmin(bmin, lo[t]);
      bmax = vmax(bmax, hi[t]);
      cmin = vmin(cmin, centroid[t]);
      cmax = vmax(cmax, centroid[t]);
    }
    nodes_[task.node].min = bmin;
    nodes_[task.node].max = bmax;
    const std::uint32_t count = task.end - task.begin;
    const Vec3 extent = cmax - cmin;
    const int axis = extent[0] > extent[1] ? (extent[0] > extent[2] ? 0 : 2) : (extent[1] > extent[2] ? 1 : 2);
    if (count <= kLeafSize || extent[axis] <= 0) {
      nodes_[task.node].first = task.begin;
      nodes_[task.node].count = count;
      continue;
    }
    const std::uint32_t mid = task.begin + count / 2;
    std::nth_element(order.begin() + task.begin, order.begin() + mid, order.begin() + task.end,
                     [&](std::uint32_t x, std::uint32_t y) { return centroid[x][axis] < centroid[y][axis]; });
    const std::uint32_t left = std::uint32_t(nodes_.size());
    nodes_.push_back({});
    const std::uint32_t right = std::uint32_t(nodes_.size());
    nodes_.push_back({});
    nodes_[task.node].first = left;  // children are allocated side by side: right == left + 1
    nodes_[task.node].count = 0;
    stack.push_back({right, mid, task.end});
    stack.push_back({left, task.begin, mid});
  }
  std::vector<Triangle> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[i] = triangles_[order[i]];
  triangles_ = std::move(sorted);
}

std::optional<RayHit> FaceBvh::ray_cast(const Ray& ray) const {
  if (nodes_.empty()) return std::nullopt;
  const Vec3 inv{1.0 / ray.direction[0], 1.0 / ray.direction[1], 1.0 / ray.direction[2]};
  double best = ray.t_max;
  std::optional<RayHit> hit;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (ray_box(ray.origin, inv, node.min, node.max, ray.t_min, best) > best) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const auto& t = triangles_[i];
        const double d = ray_triangle(ray, points_[t.a], points_[t.b], points_[t.c]);
        if (d >= ray.t_min && d <= best) {
          best = d;
          hit = RayHit{Mesh::FaceHandle(int(t.face)), d, ray.origin + ray.direction * d};
        }
      }
      continue;
    }
    stack[top++] = node.first + 1;
    stack[top++] = node.first;
  }
  return hit;
}

std::optional<ClosestPoint> FaceBvh::closest_point(const Vec3& p) const {
  if (nodes_.empty()) return std::nullopt;
  double best_sq = std::numeric_limits<double>::infinity();
  ClosestPoint best;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t index = stack[--top];
    const Node& node = nodes_[index];
    if (box_distance_sq(p, node.min, node.max) >= best_sq) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const auto& t = triangles_[i];
        const Vec3 q = closest_on_triangle(p, points_[t.a], points_[t.b], points_[t.c]);
        const double d = (q - p).sqrnorm();
        if (d < best_sq) {
          best_sq = d;
          best = {Mesh::FaceHandle(int(t.face)), q, 0};
        }
      }
      continue;
    }
    // Visit the nearer child first so the bound tightens early.
    std::uint32_t a = node.first, b = node.first + 1;
    if (box_distance_sq(p, nodes_[a].min, nodes_[a].max) > box_distance_sq(p, nodes_[b].min, nodes_[b].max))
      std::swap(a, b);
    stack[top++] = b;
    stack[top++] = a;
  }
  best.distance = std::sqrt(best_sq);
  return best;
}

std::vector<Mesh::FaceHandle> FaceBvh::faces_in_box(const Bounds& box) const {
  std::vector<std::uint32_t> found;
  if (nodes_.empty() || box.empty) return {};
  auto overlaps = [&](const Vec3& lo, const Vec3& hi) {
    for (int k = 0; k < 3; ++k)
      if (lo[k] > box.max[k] || hi[k] < box.min[k]) return false;
    return true;
  };
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t index = stack[--top];
    const Node& node = nodes_[index];
    if (!overlaps(node.min, node.max)) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const auto& t = triangles_[i];
        const Vec3 &a = points_[t.a], &b = points_[t.b], &c = points_[t.c];
        if (overlaps(vmin(vmin(a, b), c), vmax(vmax(a, b), c))) found.push_back(t.face);
      }
      continue;
    }
    stack[top++] = node.first;
    stack[top++] = node.first + 1;
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  std::vector<Mesh::FaceHandle> faces;
  faces.reserve(found.size());
  for (auto f : found) faces.emplace_back(int(f));
  return faces;
}

}  // namespace airclay
