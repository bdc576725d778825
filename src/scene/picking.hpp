// Picking: the object a world-space ray hits first. Each mesh gets a face BVH (core/bvh.hpp), built on
// first use and rebuilt when the mesh's revision changes.
#pragma once

#include <map>
#include <memory>
#include <optional>

#include "core/bvh.hpp"
#include "scene/scene.hpp"

namespace airclay {

struct PickHit {
  Entity entity = kNoEntity;
  Mesh::FaceHandle face;
  glm::dvec3 point{0.0};  // world space, mm
  double distance = 0;    // along the ray, mm
};

class Picker {
 public:
  std::optional<PickHit> pick(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& direction);

 private:
  struct Cached {
    std::weak_ptr<MeshAsset> asset;
    std::uint64_t revision = 0;
    std::unique_ptr<FaceBvh> bvh;
  };
  const FaceBvh& bvh_for(const MeshAssetPtr& asset);
  std::map<const MeshAsset*, Cached> cache_;
};

}  // namespace airclay
