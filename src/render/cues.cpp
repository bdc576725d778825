#include "render/cues.hpp"

#include <cmath>

#include "input/working_volume.hpp"
#include "scene/edit_commands.hpp"

namespace airclay {
namespace {

constexpr int kDiskSegments = 48;
constexpr double kLift = 0.5;  // mm off the plane, so the disk is not in the plane's lines

void push(std::vector<float>& v, const glm::dvec3& p) {
  v.push_back(float(p.x));
  v.push_back(float(p.y));
  v.push_back(float(p.z));
}

// A filled disk as a triangle list, centre c, in the plane spanned by unit vectors u and w.
void disk(std::vector<float>& out, const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& w, double r) {
  for (int i = 0; i < kDiskSegments; ++i) {
    const double a0 = 2 * M_PI * i / kDiskSegments, a1 = 2 * M_PI * (i + 1) / kDiskSegments;
    push(out, c);
    push(out, c + r * (std::cos(a0) * u + std::sin(a0) * w));
    push(out, c + r * (std::cos(a1) * u + std::sin(a1) * w));
  }
}

struct Plane {
  int axis;      // 0: side plane (x), 1: floor (y), 2: front plane (z)
  double value;  // the plane's coordinate, lifted towards the scene
};

glm::dvec3 project(const glm::dvec3& p, const Plane& plane) {
  glm::dvec3 q = p;
  q[plane.axis] = plane.value;
  return q;
}

void plane_axes(const Plane& plane, glm::dvec3& u, glm::dvec3& w) {
  u = glm::dvec3(0.0);
  w = glm::dvec3(0.0);
  u[(plane.axis + 1) % 3] = 1;
  w[(plane.axis + 2) % 3] = 1;
}

// Any unit vector perpendicular to the unit vector n.
glm::dvec3 perpendicular(const glm::dvec3& n) {
  const glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(n, a));
}

void circle(std::vector<float>& lines, const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& w, double r) {
  for (int i = 0; i < kDiskSegments; ++i) {
    const double a0 = 2 * M_PI * i / kDiskSegments, a1 = 2 * M_PI * (i + 1) / kDiskSegments;
    push(lines, c + r * (std::cos(a0) * u + std::sin(a0) * w));
    push(lines, c + r * (std::cos(a1) * u + std::sin(a1) * w));
  }
}

// The selection plane as a translucent square with its outline and a short stroke along its normal;
// the sphere as three great circles.
void tool_cues(Cues& cues, const ToolShape& shape) {
  CueBatch fill, outline;
  fill.kind = CueBatch::Kind::Triangles;
  fill.color = shape.warning ? kWarningColor : shape.active ? kToolActiveColor : kToolColor;
  outline.color = glm::vec4(glm::vec3(fill.color), 1.0f);
  const glm::dvec3 n = glm::length(shape.normal) > 0 ? glm::normalize(shape.normal) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = perpendicular(n), w = glm::cross(n, u);
  const double r = shape.radius;
  if (shape.kind == ToolShape::Kind::Plane) {
    const glm::dvec3 c = shape.center;
    const glm::dvec3 corners[4] = {c + r * (u + w), c + r * (-u + w), c + r * (-u - w), c + r * (u - w)};
    for (int k : {0, 1, 2, 0, 2, 3}) push(fill.vertices, corners[k]);
    for (int k = 0; k < 4; ++k) {
      push(outline.vertices, corners[k]);
      push(outline.vertices, corners[(k + 1) % 4]);
    }
    push(outline.vertices, c);
    push(outline.vertices, c + 0.3 * r * n);
    cues.batches.push_back(std::move(fill));
  } else {
    circle(outline.vertices, shape.center, glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), r);
    circle(outline.vertices, shape.center, glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1), r);
    circle(outline.vertices, shape.center, glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), r);
  }
  cues.batches.push_back(std::move(outline));
}

// Vertices of an object's mesh as points in world space, in one colour.
void vertex_points(Cues& cues, const Scene& scene, Entity e, const VertexSelection& vertices, const glm::vec4& color) {
  if (vertices.empty()) return;
  CueBatch points;
  points.kind = CueBatch::Kind::Points;
  points.color = color;
  const glm::dmat4 model = model_matrix(scene.registry, e);
  const Mesh& mesh = scene.registry.get<MeshComponent>(e)->asset->mesh;
  for (int i : vertices) {
    const auto& p = mesh.point(Mesh::VertexHandle(i));
    push(points.vertices, glm::dvec3(model * glm::dvec4(p[0], p[1], p[2], 1.0)));
  }
  cues.batches.push_back(std::move(points));
}

// The selected vertices of every object, and the deformation regions (under the selection).
void selected_vertex_cues(Cues& cues, const Scene& scene) {
  for (Entity e : scene.objects())
    if (const DeformationRegions* r = deformation_regions(scene.registry, e)) {
      vertex_points(cues, scene, e, r->fixed, kFixedRegionColor);
      vertex_points(cues, scene, e, r->handle, kHandleRegionColor);
    }
  for (Entity e : scene.objects())
    if (const VertexSelection* s = selected_vertices(scene.registry, e)) vertex_points(cues, scene, e, *s, kSelectedVertexColor);
}

}  // namespace

bool wants_cues(const Scene& scene, const HandFrame* hands, const std::vector<CueLink>& links,
                const std::vector<ToolShape>& shapes) {
  if (hands || !links.empty() || !shapes.empty()) return true;
  for (Entity e : scene.objects())
    if (selected_vertices(scene.registry, e) || deformation_regions(scene.registry, e)) return true;
  return false;
}

glm::vec4 disk_color(const Registry& registry, Entity e, size_t i) {
  if (const auto* m = registry.get<Material>(e)) return {m->color, 0.35f};
  static const glm::vec4 palette[] = {{0.95f, 0.2f, 0.2f, 0.35f}, {0.2f, 0.85f, 0.3f, 0.35f}, {0.25f, 0.45f, 1.0f, 0.35f},
                                      {0.95f, 0.55f, 0.1f, 0.35f}, {0.7f, 0.3f, 0.95f, 0.35f}, {0.1f, 0.8f, 0.85f, 0.35f}};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

CaptureSphere capture_sphere(const Registry& registry, Entity e) {
  CaptureSphere s;
  s.entity = e;
  const auto* local = registry.get<LocalBounds>(e);
  const auto* t = registry.get<Transform>(e);
  if (!local || local->box.empty) return s;
  s.center = world_center(registry, e);
  const glm::dvec3 scale = t ? glm::abs(t->scale) : glm::dvec3(1.0);
  s.radius = 0.5 * glm::length(to_glm(local->box.size())) * std::max({scale.x, scale.y, scale.z});
  return s;
}

Cues build_cues(const Scene& scene, const HandFrame* hands, double yaw, const GridLines& grid, bool side_plane,
                const std::vector<CueLink>& links, const std::vector<ToolShape>& shapes) {
  Cues cues;
  selected_vertex_cues(cues, scene);
  for (const ToolShape& shape : shapes) tool_cues(cues, shape);
  std::vector<Plane> planes = {{1, grid.floor_y + kLift}, {2, grid.back_z + kLift}};
  if (side_plane) planes.push_back({0, grid.side_x + kLift});

  std::vector<const Hand*> tracked;
  if (hands)
    for (const Hand& h : hands->hands) {
      tracked.push_back(&h);
      for (const Finger& f : h.fingers) cues.tips.push_back(device_to_scene(f.tip, yaw));
    }

  size_t index = 0;
  for (Entity e : scene.objects()) {
    CaptureSphere s = capture_sphere(scene.registry, e);
    for (const glm::dvec3& tip : cues.tips) s.touched |= glm::length(tip - s.center) <= s.radius;
    for (const CueLink& link : links) s.touched |= link.entity == e;
    CueBatch batch;
    batch.kind = CueBatch::Kind::Triangles;
    batch.color = s.touched ? kTouchedDiskColor : disk_color(scene.registry, e, index);
    const double r = s.touched ? s.radius * kTouchedDiskScale : s.radius;
    for (const Plane& plane : planes) {
      glm::dvec3 u, w;
      plane_axes(plane, u, w);
      disk(batch.vertices, project(s.center, plane), u, w, r);
    }
    cues.batches.push_back(std::move(batch));
    cues.spheres.push_back(s);
    ++index;
  }

  if (!cues.tips.empty()) {
    CueBatch lines, marks;
    lines.color = marks.color = kTipColor;
    marks.kind = CueBatch::Kind::Triangles;
    for (const glm::dvec3& tip : cues.tips)
      for (const Plane& plane : planes) {
        const glm::dvec3 q = project(tip, plane);
        push(lines.vertices, q);
        push(lines.vertices, tip);
        glm::dvec3 u, w;
        plane_axes(plane, u, w);
        disk(marks.vertices, q, u, w, 3.0);
      }
    cues.batches.push_back(std::move(lines));
    cues.batches.push_back(std::move(marks));
  }

  if (!links.empty()) {
    CueBatch batch;
    batch.color = kLinkColor;
    for (const CueLink& link : links) {
      if (!scene.registry.alive(link.entity)) continue;
      push(batch.vertices, link.palm);
      push(batch.vertices, capture_sphere(scene.registry, link.entity).center);
    }
    cues.batches.push_back(std::move(batch));
  }

  for (const Hand* h : tracked) {
    // The avatar: a hexagonal palm across the palm normal, and a segment from the palm to each tip.
    CueBatch palm, fingers;
    palm.kind = CueBatch::Kind::Triangles;
    palm.avatar = fingers.avatar = true;
    palm.color = {0.95f, 0.78f, 0.62f, 0.75f};
    fingers.color = {0.95f, 0.78f, 0.62f, 1.0f};
    const glm::dvec3 c = device_to_scene(h->palm_position, yaw);
    glm::dvec3 n = device_direction_to_scene(h->palm_normal, yaw);
    glm::dvec3 d = device_direction_to_scene(h->direction, yaw);
    n = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, -1, 0);
    d = glm::normalize(d - glm::dot(d, n) * n);
    if (!std::isfinite(d.x)) d = glm::dvec3(0, 0, -1);
    const glm::dvec3 side = glm::cross(n, d);
    for (int i = 0; i < 6; ++i) {
      const double a0 = M_PI * i / 3, a1 = M_PI * (i + 1) / 3;
      push(palm.vertices, c);
      push(palm.vertices, c + 35.0 * (std::cos(a0) * d + std::sin(a0) * side));
      push(palm.vertices, c + 35.0 * (std::cos(a1) * d + std::sin(a1) * side));
    }
    for (const Finger& f : h->fingers) {
      push(fingers.vertices, c);
      push(fingers.vertices, device_to_scene(f.tip, yaw));
    }
    cues.batches.push_back(std::move(palm));
    cues.batches.push_back(std::move(fingers));
  }
  return cues;
}

}  // namespace airclay
