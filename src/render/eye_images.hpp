// The images both eyes render into, resolved into single-sample images that the composite pass reads.
// Multiview renders both eyes at once into 2-layer arrays (layer 0 left, 1 right); two-pass renders
// each eye into images of its own. (Two-pass does not use layers of one array: lavapipe 22.3 resolves
// a multisampled layer 1 into layer 0, docs/architecture.md.)
#pragma once

#include "render/frame_images.hpp"
#include "render/render_target.hpp"
#include "render/vk/image.hpp"

namespace airclay {

namespace vk {
class Context;
}

class EyeImages {
 public:
  EyeImages() = default;
  EyeImages(const vk::Context& context, const TargetFormat& format, VkExtent2D extent, bool multiview);
  VkExtent2D extent() const { return extent_; }
  bool multiview() const { return multiview_; }
  explicit operator bool() const { return extent_.width != 0; }

  // Layouts for rendering.
  void begin(VkCommandBuffer cmd) const;
  // Layouts for the composite pass to sample the resolved images.
  void end(VkCommandBuffer cmd) const;
  // Attachments for both eyes at once (multiview, view mask 0b11; multiview images only).
  FrameAttachments both(VkCommandBuffer cmd) const;
  // Attachments for one eye (two-pass images only).
  FrameAttachments eye(VkCommandBuffer cmd, uint32_t eye) const;
  // The resolved image of one eye, as a 2D view for sampling.
  VkImageView sampled_view(uint32_t eye) const;

 private:
  struct Set {
    FrameImages attachments;  // multisampled colour and depth
    vk::Image resolved;
  };
  static Set make_set(const vk::Context& context, const TargetFormat& format, VkExtent2D extent, uint32_t layers);
  TargetFormat format_;
  VkExtent2D extent_{0, 0};
  bool multiview_ = false;
  Set sets_[2];  // multiview: sets_[0] holds both layers; two-pass: one set per eye
};

}  // namespace airclay
