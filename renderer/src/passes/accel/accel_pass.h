#pragma once
// Pass 1, acceleration structures. Computes: one BLAS per mesh (triangles Morton-sorted by SceneBuffers),
// built once and reused by every instance of the mesh; refitted (UPDATE) when an animation deformed the
// mesh with the same vertex count, rebuilt into the same memory otherwise; and the TLAS, rebuilt every
// frame with instances Morton-sorted, each instance's SBT offset its material kind's hit group.
// Does not: compact, or build LODs (the scene picks the LOD). Timed as passes "blas" and "tlas".
// Validated by the renderer tests (every shadow test traces through it).
#include "passes/accel/scene_buffers.h"
#include "passes/frame_pass.h"
#include "shadowbench/renderer/frame_result.h"
#include "vk/blas.h"
#include "vk/tlas.h"
#include "vk/timer.h"

#include <memory>

namespace sb::passes {

class AccelPass final : public FramePass {
 public:
  explicit AccelPass(const vk::Device& device) : mDevice(device), mTlas(device) {}

  // Records BLAS builds/refits where needed (frame.rebuilt: SceneBuffers re-uploaded everything), then
  // the TLAS, with the barriers the ray tracing after it needs; binds the TLAS and sets frame.tlas.
  // Fills the AS counters.
  void record(VkCommandBuffer cmd, FrameContext& frame) override;
  const vk::Buffer* output(std::string_view) const override { return nullptr; }

  static const SlotTable& slots();
  // A frame without instances has nothing to build (and no TLAS to trace against).
  static bool runs(const FrameContext& frame) { return !frame.geometry.instances.empty(); }
  static std::unique_ptr<FramePass> make(const PassDeps& deps) { return std::make_unique<AccelPass>(deps.device); }
 private:
  const vk::Device& mDevice;
  std::vector<std::unique_ptr<vk::Blas>> mBlas;
  vk::Tlas mTlas;
};

}  // namespace sb::passes
