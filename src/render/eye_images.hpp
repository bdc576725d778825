// The images both eyes render into: 2-layer arrays (layer 0 left, 1 right) of multisampled colour and
// depth, resolved into a sampled 2-layer image that the composite pass reads.
#pragma once

#include "render/render_target.hpp"
#include "render/vk/image.hpp"

namespace airclay {

namespace vk {
class Context;
}

class EyeImages {
 public:
  EyeImages() = default;
  EyeImages(const vk::Context& context, const TargetFormat& format, VkExtent2D extent);
  VkExtent2D extent() const { return resolved_.extent(); }
  explicit operator bool() const { return bool(resolved_); }

  // Layouts for rendering (all layers).
  void begin(VkCommandBuffer cmd) const;
  // Layouts for the composite pass to sample the resolved image.
  void end(VkCommandBuffer cmd) const;
  // Attachments for both eyes at once (multiview, view mask 0b11) or one eye's layer.
  FrameAttachments both(VkCommandBuffer cmd) const;
  FrameAttachments eye(VkCommandBuffer cmd, uint32_t layer) const;
  VkImageView resolved_view() const { return resolved_.view(); }

 private:
  TargetFormat format_;
  vk::Image msaa_, depth_, resolved_;
};

}  // namespace airclay
