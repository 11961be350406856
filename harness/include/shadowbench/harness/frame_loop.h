#pragma once
// The harness's frame loop, which run, calibrate and `render` share: a scenario begun on the renderer
// under test, its warm-up frames, then frames rendered one at a time, each through the CPU-side
// defects a control injects around the renderer, where they need no GPU:
//   renderer.debug.history_weight  each light's visibility (V.<i>) blended with the previous frame's,
//       an exponential moving average with no rejection: the defect a lag gate exists for. History
//       starts again at frame 0 and when the image size changes. The denoised buffer stays the
//       renderer's, filtered from the unblended visibility.
//   renderer.debug.delay_ms        a host sleep after the frame, its length added to the pass's time,
//       so a cost gate sees a known, exact regression (GPU timestamps cannot see a host sleep, and
//       the sleep slows nothing the GPU does: prefer renderer.debug.retrace for the shadow pass).
#include "shadowbench/harness/engines.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sb {

class FrameLoop {
 public:
  // Begins the scenario on `renderer` (builds its scene, uploads, compiles).
  FrameLoop(RendererEngine& renderer, const Scenario& scenario, const Scene& scene);

  // The scenario's warm-up frames, each frame 0, so that pipelines compile and caches fill without
  // changing what is measured. The first of them, or nothing without warm-up frames.
  std::optional<RenderedFrame> warmUp();
  RenderedFrame render(uint32_t frame);
  // A frame rendered for its pass times only.
  std::map<std::string, double> renderForTiming(uint32_t frame);

 private:
  void delay(std::map<std::string, double>& passMs) const;
  void blendHistory(uint32_t frame, ChannelImage& buffers);

  RendererEngine& mRenderer;
  const Scenario& mScenario;
  std::vector<std::vector<float>> mHistory;  // the previous frame's V per light (history_weight)
};

// Shadow rays per pixel among the pixels that cast any, over every light of the frames added: the cost
// of the adaptive scheme, what the metric rays_per_pixel reports (docs/metrics.md).
class CastingRays {
 public:
  void add(const RenderedFrame& frame, size_t lights);
  std::optional<double> perPixel() const;  // none when no pixel cast

 private:
  double mRays = 0.0;
  size_t mPixels = 0;
};

// The same over `frames` at once.
std::optional<double> raysPerCastingPixel(const std::vector<const RenderedFrame*>& frames, size_t lights);

}  // namespace sb
