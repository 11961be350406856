#pragma once
// The shadow-map pass, beside the ray-traced shadows: per light, its views' depth drawn from the light
// (cascades for a directional light, one perspective map for a spot or rect light, a cube for a point
// light or a wide cone: shadow_map_views.h), then a lookup that filters each pixel's visibility from
// them (shaders/shadow_map.comp) into the `shadowmap` buffer. Opaque and alpha-tested casters only.
// Runs when renderer.shadow_maps.enabled; timed as "shadow_maps" (depth and lookup together).
// Validated by tests/test_shadow_maps.cpp against the ray-traced shadows and closed forms.
#include "passes/frame_pass.h"
#include "vk/buffers.h"
#include "vk/descriptors.h"
#include "vk/pipeline.h"
#include "vk/timer.h"

#include <memory>

namespace sb::passes {

class ShadowMapPass final : public FramePass {
 public:
  ShadowMapPass(const vk::Device& device, const vk::FrameDescriptors& descriptors);

  // Works out the frame's views, uploads them and sizes the depth maps and the result.
  void prepare(FrameContext& frame) override;
  void record(VkCommandBuffer cmd, FrameContext& frame) override;
  const vk::Buffer* output(std::string_view slot) const override;

  static const SlotTable& slots();
  static bool runs(const FrameContext& frame) { return frame.scenario.renderer.shadowMaps.enabled && !frame.lights.empty(); }
  static std::unique_ptr<FramePass> make(const PassDeps& deps) { return std::make_unique<ShadowMapPass>(deps.device, deps.descriptors); }

 private:
  const vk::Device& mDevice;
  const vk::FrameDescriptors& mDescriptors;
  vk::GraphicsPipeline mDepthPipeline;
  vk::ComputePipeline mLookup;
  uint32_t mResolution = 0;
  uint32_t mViews = 0;
  vk::Image mDepth;                          // one view's depth, drawn and copied out view by view
  vk::Buffer mLightInfo, mViewInfo;          // ShadowMapLight[], ShadowMapView[] (uploaded each frame)
  vk::Buffer mAtlas;                         // every view's depth, view by view
  vk::Buffer mResult;                        // shadow-mapped V per pixel per light
};

}  // namespace sb::passes
