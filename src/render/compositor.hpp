// The composite pass: one full-screen triangle that turns the two eye images into the output mode
// (anaglyphs, side-by-side, top-bottom, interlaced), rendered into the target's single-sample image.
#pragma once

#include "render/eye_images.hpp"
#include "render/view_settings.hpp"
#include "render/vk/descriptors.hpp"
#include "render/vk/pipeline.hpp"
#include "render/vk/sampler.hpp"

namespace airclay {

class Compositor {
 public:
  Compositor(vk::Context& context, VkFormat output_format);
  // Points the pass at a (new) set of eye images. Call outside a frame.
  void bind(const EyeImages& eyes);
  // Records the pass into output (single-sample colour, in attachment layout).
  void record(VkCommandBuffer cmd, VkImageView output, VkExtent2D extent, const EyeImages& eyes, OutputMode mode,
              bool swap_eyes);

 private:
  vk::Context& context_;
  vk::Sampler sampler_;
  vk::DescriptorSets sets_;
  vk::GraphicsPipeline pipeline_;
};

// The size and aspect ratio of each eye's image for an output of the given size.
struct EyeLayout {
  VkExtent2D extent{0, 0};
  double aspect = 1;  // width / height the eye's camera uses (squeezed modes differ from extent's)
};
EyeLayout eye_layout(OutputMode mode, VkExtent2D output);

}  // namespace airclay
