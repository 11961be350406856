#pragma once
// The real engines behind the runner's interfaces: the Vulkan renderer and the Embree reference.
#include "shadowbench/harness/engines.h"
#include "shadowbench/renderer/frame_result.h"
#include "shadowbench/renderer/renderer.h"
#include <memory>
#include <optional>
#include <string>

namespace sb::cli {

struct EngineOptions {
  std::string device;  // --device NAME|INDEX; empty picks the first device with ray tracing
  std::string cache;   // reference cache folder; empty for the default
};

// A frame's buffers as named channels (the EXR and the runner see the same): V.i, hitT.i, rays.i,
// denoised.i and shadowmap.i per light (where the denoiser and the shadow maps ran), coverage, depth,
// N.X/Y/Z, P.X/Y/Z, motion.X/Y.
ChannelImage frameChannels(const FrameResult& f);

// The Vulkan renderer behind the runner's interface. Its counters: rays_cast (and .light<i>),
// rays_retraced, rays_skipped_<reason>.light<i>, samples_below_horizon.light<i>, as_build_ms,
// as_bytes, blas_bytes, tlas_bytes, scratch_bytes, triangles, blas_built, blas_refit.
class VulkanEngine final : public RendererEngine {
 public:
  // Throws with a clear message when no device offers ray tracing.
  explicit VulkanEngine(const EngineOptions& o);
  EngineDevice device() const override;
  // The device as the renderer describes it, more than the runner needs (`render`'s timings.json).
  const DeviceInfo& deviceInfo() const { return mRenderer.device(); }
  std::string validationSummary() const override;
  void begin(const Scenario& scenario, const Scene& scene) override;
  std::map<std::string, double> renderForTiming(uint32_t frame) override;
  RenderedFrame render(uint32_t frame) override;

 private:
  Renderer mRenderer;
  const Scenario* mScenario = nullptr;
  const Scene* mScene = nullptr;
};

// Throws with a clear message when no device offers ray tracing.
std::unique_ptr<RendererEngine> makeRendererEngine(const EngineOptions& o);
std::unique_ptr<ReferenceEngine> makeReferenceEngine(const EngineOptions& o);

struct Engines {
  std::unique_ptr<RendererEngine> renderer;
  std::unique_ptr<ReferenceEngine> reference;
};

// Both engines, or nothing after printing why on stderr (no ray-tracing device, say).
std::optional<Engines> makeEngines(const EngineOptions& o);

}  // namespace sb::cli
