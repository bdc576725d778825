// A drag of a handle, frame by frame, as the deformation tool runs it. Small meshes: each frame a few
// warm-started alternations of the full solve (Deformer::update). Large ones (a ProxyDeformer given):
// each frame the proxy's update while the handle moves, so a frame costs the proxy's size, not the
// mesh's; once the handle holds still and the proxy has settled, the full solve goes on from the
// proxy's shape on a background thread, one alternation a job, and each finished step is shown,
// until it converges. A move of the handle drops the full solve's work and returns to the proxy.
#pragma once

#include <future>
#include <memory>
#include <vector>

#include "modelling/deformation.hpp"
#include "modelling/deformation_proxy.hpp"

namespace airclay {

// Proxy alternations a frame, at most (fewer once one moves no vertex more than its tolerance): the
// proxy is small enough for several (with two the shape lagged a drag of CGAL's armadillo by 3 % of
// the size), more once the handle holds still, so that the proxy settles before the full solve starts.
inline constexpr int kProxyAlternations = 4, kProxySettleAlternations = 6;
// A hand never holds exactly still: a handle that moves the mesh's bounding box by less than this
// share of its size is holding still (the frames go on converging toward where it was).
inline constexpr double kStillShare = 1e-3;
// Frames the handle holds still, the proxy not yet settled, before the full solve starts anyway.
inline constexpr int kProxySettleFrames = 15;

class LiveDrag {
 public:
  // proxy may be null (the full mesh dragged directly); full may be null until its factorisation is
  // ready (set_full), but not both. Several handles: group[k] is the motion of the handle's k-th vertex
  // (in sorted order; empty: one motion for all).
  LiveDrag(std::shared_ptr<const ProxyDeformer> proxy, std::shared_ptr<const Deformer> full, std::vector<int> group = {});
  ~LiveDrag();
  LiveDrag(const LiveDrag&) = delete;
  LiveDrag& operator=(const LiveDrag&) = delete;

  void set_full(std::shared_ptr<const Deformer> full) { full_ = std::move(full); }
  bool has_full() const { return full_ != nullptr; }

  // The shape to show this frame with the handle at `transform` (the fixed part at rest); with
  // several handles, one transform per group.
  const std::vector<Vec3>& frame(const glm::dmat4& transform) { return frame(std::vector<glm::dmat4>{transform}); }
  const std::vector<Vec3>& frame(const std::vector<glm::dmat4>& transforms);
  // The full solve from where the drag is, to its tolerance or at most `alternations` (waits for a
  // job under way). Needs the full deformer.
  std::vector<Vec3> converge(const glm::dmat4& transform, int alternations, DeformationReport* report = nullptr) {
    return converge(std::vector<glm::dmat4>{transform}, alternations, report);
  }
  std::vector<Vec3> converge(const std::vector<glm::dmat4>& transforms, int alternations, DeformationReport* report = nullptr);
  // Whether the last frame showed a step of the full solve (not the proxy's shape).
  bool showing_full() const { return full_current_; }

 private:
  struct Step {
    DeformationDrag drag;
    std::vector<Vec3> positions;
    DeformationReport report;
  };
  void collect(bool wait);  // a finished job's step, kept if its handle is still where it was taken
  bool moves(const std::vector<glm::dmat4>& transforms) const;  // from transforms_, more than kStillShare

  std::shared_ptr<const ProxyDeformer> proxy_;
  std::shared_ptr<const Deformer> full_;
  std::vector<int> group_;
  DeformationDrag proxy_drag_, full_drag_;
  std::vector<glm::dmat4> transforms_;  // where the frames converge toward; empty before the first
  std::vector<glm::dvec3> corners_;  // of the rest mesh's bounding box
  double size_ = 1;
  std::vector<Vec3> shown_;
  bool full_current_ = false;  // full_drag_ and shown_ are the full solve's, for transforms_
  bool full_settled_ = false, proxy_settled_ = false;
  int still_frames_ = 0;
  std::future<Step> job_;
  std::vector<glm::dmat4> job_transforms_;
};

}  // namespace airclay
