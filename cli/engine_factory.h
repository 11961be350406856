#pragma once
// The real engines behind the runner's interfaces: the Vulkan renderer and the Embree reference.
#include "shadowbench/harness/engines.h"
#include "shadowbench/renderer/frame_result.h"

#include <memory>
#include <optional>
#include <string>

namespace sb::cli {

struct EngineOptions {
  std::string device;  // --device NAME|INDEX; empty picks the first device with ray tracing
  std::string cache;   // reference cache folder; empty for the default
};

// A frame's buffers as named channels (the EXR and the runner see the same): V.i, hitT.i, rays.i and
// denoised.i per light (denoised where the denoiser ran), coverage, depth, N.X/Y/Z, P.X/Y/Z, motion.X/Y.
ChannelImage frameChannels(const FrameResult& f);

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
