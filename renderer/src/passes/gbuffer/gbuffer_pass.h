#pragma once
// Pass 2, depth and normals. Computes, with dynamic rendering, for one camera (jittered or not): the
// depth-buffer value, the world-space flat geometric normal turned towards the camera, coverage, motion
// vectors (unjittered, pixels, this frame minus last) and the screen-space derivatives of the depth-buffer
// value (for reconstructed depth), then copies them into the buffers the shadow pass reads.
// Alpha-tested materials discard below their cutoff; translucent geometry is not drawn (it writes no
// depth, as in the talk). Does not: MSAA, or shade anything.
// Validated by the depth-mode test (tests/test_depth_modes.cpp).
#include "passes/accel/scene_buffers.h"
#include "passes/frame_pass.h"
#include "vk/buffers.h"
#include "vk/descriptors.h"
#include "vk/pipeline.h"
#include "vk/timer.h"

#include <memory>
#include <string>

namespace sb::passes {

// Two entries of the frame graph: the raster's G-buffer (jittered camera), and the talk's fix 1, an extra
// non-jittered one (depth_mode: unjittered, with a jittered camera) whose outputs replace the first's as
// what the shadow rays read.
class GBufferPass final : public FramePass {
 public:
  // `pass` is what the timer calls it (gbuffer or gbuffer_unjittered); `camera` is shared::kCamera*.
  GBufferPass(const vk::Device& device, const vk::FrameDescriptors& descriptors, Pass pass, uint32_t camera);

  // Sizes the outputs and points the frame's depth/normal/motion bindings at them.
  void prepare(FrameContext& frame) override;
  void record(VkCommandBuffer cmd, FrameContext& frame) override;
  // depth: float per pixel; normal: vec4 normal, coverage; motion: vec4 motion.xy, ddx, ddy of depth.
  const vk::Buffer* output(std::string_view slot) const override;

  static const SlotTable& slots();
  static bool runsJittered(const FrameContext&) { return true; }
  // Without jitter the raster's own depth is the non-jittered one, bit for bit: drawing it again would
  // double the G-buffer's cost (on Sponza 56 ms of a 146 ms frame on lavapipe) for the same image.
  static bool runsUnjittered(const FrameContext& frame) {
    return frame.scenario.renderer.depthMode == DepthMode::Unjittered && frame.scenario.jitter != JitterSequence::None;
  }
  static std::unique_ptr<FramePass> makeJittered(const PassDeps& deps);
  static std::unique_ptr<FramePass> makeUnjittered(const PassDeps& deps);
 private:
  void resize(uint32_t width, uint32_t height);
  const vk::Device& mDevice;
  const vk::FrameDescriptors& mDescriptors;
  Pass mPass;
  uint32_t mCamera;
  uint32_t mWidth = 0, mHeight = 0;
  std::unique_ptr<vk::GraphicsPipeline> mPipeline;
  vk::Image mDepth, mNormal, mMotion;
  vk::Buffer mDepthOut, mNormalOut, mMotionOut;
};

}  // namespace sb::passes
