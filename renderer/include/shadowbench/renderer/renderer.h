#pragma once
// The Vulkan ray-tracing renderer, as the harness sees it: pick a device, render frames of a scenario,
// get the named buffers, per-pass times and counters back. Vulkan stays behind this header.
#include "shadowbench/renderer/device_info.h"
#include "shadowbench/renderer/frame_result.h"
#include "shadowbench/scene/scenario.h"
#include "shadowbench/scene/scene.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sb {

// How the shadow pass traces its rays: the ray-tracing pipeline (raygen, anyhit and miss shaders; the
// main path), or ray queries from compute shaders (VK_KHR_ray_query; an optional variant that gives the
// same results, for devices and drivers where it is the faster or the only working path). Minimal is
// renderer_bench's floor, not a renderer: the pipeline's phase-1 rays through the same hit groups with
// no culling, adaptivity or bookkeeping, and V the only buffer written (hitT, rays and counters are
// left as they were); adaptive scenarios are refused. Nothing but the benchmark selects it.
enum class ShadowTracing : uint8_t { Pipeline, RayQuery, Minimal };

struct RendererOptions {
  std::string device;  // a name substring or an index into listDevices(); empty: best available
  // Enable VK_LAYER_KHRONOS_validation (when installed) and count its messages. Also turned on by the
  // environment variable SHADOWBENCH_VALIDATION=1.
  bool validation = false;
  // Also set by the environment variable SHADOWBENCH_SHADOW_TRACING=ray_query (or =pipeline).
  ShadowTracing shadowTracing = ShadowTracing::Pipeline;
  // Copy through staging buffers even where device-local memory is host-visible (lavapipe), so the
  // path a discrete GPU takes is exercised here. Also set by SHADOWBENCH_FORCE_STAGING=1.
  bool forceStaging = false;
};

class Renderer {
 public:
  explicit Renderer(const RendererOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const DeviceInfo& device() const;
  // Frame `frame` of the scenario (its time and jitter); frames render in any order, but motion vectors
  // and AS reuse assume increasing frames. Throws RenderError.
  FrameResult renderFrame(const Scenario& scenario, const Scene& scene, uint32_t frame);
  ValidationCounts validation() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> mImpl;
};

}  // namespace sb
