#include "modelling/live_drag.hpp"

#include "core/math.hpp"

namespace airclay {

LiveDrag::LiveDrag(std::shared_ptr<const ProxyDeformer> proxy, std::shared_ptr<const Deformer> full, std::vector<int> group)
    : proxy_(std::move(proxy)), full_(std::move(full)), group_(std::move(group)) {
  if (!proxy_ && !full_) throw DeformationError("a live drag needs a deformer");
  const std::vector<Vec3>& rest = proxy_ ? proxy_->rest() : full_->rest();
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const Vec3& p : rest) lo = glm::min(lo, to_glm(p)), hi = glm::max(hi, to_glm(p));
  for (int k = 0; k < 8; ++k) corners_.emplace_back(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
  size_ = rest.empty() ? 1.0 : std::max(glm::length(hi - lo), 1e-300);
}

bool LiveDrag::moves(const std::vector<glm::dmat4>& transforms) const {
  if (transforms.size() != transforms_.size()) return true;
  for (std::size_t g = 0; g < transforms.size(); ++g)
    for (const glm::dvec3& c : corners_)
      if (glm::length(glm::dvec3(transforms[g] * glm::dvec4(c, 1.0)) - glm::dvec3(transforms_[g] * glm::dvec4(c, 1.0))) >
          kStillShare * size_)
        return true;
  return false;
}

LiveDrag::~LiveDrag() {
  if (job_.valid()) job_.wait();
}

void LiveDrag::collect(bool wait) {
  if (!job_.valid()) return;
  if (!wait && job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  Step step = job_.get();
  if (job_transforms_ != transforms_) return;  // the handle moved on meanwhile
  full_drag_ = std::move(step.drag);
  shown_ = std::move(step.positions);
  full_current_ = true;
  full_settled_ = step.report.last_change < full_->options().tolerance;
}

const std::vector<Vec3>& LiveDrag::frame(const std::vector<glm::dmat4>& transforms) {
  if (!proxy_) {
    shown_ = full_->update(transforms, group_, full_drag_, kLiveAlternations);
    return shown_;
  }
  const bool moved = moves(transforms);  // the first frame too: no transforms yet
  if (moved) {
    transforms_ = transforms;
    full_current_ = full_settled_ = proxy_settled_ = false;
    still_frames_ = 0;
  } else {
    ++still_frames_;
  }
  collect(false);
  if (!full_current_ && !proxy_settled_) {
    DeformationReport report;
    shown_ = proxy_->update(transforms_, group_, proxy_drag_, moved ? kProxyAlternations : kProxySettleAlternations, &report);
    proxy_settled_ = !moved && report.last_change < proxy_->options().tolerance;
  }
  const bool start_full = !moved && full_ && !job_.valid() && !full_settled_ &&
                          (proxy_settled_ || full_current_ || still_frames_ >= kProxySettleFrames);
  if (start_full) {
    DeformationDrag start = full_current_ ? full_drag_ : drag_from(proxy_->rest(), shown_);
    job_transforms_ = transforms_;
    job_ = std::async(std::launch::async, [full = full_, start = std::move(start), transforms = transforms_, group = group_]() mutable {
      Step step;
      step.positions = full->update(transforms, group, start, 1, &step.report);
      step.drag = std::move(start);
      return step;
    });
  }
  return shown_;
}

std::vector<Vec3> LiveDrag::converge(const std::vector<glm::dmat4>& transforms, int alternations, DeformationReport* report) {
  if (!full_) throw DeformationError("the full system is not ready");
  collect(true);
  const bool here = transforms == transforms_;
  if (proxy_ && !(here && full_current_)) full_drag_ = shown_.empty() ? DeformationDrag{} : drag_from(proxy_->rest(), shown_);
  transforms_ = transforms;
  shown_ = full_->update(transforms, group_, full_drag_, alternations, report);
  full_current_ = true;
  return shown_;
}

}  // namespace airclay
