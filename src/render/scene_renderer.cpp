#include "render/scene_renderer.hpp"

#include <algorithm>

#include "modelling/curvature.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "render/mesh_geometry.hpp"
#include "render/vk/check.hpp"
#include "render/vk/context.hpp"
#include "shaders/line.frag.h"
#include "shaders/line.vert.h"
#include "shaders/line.vert.multiview.h"
#include "shaders/mesh.frag.h"
#include "shaders/mesh.vert.h"
#include "shaders/mesh.vert.multiview.h"

namespace airclay {
namespace {

// Slots of the per-view uniform ring: enough for every pane of two frames in flight.
constexpr uint32_t kViewSlots = 64;

struct GpuViews {
  glm::mat4 view_projection[2];
  glm::vec4 light[2];
  glm::vec4 half_vector[2];
};

struct FacePush {
  glm::mat4 model;
  glm::vec4 normal_col0;  // object-to-world normal matrix; .w: selection highlight
  glm::vec4 normal_col1;
  glm::vec4 normal_col2;
  glm::vec4 color;
};
static_assert(sizeof(FacePush) == 128, "push constants must fit the 128 bytes every device offers");

struct LinePush {
  glm::mat4 model;
  glm::vec4 color;
  glm::vec4 params;
};

template <size_t N>
std::span<const uint32_t> words(const uint32_t (&code)[N]) {
  return {code, N};
}

vk::Buffer make_vertex_buffer(const vk::Context& context, const std::vector<float>& data) {
  if (data.empty()) return {};
  vk::Buffer b(context, {data.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT});
  b.upload(data.data(), data.size() * sizeof(float));
  return b;
}

}  // namespace

SceneRenderer::SceneRenderer(vk::Context& context, const TargetFormat& format)
    : context_(context), format_(format), view_sets_(context, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC}}) {
  const uint32_t align = uint32_t(context.properties().limits.minUniformBufferOffsetAlignment);
  view_stride_ = (uint32_t(sizeof(GpuViews)) + align - 1) / align * align;
  view_uniforms_ = vk::Buffer(context, {VkDeviceSize(view_stride_) * kViewSlots, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT});
  view_sets_.write_buffer(0, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, view_uniforms_.handle(), sizeof(GpuViews));

  auto build = [&](uint32_t view_mask, std::span<const uint32_t> mesh_vs, std::span<const uint32_t> line_vs) {
    Pipelines p;
    vk::GraphicsPipelineCreateInfo faces;
    faces.vertex_spirv = mesh_vs;
    faces.fragment_spirv = words(mesh_frag);
    // Binding 1: a colour per triangle vertex (the curvature map); drawn without it, the positions
    // buffer stands in and the shader ignores what it reads.
    faces.bindings = {{0, 6 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}, {1, 3 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
    faces.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)},
                        {2, 1, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    faces.depth_bias_constant = 1.0f;
    faces.depth_bias_slope = 1.0f;
    faces.push_constant_bytes = sizeof(FacePush);
    faces.set_layouts = {view_sets_.layout()};
    faces.color_format = format.color;
    faces.depth_format = format.depth;
    faces.samples = format.samples;
    faces.view_mask = view_mask;
    p.faces = vk::GraphicsPipeline(context, faces);

    vk::GraphicsPipelineCreateInfo lines;
    lines.vertex_spirv = line_vs;
    lines.fragment_spirv = words(line_frag);
    lines.bindings = {{0, 3 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
    lines.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    lines.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    lines.depth_write = false;
    lines.blend = true;
    lines.push_constant_bytes = sizeof(FacePush);  // one layout shape for all: compatible for set 0
    lines.set_layouts = {view_sets_.layout()};
    lines.color_format = format.color;
    lines.depth_format = format.depth;
    lines.samples = format.samples;
    lines.view_mask = view_mask;
    p.lines = vk::GraphicsPipeline(context, lines);
    lines.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    p.points = vk::GraphicsPipeline(context, lines);
    lines.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    p.flat = vk::GraphicsPipeline(context, lines);
    return p;
  };
  single_ = build(0, words(mesh_vert), words(line_vert));
  if (context.supports_multiview()) multiview_ = build(0b11, words(mesh_vert_multiview), words(line_vert_multiview));
}

uint32_t SceneRenderer::push_views(const ViewSet& views) {
  GpuViews g{};
  const glm::dvec3 light_view = glm::normalize(glm::dvec3(-0.35, 0.45, 1.0));
  const glm::dvec3 half_view = glm::normalize(light_view + glm::dvec3(0, 0, 1));
  for (uint32_t i = 0; i < 2; ++i) {
    const CameraView& v = views.view[std::min(i, views.count - 1)];
    g.view_projection[i] = glm::mat4(v.view_projection());
    const glm::dmat3 to_world = glm::transpose(glm::dmat3(v.view));  // the view's rotation, inverted
    g.light[i] = glm::vec4(glm::vec3(glm::normalize(to_world * light_view)), 0.f);
    g.half_vector[i] = glm::vec4(glm::vec3(glm::normalize(to_world * half_view)), 0.f);
  }
  const uint32_t offset = view_slot_ * view_stride_;
  view_uniforms_.upload(&g, sizeof g, offset);
  view_slot_ = (view_slot_ + 1) % kViewSlots;
  return offset;
}

SceneRenderer::~SceneRenderer() { context_.wait_idle(); }

void SceneRenderer::upload(GpuMesh& gpu, const MeshAsset& asset) {
  const MeshGeometry g = build_mesh_geometry(asset.mesh);
  gpu.triangles = make_vertex_buffer(context_, g.triangles);
  gpu.edges = make_vertex_buffer(context_, g.edges);
  gpu.points = make_vertex_buffer(context_, g.points);
  gpu.triangle_vertices = g.triangle_vertices();
  gpu.edge_vertices = g.edge_vertices();
  gpu.point_count = g.point_count();
  double total = 0;
  for (auto e : asset.mesh.edges()) total += asset.mesh.calc_edge_length(e);
  gpu.mean_edge_length = asset.mesh.n_edges() ? total / double(asset.mesh.n_edges()) : 0;
  gpu.revision = asset.revision;
  gpu.triangle_vertex_ids = g.triangle_vertex_ids;
  gpu.curvature_colors = {};
  gpu.curvature_revision = ~0ull;
  ++uploads_;
}

void SceneRenderer::upload_curvature(GpuMesh& gpu, const MeshAsset& asset) {
  const std::vector<double> k = gaussian_curvature(asset.mesh);
  // The colour scale: the 90th percentile of |K| reaches full colour, so a few sharp corners do not
  // wash out the rest.
  std::vector<double> magnitude;
  for (double x : k) magnitude.push_back(std::abs(x));
  double scale = 0;
  if (!magnitude.empty()) {
    auto at = magnitude.begin() + long(magnitude.size() * 9 / 10);
    std::nth_element(magnitude.begin(), at, magnitude.end());
    scale = *at;
  }
  const glm::vec3 white(0.85f), red(0.85f, 0.08f, 0.06f), blue(0.08f, 0.22f, 0.9f);
  std::vector<float> colors;
  colors.reserve(gpu.triangle_vertex_ids.size() * 3);
  for (uint32_t id : gpu.triangle_vertex_ids) {
    const float t = scale > 0 ? float(std::clamp(k[id] / scale, -1.0, 1.0)) : 0.f;
    const glm::vec3 c = t >= 0 ? glm::mix(white, red, t) : glm::mix(white, blue, -t);
    colors.insert(colors.end(), {c.r, c.g, c.b});
  }
  gpu.curvature_colors = make_vertex_buffer(context_, colors);
  gpu.curvature_revision = asset.revision;
}

void SceneRenderer::prepare(const Scene& scene, const RenderOptions& options) {
  std::set<const MeshAsset*> present;
  bool waited = false;
  auto wait_once = [&] {
    if (!waited) context_.wait_idle();  // buffers being replaced may still be read by a frame in flight
    waited = true;
  };
  for (Entity e : scene.objects()) {
    const auto* m = scene.registry.get<MeshComponent>(e);
    const MeshAsset* key = m->asset.get();
    present.insert(key);
    auto it = meshes_.find(key);
    const bool current = it != meshes_.end() && !it->second.asset.expired() && it->second.revision == m->asset->revision;
    if (!current) {
      if (it != meshes_.end()) wait_once();
      GpuMesh& gpu = meshes_[key];
      gpu.asset = m->asset;
      upload(gpu, *m->asset);
    }
    GpuMesh& gpu = meshes_[key];
    if (options.curvature && gpu.curvature_revision != m->asset->revision && gpu.triangles) upload_curvature(gpu, *m->asset);
  }
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    if (present.count(it->first)) {
      ++it;
      continue;
    }
    wait_once();
    it = meshes_.erase(it);
  }
  const Bounds bounds = scene_bounds(scene);
  const bool same = bounds.empty == grid_bounds_.empty &&
                    (bounds.empty || (bounds.min == grid_bounds_.min && bounds.max == grid_bounds_.max));
  if (!grid_horizontal_ || !same) {
    if (grid_horizontal_) wait_once();
    upload_grid(bounds);
  }
}

void SceneRenderer::upload_grid(const Bounds& bounds) {
  const GridLines g = build_grid(bounds);
  grid_horizontal_ = make_vertex_buffer(context_, g.horizontal);
  grid_front_ = make_vertex_buffer(context_, g.front);
  grid_side_ = make_vertex_buffer(context_, g.side);
  grid_horizontal_count_ = uint32_t(g.horizontal.size() / 3);
  grid_front_count_ = uint32_t(g.front.size() / 3);
  grid_side_count_ = uint32_t(g.side.size() / 3);
  grid_bounds_ = bounds;
}

const SceneRenderer::Pipelines& SceneRenderer::bind_area(const FrameAttachments& frame, const ViewSet& views,
                                                         VkRect2D area) {
  const Pipelines& pipes = pipelines_for(frame.view_mask);
  const VkViewport viewport{float(area.offset.x), float(area.offset.y), float(area.extent.width),
                            float(area.extent.height), 0, 1};
  vkCmdSetViewport(frame.cmd, 0, 1, &viewport);
  vkCmdSetScissor(frame.cmd, 0, 1, &area);
  const uint32_t views_offset = push_views(views);
  const VkDescriptorSet set = view_sets_.set();
  // All pipelines share one layout shape (set 0: views, push constants up to 128 bytes).
  vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.faces.layout(), 0, 1, &set, 1,
                          &views_offset);
  return pipes;
}

void SceneRenderer::begin(const FrameAttachments& frame, const RenderOptions& options) {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = frame.color;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = frame.resolve ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{options.background.r, options.background.g, options.background.b, 1.0f}};
  if (frame.resolve) {
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    color.resolveImageView = frame.resolve;
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = frame.depth;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, frame.extent};
  rendering.layerCount = 1;
  rendering.viewMask = frame.view_mask;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(frame.cmd, &rendering);
}

void SceneRenderer::end(const FrameAttachments& frame) { vkCmdEndRendering(frame.cmd); }

void SceneRenderer::draw_cues(const FrameAttachments& frame, const ViewSet& views, VkRect2D area, const Cues& cues,
                              bool perspective) {
  size_t floats = 0;
  for (const CueBatch& b : cues.batches)
    if (perspective || !b.avatar) floats += b.vertices.size();
  if (floats == 0) return;
  vk::Buffer& buffer = cue_buffers_[cue_slot_];
  cue_slot_ = (cue_slot_ + 1) % kCueSlots;
  if (!buffer || buffer.size() < floats * sizeof(float)) {
    context_.wait_idle();  // an older frame may still read this slot
    buffer = vk::Buffer(context_, {std::max<VkDeviceSize>(floats * sizeof(float) * 2, 1 << 16), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT});
  }
  VkCommandBuffer cmd = frame.cmd;
  const Pipelines& pipes = bind_area(frame, views, area);
  VkBuffer handle = buffer.handle();
  size_t offset = 0;
  for (const CueBatch& b : cues.batches) {
    if (b.vertices.empty() || (b.avatar && !perspective)) continue;
    buffer.upload(b.vertices.data(), b.vertices.size() * sizeof(float), offset * sizeof(float));
    const VkPipeline pipeline = b.kind == CueBatch::Kind::Lines    ? pipes.lines.handle()
                                : b.kind == CueBatch::Kind::Points ? pipes.points.handle()
                                                                   : pipes.flat.handle();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    LinePush push{glm::mat4(1.0f), b.color, glm::vec4(kSelectedVertexSize, 0, 0, 0)};
    vkCmdPushConstants(cmd, pipes.lines.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof push, &push);
    const VkDeviceSize byte_offset = offset * sizeof(float);
    vkCmdBindVertexBuffers(cmd, 0, 1, &handle, &byte_offset);
    vkCmdDraw(cmd, uint32_t(b.vertices.size() / 3), 1, 0, 0);
    offset += b.vertices.size();
  }
}

void SceneRenderer::draw(const FrameAttachments& frame, const ViewSet& views, VkRect2D area, const Scene& scene,
                         const RenderOptions& options) {
  VkCommandBuffer cmd = frame.cmd;
  const Pipelines& pipes = bind_area(frame, views, area);
  const VkDeviceSize zero = 0;
  const CameraView& camera = views.view[0];

  auto draw_lines = [&](const vk::Buffer& buffer, uint32_t count, const glm::dmat4& model, glm::vec4 rgba) {
    if (!buffer || count == 0) return;
    LinePush push{glm::mat4(model), rgba, glm::vec4(options.point_size, 0, 0, 0)};
    vkCmdPushConstants(cmd, pipes.lines.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof push, &push);
    VkBuffer b = buffer.handle();
    vkCmdBindVertexBuffers(cmd, 0, 1, &b, &zero);
    vkCmdDraw(cmd, count, 1, 0, 0);
  };

  if (options.grid) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.lines.handle());
    draw_lines(grid_horizontal_, grid_horizontal_count_, glm::dmat4(1.0), {0.80f, 0.16f, 0.14f, 0.85f});
    draw_lines(grid_front_, grid_front_count_, glm::dmat4(1.0), {0.85f, 0.85f, 0.85f, 0.55f});
    if (options.side_grid) draw_lines(grid_side_, grid_side_count_, glm::dmat4(1.0), {0.55f, 0.75f, 0.95f, 0.45f});
  }
  if (!options.meshes) return;

  struct Item {
    const GpuMesh* gpu;
    glm::dmat4 model;
    glm::vec3 color;
    bool selected;
  };
  std::vector<Item> items;
  for (Entity e : scene.objects()) {
    const auto* m = scene.registry.get<MeshComponent>(e);
    auto it = meshes_.find(m->asset.get());
    if (it == meshes_.end()) continue;  // prepare() was not called for this object yet
    const auto* c = scene.registry.get<Material>(e);
    items.push_back({&it->second, model_matrix(scene.registry, e), c ? c->color : glm::vec3(0.8f),
                     scene.registry.has<Selected>(e)});
  }

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.faces.handle());
  for (const Item& item : items) {
    if (!item.gpu->triangles) continue;
    const glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(item.model)));
    const bool colored = options.curvature && item.gpu->curvature_colors;
    FacePush push{glm::mat4(item.model), glm::vec4(glm::vec3(normal[0]), item.selected ? 1.f : 0.f),
                  glm::vec4(glm::vec3(normal[1]), colored ? 1.f : 0.f), glm::vec4(glm::vec3(normal[2]), 0.f),
                  glm::vec4(item.color, 1.f)};
    vkCmdPushConstants(cmd, pipes.faces.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof push, &push);
    const VkBuffer b[2] = {item.gpu->triangles.handle(),
                           colored ? item.gpu->curvature_colors.handle() : item.gpu->triangles.handle()};
    const VkDeviceSize offsets[2] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, 2, b, offsets);
    vkCmdDraw(cmd, item.gpu->triangle_vertices, 1, 0, 0);
  }
  if (options.outlines) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.lines.handle());
    // Pixels per millimetre at unit distance; for an orthographic view P11 * height / 2 is already
    // pixels per millimetre at any distance.
    const double focal_px = std::abs(camera.projection[1][1]) * 0.5 * area.extent.height;
    const bool orthographic = camera.projection[3][3] == 1.0;
    for (const Item& item : items) {
      // Dense meshes far away would turn into a grey felt of lines: fade outlines whose edges are only
      // a few pixels long on screen (they come back as the user zooms in).
      const glm::dvec3 center = glm::dvec3(item.model[3]);
      const double scale = std::cbrt(std::abs(glm::determinant(glm::dmat3(item.model))));
      const double distance = orthographic ? 1.0 : std::max(glm::length(center - camera.eye), 1e-6);
      const double edge_px = item.gpu->mean_edge_length * scale * focal_px / distance;
      const float alpha = float(std::clamp((edge_px - 2.0) / 10.0, 0.2, 0.9));
      const glm::vec4 rgba = item.selected ? glm::vec4(1.0f, 0.6f, 0.15f, std::max(alpha, 0.6f))
                                           : glm::vec4(options.outline_color, alpha);
      draw_lines(item.gpu->edges, item.gpu->edge_vertices, item.model, rgba);
    }
  }
  if (options.points) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.points.handle());
    for (const Item& item : items)
      draw_lines(item.gpu->points, item.gpu->point_count, item.model, {0.1f, 0.35f, 0.95f, 1.0f});
  }
}

}  // namespace airclay
