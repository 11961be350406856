#pragma once
// Pass 2, depth and normals. Computes, with dynamic rendering, for one camera (jittered or not): the
// depth-buffer value, the world-space flat geometric normal turned towards the camera, coverage, motion
// vectors (unjittered, pixels, this frame minus last) and the screen-space derivatives of the depth-buffer
// value (for reconstructed depth), then copies them into the buffers the shadow pass reads.
// Alpha-tested materials discard below their cutoff; translucent geometry is not drawn (it writes no
// depth, as in the talk). Does not: MSAA, or shade anything.
// Validated by the depth-mode test (tests/test_depth_modes.cpp).
#include "passes/accel/scene_buffers.h"
#include "vk/buffers.h"
#include "vk/descriptors.h"
#include "vk/pipeline.h"
#include "vk/timer.h"

#include <memory>
#include <string>

namespace sb::passes {

class GBufferPass {
 public:
  // `pass` is what the timer calls it (gbuffer or gbuffer_unjittered); `camera` is shared::kCamera*.
  GBufferPass(const vk::Device& device, const vk::FrameDescriptors& descriptors, Pass pass, uint32_t camera);

  void resize(uint32_t width, uint32_t height);
  void record(VkCommandBuffer cmd, vk::PassTimer& timer, const SceneBuffers& scene);
  // Points the frame's depth/normal/motion bindings at this pass's outputs.
  void bindOutputs(vk::FrameDescriptors& descriptors) const;

  const vk::Buffer& depth() const { return mDepthOut; }    // float per pixel
  const vk::Buffer& normal() const { return mNormalOut; }  // vec4: normal, coverage
  const vk::Buffer& motion() const { return mMotionOut; }  // vec4: motion.xy, ddx, ddy of depth

  static const SlotTable& slots();

 private:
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
