// Draws a scene: each object's faces shaded by a headlight, its true polygon outlines on top, optional
// vertex points, a selection highlight, and the ground grid. Meshes are uploaded once and again only
// when their revision changes.
#pragma once

#include <map>
#include <memory>

#include "render/camera.hpp"
#include "render/cues.hpp"
#include "render/grid.hpp"
#include "render/render_target.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/descriptors.hpp"
#include "render/vk/pipeline.hpp"
#include "scene/scene.hpp"

namespace airclay {

namespace vk {
class Context;
}

struct RenderOptions {
  bool outlines = true;
  bool points = false;
  bool grid = true;
  bool side_grid = false;  // the left wall's grid (orthogonal-view cue mode)
  bool meshes = true;      // false: only grid and cues (tests measure cues alone)
  bool curvature = false;  // faces coloured by Gaussian curvature: red positive, blue negative (saddles)
  glm::vec3 background{0.018f, 0.021f, 0.028f};  // linear; about #24272d on screen
  glm::vec3 outline_color{0.05f, 0.05f, 0.06f};
  float point_size = 4.f;
};

// The cameras one draw renders with: one view, or both eyes at once into multiview attachments.
struct ViewSet {
  CameraView view[2];
  uint32_t count = 1;
};

class SceneRenderer {
 public:
  SceneRenderer(vk::Context& context, const TargetFormat& format);
  ~SceneRenderer();

  // Uploads meshes that are new or changed since the last call; frees those no longer in the scene.
  // Call outside a frame.
  void prepare(const Scene& scene, const RenderOptions& options = {});

  // Starts rendering into the attachments, cleared to the background; then draw(), draw_cues(), end().
  void begin(const FrameAttachments& frame, const RenderOptions& options);
  // Draws the scene in the area (viewport and scissor) with the views; with frame.view_mask 0b11 the
  // set must hold both eyes.
  void draw(const FrameAttachments& frame, const ViewSet& views, VkRect2D area, const Scene& scene,
            const RenderOptions& options);
  // Draws cues (transparent, after the scene) in the area; avatar batches only when perspective.
  void draw_cues(const FrameAttachments& frame, const ViewSet& views, VkRect2D area, const Cues& cues, bool perspective);
  void end(const FrameAttachments& frame);

  std::size_t uploaded_meshes() const { return meshes_.size(); }
  std::size_t upload_count() const { return uploads_; }  // total uploads since creation

 private:
  struct GpuMesh {
    vk::Buffer triangles, edges, points;
    vk::Buffer curvature_colors;  // per triangle vertex, built when the curvature colours are first asked for
    uint64_t curvature_revision = ~0ull;
    std::vector<uint32_t> triangle_vertex_ids;
    uint32_t triangle_vertices = 0, edge_vertices = 0, point_count = 0;
    double mean_edge_length = 0;  // object space, mm: sets how strongly outlines show at a distance
    uint64_t revision = 0;
    std::weak_ptr<MeshAsset> asset;
  };
  void upload(GpuMesh& gpu, const MeshAsset& asset);
  void upload_curvature(GpuMesh& gpu, const MeshAsset& asset);
  void upload_grid(const Bounds& bounds);

  struct Pipelines {
    vk::GraphicsPipeline faces, lines, points, flat;  // flat: unlit transparent triangles (cue disks)
  };
  const Pipelines& pipelines_for(uint32_t view_mask) const { return view_mask ? multiview_ : single_; }
  // Sets viewport and scissor to the area and binds the views; returns the pipelines for the frame.
  const Pipelines& bind_area(const FrameAttachments& frame, const ViewSet& views, VkRect2D area);
  // Writes the views into the next slot of the uniform ring; returns its dynamic offset.
  uint32_t push_views(const ViewSet& views);

  vk::Context& context_;
  TargetFormat format_;
  vk::DescriptorSets view_sets_;
  vk::Buffer view_uniforms_;
  uint32_t view_stride_ = 256;
  uint32_t view_slot_ = 0;
  Pipelines single_, multiview_;
  std::map<const MeshAsset*, GpuMesh> meshes_;
  std::size_t uploads_ = 0;
  vk::Buffer grid_horizontal_, grid_front_, grid_side_;
  uint32_t grid_horizontal_count_ = 0, grid_front_count_ = 0, grid_side_count_ = 0;
  // Per-draw cue geometry: a ring of host-visible buffers, so a frame in flight keeps its own.
  static constexpr uint32_t kCueSlots = 16;
  vk::Buffer cue_buffers_[kCueSlots];
  uint32_t cue_slot_ = 0;
  Bounds grid_bounds_;
};

}  // namespace airclay
