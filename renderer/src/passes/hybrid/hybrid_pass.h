#pragma once
// The hybrid of the talk's slide 90: per light, the ray-traced visibility up to a view depth and the
// shadow-mapped one beyond, blended across a band (shaders/hybrid.comp), into `hybrid`, which the
// renderer returns as the frame's visibility (the rays' own as `raytraced`). Runs when
// renderer.shadow_maps.ray_traced_distance is set and shadows were traced; timed as "hybrid".
// Validated by tests/test_hybrid.cpp.
#include "passes/frame_pass.h"
#include "vk/buffers.h"
#include "vk/descriptors.h"
#include "vk/pipeline.h"
#include "vk/timer.h"

#include <memory>

namespace sb::passes {

class HybridPass final : public FramePass {
 public:
  HybridPass(const vk::Device& device, const vk::FrameDescriptors& descriptors);

  void prepare(FrameContext& frame) override;
  void record(VkCommandBuffer cmd, FrameContext& frame) override;
  const vk::Buffer* output(std::string_view slot) const override;

  static const SlotTable& slots();
  // Nothing traced: the frame's visibility is zero, as without the hybrid (renderer.cpp's readBack).
  static bool runs(const FrameContext& frame) {
    return frame.scenario.renderer.shadowMaps.hybrid() && frame.traced();
  }
  static std::unique_ptr<FramePass> make(const PassDeps& deps) { return std::make_unique<HybridPass>(deps.device, deps.descriptors); }

 private:
  const vk::Device& mDevice;
  const vk::FrameDescriptors& mDescriptors;
  vk::ComputePipeline mPipeline;
  vk::Buffer mHybrid;  // V per pixel per light
};

}  // namespace sb::passes
