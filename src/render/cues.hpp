// The visual cues of the orthogonal-view cue mode (thesis figures 3.19, 3.20), built on the CPU in
// world space: for every fingertip its orthogonal projections on the grid planes and a straight line
// from each projection to the tip; for every object the projection of its capture volume (bounding
// sphere) as a transparent disk on each plane, one colour per object, in another colour and larger
// while a fingertip is inside it; and a simple hand avatar (palm and finger segments).
#pragma once

#include <vector>

#include "input/hand_frame.hpp"
#include "interaction/tool_shape.hpp"
#include "render/grid.hpp"
#include "scene/scene.hpp"

namespace airclay {

struct CueBatch {
  enum class Kind { Lines, Triangles, Points } kind = Kind::Lines;
  glm::vec4 color{1.0f};
  std::vector<float> vertices;  // xyz per vertex, world space
  bool avatar = false;          // drawn in the perspective view only
};

struct CaptureSphere {
  Entity entity = kNoEntity;
  glm::dvec3 center{0.0};
  double radius = 0;
  bool touched = false;  // a fingertip is inside, or a hand holds the object
};

struct Cues {
  std::vector<CueBatch> batches;
  std::vector<CaptureSphere> spheres;
  std::vector<glm::dvec3> tips;  // world space
};

// A hand holding an object: the link line runs from the palm (scene mm) to the object.
struct CueLink {
  Entity entity = kNoEntity;
  glm::dvec3 palm{0.0};
};

inline constexpr glm::vec4 kLinkColor{0.3f, 0.95f, 1.0f, 1.0f};

// The sphere an object is captured in: its local bounding box's centre and half diagonal, transformed.
CaptureSphere capture_sphere(const Registry& registry, Entity e);

// hands: device space (mm), mapped to the scene with the camera's yaw (input/working_volume.hpp).
// side_plane: also project onto the side plane (the cue layout shows it; the single view does not).
// links: objects held by hands; each gets a link line and its disk is shown highlighted.
// shapes: the local tool's plane or sphere (scene space). Selected vertices are always highlighted.
Cues build_cues(const Scene& scene, const HandFrame* hands, double camera_yaw, const GridLines& grid, bool side_plane,
                const std::vector<CueLink>& links = {}, const std::vector<ToolShape>& shapes = {});

// Whether the frame has cues to draw outside the cue layout: hands, links, tool shapes or selected vertices.
bool wants_cues(const Scene& scene, const HandFrame* hands, const std::vector<CueLink>& links,
                const std::vector<ToolShape>& shapes);

inline constexpr glm::vec4 kSelectedVertexColor{1.0f, 0.9f, 0.05f, 1.0f};  // the thesis's yellow dots
// The deformation's regions: fixed red, handle blue (thesis figures 4.3-4.10).
inline constexpr glm::vec4 kFixedRegionColor{0.95f, 0.15f, 0.1f, 1.0f};
inline constexpr glm::vec4 kHandleRegionColor{0.15f, 0.35f, 1.0f, 1.0f};
inline constexpr float kSelectedVertexSize = 5.f;                           // pixels
inline constexpr glm::vec4 kToolColor{1.0f, 0.62f, 0.3f, 0.3f};             // light orange (figure 3.10)
inline constexpr glm::vec4 kToolActiveColor{1.0f, 0.35f, 0.2f, 0.45f};
inline constexpr glm::vec4 kWarningColor{1.0f, 0.05f, 0.05f, 0.55f};  // where something is wrong
inline constexpr glm::vec4 kTipColor{1.0f, 0.85f, 0.1f, 1.0f};
inline constexpr glm::vec4 kTouchedDiskColor{1.0f, 0.95f, 0.35f, 0.6f};
inline constexpr double kTouchedDiskScale = 1.2;
// The disk colour of an object: its own colour, translucent, so a disk is found with its object; the
// i-th colour of a palette for an object without one.
glm::vec4 disk_color(const Registry& registry, Entity e, size_t object_index);

}  // namespace airclay
