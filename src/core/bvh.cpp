#include "core/bvh.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/parallel.hpp"
#include "core/polygon.hpp"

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
inline double ray_box(const Vec3& origin, const Vec3& inv_dir, const float* lo, const float* hi, double t0,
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

inline double box_distance_sq(const Vec3& p, const float* lo, const float* hi) {
  double d = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::max({double(lo[k]) - p[k], 0.0, p[k] - double(hi[k])});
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
  // Splitting works on compact float centroids that move with their triangle index (sequential
  // memory, no double bounds per level); exact double bounds are computed bottom-up at the end.
  struct Item {
    float c[3];
    std::uint32_t triangle;
  };
  std::vector<Item, HugePageAllocator<Item>> items(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = triangles_[i];
    const Vec3 c = (points_[t.a] + points_[t.b] + points_[t.c]) / 3.0;
    items[i] = {{float(c[0]), float(c[1]), float(c[2])}, std::uint32_t(i)};
  }

  // Each task carries the bounds of its centroids, computed by its parent's partition pass, so every
  // level of the build reads the items once.
  struct Task {
    std::uint32_t node, begin, end;
    float lo[3], hi[3];
  };
  auto centroid_bounds = [&](Task& t) {
    for (int k = 0; k < 3; ++k) t.lo[k] = t.hi[k] = items[t.begin].c[k];
    for (std::uint32_t i = t.begin + 1; i < t.end; ++i)
      for (int k = 0; k < 3; ++k) {
        t.lo[k] = std::min(t.lo[k], items[i].c[k]);
        t.hi[k] = std::max(t.hi[k], items[i].c[k]);
      }
  };
  // Makes task's node a leaf (false) or gives it two children in `nodes`, side by side (right is
  // left + 1), and the tasks that fill them.
  auto split = [&](const Task& task, Array<Node>& nodes, Task& left, Task& right) {
    const std::uint32_t count = task.end - task.begin;
    const float ex = task.hi[0] - task.lo[0], ey = task.hi[1] - task.lo[1], ez = task.hi[2] - task.lo[2];
    const int axis = ex > ey ? (ex > ez ? 0 : 2) : (ey > ez ? 1 : 2);
    if (count <= kLeafSize || !(task.hi[axis] > task.lo[axis])) {
      nodes[task.node].first = task.begin;
      nodes[task.node].count = count;
      return false;
    }
    // Spatial median of the centroids (two-pointer partition that also gathers both sides' bounds);
    // an object median where that leaves one side nearly empty.
    const float middle = 0.5f * (task.lo[axis] + task.hi[axis]);
    const std::uint32_t left_node = std::uint32_t(nodes.size());
    left = {left_node, task.begin, 0, {}, {}};
    right = {left_node + 1, 0, task.end, {}, {}};
    for (int k = 0; k < 3; ++k) {
      left.lo[k] = right.lo[k] = std::numeric_limits<float>::max();
      left.hi[k] = right.hi[k] = std::numeric_limits<float>::lowest();
    }
    std::uint32_t i = task.begin, j = task.end;
    while (i < j) {
      if (items[i].c[axis] < middle) {
        for (int k = 0; k < 3; ++k) {
          left.lo[k] = std::min(left.lo[k], items[i].c[k]);
          left.hi[k] = std::max(left.hi[k], items[i].c[k]);
        }
        ++i;
      } else {
        --j;
        std::swap(items[i], items[j]);
        for (int k = 0; k < 3; ++k) {
          right.lo[k] = std::min(right.lo[k], items[j].c[k]);
          right.hi[k] = std::max(right.hi[k], items[j].c[k]);
        }
      }
    }
    std::uint32_t mid = i;
    // (Also when a side is empty: for small counts count / 8 is 0, and centroids one float apart can
    // all fall on one side of their midpoint, which would split a node into itself forever.)
    if (mid == task.begin || mid == task.end || mid - task.begin < count / 8 || task.end - mid < count / 8) {
      mid = task.begin + count / 2;
      std::nth_element(items.begin() + task.begin, items.begin() + mid, items.begin() + task.end,
                       [&](const Item& a, const Item& b) { return a.c[axis] < b.c[axis]; });
      left.end = right.begin = mid;
      centroid_bounds(left);
      centroid_bounds(right);
    }
    left.end = right.begin = mid;
    nodes.push_back({});
    nodes.push_back({});
    nodes[task.node].first = left_node;
    nodes[task.node].count = 0;
    return true;
  };
  auto build_subtree = [&](const Task& root, Array<Node>& nodes) {
    std::vector<Task> stack{root};
    Task left, right;
    while (!stack.empty()) {
      const Task task = stack.back();
      stack.pop_back();
      if (!split(task, nodes, left, right)) continue;
      stack.push_back(right);
      stack.push_back(left);
    }
  };

  nodes_.clear();
  nodes_.reserve(n);
  nodes_.push_back({});
  Task root{0, 0, std::uint32_t(n), {}, {}};
  centroid_bounds(root);
  // The top levels here, breadth first, until there are subtrees enough to share among the cores; each
  // subtree is built into nodes of its own, then appended (its nodes renumbered).
  constexpr std::uint32_t kSharedFrom = 1u << 16;
  const std::size_t wanted = n >= 2 * kSharedFrom ? 4 * std::max(1u, std::thread::hardware_concurrency()) : 1;
  std::vector<Task> subtrees{root};
  for (std::size_t next = 0; next < subtrees.size() && subtrees.size() < wanted;) {
    Task left, right;
    if (subtrees[next].end - subtrees[next].begin < kSharedFrom || !split(subtrees[next], nodes_, left, right)) {
      ++next;
      continue;
    }
    subtrees.erase(subtrees.begin() + std::ptrdiff_t(next));
    subtrees.push_back(left);
    subtrees.push_back(right);
  }
  if (subtrees.size() == 1) {
    build_subtree(root, nodes_);
  } else {
    std::vector<Array<Node>> built(subtrees.size());
    parallel_ranges(subtrees.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t s = begin; s < end; ++s) {
        Task local = subtrees[s];
        local.node = 0;
        built[s].reserve(local.end - local.begin);  // as nodes_ is: growing it costs more than the split
        built[s].push_back({});
        build_subtree(local, built[s]);
      }
    }, 1);
    for (std::size_t s = 0; s < subtrees.size(); ++s) {
      // Local node 0 is the subtree's root, already in nodes_; local node i > 0 goes to base + i - 1.
      const std::uint32_t base = std::uint32_t(nodes_.size());
      auto renumbered = [&](Node node) {
        if (node.count == 0) node.first = base + node.first - 1;
        return node;
      };
      nodes_[subtrees[s].node] = renumbered(built[s][0]);
      for (std::size_t i = 1; i < built[s].size(); ++i) nodes_.push_back(renumbered(built[s][i]));
    }
  }
  Array<Triangle> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[i] = triangles_[items[i].triangle];
  triangles_ = std::move(sorted);
  // Children always come after their parent: one backward pass fills every box.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    if (node.count > 0) {
      Vec3 lo = points_[triangles_[node.first].a], hi = lo;
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        const auto& t = triangles_[k];
        for (std::uint32_t v : {t.a, t.b, t.c}) {
          lo = vmin(lo, points_[v]);
          hi = vmax(hi, points_[v]);
        }
      }
      for (int k = 0; k < 3; ++k) {
        node.min[k] = std::nextafter(float(lo[k]), -std::numeric_limits<float>::infinity());
        node.max[k] = std::nextafter(float(hi[k]), std::numeric_limits<float>::infinity());
      }
    } else {
      const Node &a = nodes_[node.first], &b = nodes_[node.first + 1];
      for (int k = 0; k < 3; ++k) {
        node.min[k] = std::min(a.min[k], b.min[k]);
        node.max[k] = std::max(a.max[k], b.max[k]);
      }
    }
  }
}

std::optional<RayHit> FaceBvh::ray_cast(const Ray& ray) const {
  if (nodes_.empty()) return std::nullopt;
  const Vec3 inv{1.0 / ray.direction[0], 1.0 / ray.direction[1], 1.0 / ray.direction[2]};
  constexpr double kMiss = std::numeric_limits<double>::infinity();
  double best = ray.t_max;
  std::optional<RayHit> hit;
  std::uint32_t stack[128];
  int top = 0;
  if (ray_box(ray.origin, inv, nodes_[0].min, nodes_[0].max, ray.t_min, best) == kMiss) return std::nullopt;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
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
    // Enter the nearer child first; a child the ray misses, or meets beyond the best hit, is skipped.
    std::uint32_t a = node.first, b = node.first + 1;
    double ta = ray_box(ray.origin, inv, nodes_[a].min, nodes_[a].max, ray.t_min, best);
    double tb = ray_box(ray.origin, inv, nodes_[b].min, nodes_[b].max, ray.t_min, best);
    if (tb < ta) {
      std::swap(a, b);
      std::swap(ta, tb);
    }
    if (tb != kMiss) stack[top++] = b;
    if (ta != kMiss) stack[top++] = a;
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
  auto overlaps = [&](const auto& lo, const auto& hi) {
    for (int k = 0; k < 3; ++k)
      if (double(lo[k]) > box.max[k] || double(hi[k]) < box.min[k]) return false;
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
