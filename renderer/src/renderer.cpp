// The renderer: owns the device and the passes, and drives the frame graph (passes/frame_graph.cpp) in
// its two submissions: the AS builds first (so the TLAS exists before the frame's descriptors are
// written), then raster and ray tracing; then reads back what the passes produced, by slot name.
#include "shadowbench/renderer/renderer.h"

#include "frame_uniforms.h"
#include "passes/accel/scene_buffers.h"
#include "passes/frame_pass.h"
#include "shared/host_device.h"
#include "shared/sampling.h"
#include "shadowbench/scene/shadow_light.h"
#include "vk/descriptors.h"
#include "vk/device.h"
#include "vk/timer.h"

#include <csignal>
#include <cstdlib>
#include <string>

namespace sb {

namespace passes {

const SlotTable& frameInputs() {
  static const SlotTable t = {
      {"frame", shared::kBindFrame, SlotUse::Output, "FrameUniforms: cameras, jitter, settings"},
      {"lights", shared::kBindLights, SlotUse::Output, "ShadowLight per light at the frame's time"},
  };
  return t;
}

}  // namespace passes

namespace {

// blas, tlas, gbuffer, gbuffer_unjittered, shadow_maps, shadows, denoise, and room to grow.
constexpr uint32_t kMaxTimedPasses = 16;

// RendererOptions::shadowTracing, unless SHADOWBENCH_SHADOW_TRACING names one (so a command line that
// cannot pass the option, ci/device-check say, can still pick the ray-query variant).
ShadowTracing shadowTracing(const RendererOptions& o) {
  const char* env = std::getenv("SHADOWBENCH_SHADOW_TRACING");
  if (!env || !*env) return o.shadowTracing;
  std::string v(env);
  if (v == "ray_query") return ShadowTracing::RayQuery;
  if (v == "pipeline") return ShadowTracing::Pipeline;
  throw RenderError("SHADOWBENCH_SHADOW_TRACING: expected \"pipeline\" or \"ray_query\", got \"" + v + "\"");
}

// RendererOptions::forceStaging, or SHADOWBENCH_FORCE_STAGING=1.
bool forceStaging(const RendererOptions& o) {
  const char* env = std::getenv("SHADOWBENCH_FORCE_STAGING");
  return o.forceStaging || (env && std::string(env) == "1");
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(const RendererOptions& o)
      : instance(o.validation),
        device(instance, o.device, forceStaging(o)),
        descriptors(device),
        timer(device, kMaxTimedPasses),
        sceneBuffers(device),
        tracing(shadowTracing(o)) {
    passes.resize(passes::frameGraph().size());
    const passes::PassDeps deps{device, descriptors, tracing};
    for (size_t i = 0; i < passes.size(); ++i) {
      const passes::GraphEntry& e = passes::frameGraph()[i];
      if (e.made == passes::GraphEntry::Made::WithRenderer) passes[i] = e.make(deps);
    }
  }

  vk::Instance instance;
  vk::Device device;
  vk::FrameDescriptors descriptors;
  vk::PassTimer timer;
  passes::SceneBuffers sceneBuffers;
  ShadowTracing tracing;
  std::vector<std::unique_ptr<passes::FramePass>> passes;  // by frameGraph() index; made the first time each runs
  vk::Buffer uniforms;
  vk::Buffer lights;
  vk::Readback readback;

  FrameResult render(const Scenario& s, const Scene& scene, uint32_t frame);
  std::vector<Light> uploadFrameInputs(const Scenario& s, uint32_t frame, double t);
  void runSubmission(passes::Submission submission, passes::FrameContext& frame);
  void finishFrame(const Scenario& s, const passes::FrameContext& f, FrameResult& out);
  void readBack(const Scenario& s, const passes::FrameContext& f, FrameResult& out);
};

Renderer::Renderer(const RendererOptions& options) {
  try {
    mImpl = std::make_unique<Impl>(options);
  } catch (const RenderError&) {
    throw;
  } catch (const std::exception& e) {
    throw RenderError(e.what());
  }
}

Renderer::~Renderer() = default;

const DeviceInfo& Renderer::device() const { return mImpl->device.info(); }

ValidationCounts Renderer::validation() const { return mImpl->instance.validation(); }

FrameResult Renderer::renderFrame(const Scenario& scenario, const Scene& scene, uint32_t frame) {
  if (scenario.width == 0 || scenario.height == 0) throw RenderError("scenario '" + scenario.name + "' has an empty image");
  return mImpl->render(scenario, scene, frame);
}

FrameResult Renderer::Impl::render(const Scenario& s, const Scene& scene, uint32_t frame) {
  FrameResult out;
  out.width = s.width;
  out.height = s.height;
  out.frame = frame;
  // debug.fault: the two ways a driver takes the process that called it down, for the supervisor's
  // tests, and a call the validation layer reports, for the tests' validation check.
  if (s.renderer.debug.fault == DebugFault::Crash) std::raise(SIGSEGV);
  if (s.renderer.debug.fault == DebugFault::Hang) device.waitOnUnsignalledFence();
  if (s.renderer.debug.fault == DebugFault::InvalidVulkanUse) device.createBufferWithoutUsage();
  double t = s.timeOfFrame(frame);
  FrameGeometry geometry = scene.at(t);

  passes::FrameContext f{s, geometry, sceneBuffers, descriptors, timer, out.counters};
  f.frame = frame;
  f.rebuilt = sceneBuffers.update(scene, geometry);
  sceneBuffers.updateInstances(geometry);
  runSubmission(passes::Submission::AccelerationStructures, f);
  f.lights = uploadFrameInputs(s, frame, t);
  descriptors.bindBuffer(shared::kBindFrame, uniforms);
  descriptors.bindBuffer(shared::kBindLights, lights);
  sceneBuffers.bind(descriptors);
  runSubmission(passes::Submission::Frame, f);

  finishFrame(s, f, out);
  return out;
}

// One command buffer: every pass of the submission that runs this frame prepares (outputs sized and
// bound: a set may not change while a command buffer uses it), then each records, in the graph's order.
void Renderer::Impl::runSubmission(passes::Submission submission, passes::FrameContext& f) {
  const passes::PassDeps deps{device, descriptors, tracing};
  std::vector<passes::FramePass*> running;
  for (size_t i = 0; i < passes.size(); ++i) {
    const passes::GraphEntry& e = passes::frameGraph()[i];
    if (e.submission != submission || !e.runs(f)) continue;
    if (!passes[i]) passes[i] = e.make(deps);
    passes[i]->prepare(f);
    for (const passes::Slot& slot : e.slots()) {
      if (slot.use != passes::SlotUse::Output) continue;
      if (const vk::Buffer* b = passes[i]->output(slot.name)) f.outputs[slot.name] = b;
    }
    running.push_back(passes[i].get());
  }
  VkCommandBuffer cmd = device.beginCommands();
  if (submission == passes::Submission::AccelerationStructures) timer.reset(cmd);  // the frame's first
  for (passes::FramePass* p : running) p->record(cmd, f);
  device.submitAndWait(cmd);
}

// The frame's uniforms and lights, written where the shaders read them; the lights as the renderer
// sees them (their types pick each light's raygen, the shadow maps' views follow them).
std::vector<Light> Renderer::Impl::uploadFrameInputs(const Scenario& s, uint32_t frame, double t) {
  std::vector<Light> seen;
  std::vector<shared::ShadowLight> shadowLights;
  for (const LightTrack& track : s.lights) {
    Light l = track.at(t);
    // debug.lightSizeScale: the renderer's idea of the light's size only; the reference keeps the truth.
    float scale = s.renderer.debug.lightSizeScale;
    l.angularDiameterDeg *= scale;
    l.radius *= scale;
    l.size *= scale;
    // debug.coneScale: the renderer's cone, as a cone test comparing against the wrong angle makes it.
    l.outerConeDeg *= s.renderer.debug.coneScale;
    l.coneDeg *= s.renderer.debug.coneScale;
    l.range *= s.renderer.debug.rangeScale;  // and debug.rangeScale its range, as a range test against the wrong distance
    seen.push_back(l);
    shadowLights.push_back(toShadowLight(l));
  }
  shared::FrameUniforms u = frameUniforms(s, frame);
  vk::ensureSize(uniforms, device, sizeof(u), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::Memory::Upload);
  uniforms.write(&u, sizeof(u));
  vk::ensureSize(lights, device, std::max<size_t>(1, shadowLights.size()) * sizeof(shared::ShadowLight),
                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::Memory::Upload);
  lights.write(shadowLights.data(), shadowLights.size() * sizeof(shared::ShadowLight));
  return seen;
}

// After the frame's fence: timings, counters and the buffers read back. The CPU-side debug defects
// (debug.history_weight, debug.delay_ms) are the harness's, around the renderer (harness/frame_loop.h).
void Renderer::Impl::finishFrame(const Scenario& s, const passes::FrameContext& f, FrameResult& out) {
  out.passMs = timer.read();
  const std::string blas(toString(Pass::Blas)), tlas(toString(Pass::Tlas));
  out.counters.blasBuildMs = out.passMs.count(blas) ? out.passMs[blas] : 0.0;
  out.counters.tlasBuildMs = out.passMs.count(tlas) ? out.passMs[tlas] : 0.0;
  readBack(s, f, out);
}

// The buffers the graph's passes produced, by slot name. A frame the shadow pass did not run (no TLAS
// or no light) reads as the shadow pass writes a pixel without a surface: V 0, no blocker, no rays.
void Renderer::Impl::readBack(const Scenario& s, const passes::FrameContext& f, FrameResult& out) {
  const size_t n = static_cast<size_t>(s.width) * s.height;
  auto produced = [&](std::string_view slot) -> const vk::Buffer* {
    auto it = f.outputs.find(slot);
    return it == f.outputs.end() ? nullptr : it->second;
  };
  const vk::Buffer* depthBuffer = produced("depth");
  const vk::Buffer* normalBuffer = produced("normal");
  const vk::Buffer* motionBuffer = produced("motion");
  if (!depthBuffer || !normalBuffer || !motionBuffer) throw RenderError("the frame graph produced no G-buffer");
  const bool traced = f.traced();
  struct {
    const vk::Buffer *position, *counters, *visibility, *hitT, *rays;
  } const shadow{produced("position"), produced("counters"), produced("visibility"), produced("hitT"), produced("rays")};
  const vk::Buffer* denoisedBuffer = produced("denoised");  // only where the denoise pass ran, which needs a trace
  const vk::Buffer* shadowMapBuffer = produced("shadowmap");  // only where the shadow_maps pass ran
  const vk::Buffer* hybridBuffer = produced("hybrid");        // only where the hybrid pass ran, which needs a trace
  std::vector<const vk::Buffer*> fetched = {depthBuffer, normalBuffer, motionBuffer};
  if (traced) {
    for (const vk::Buffer* b : {shadow.position, shadow.counters, shadow.visibility, shadow.hitT, shadow.rays}) {
      if (!b) throw RenderError("the frame graph traced shadows but produced no shadow buffers");
      fetched.push_back(b);
    }
    if (denoisedBuffer) fetched.push_back(denoisedBuffer);
    if (hybridBuffer) fetched.push_back(hybridBuffer);
  }
  if (shadowMapBuffer) fetched.push_back(shadowMapBuffer);
  readback.fetch(device, fetched);
  const float* depth = readback.view<float>(*depthBuffer);
  const glm::vec4* normal = readback.view<glm::vec4>(*normalBuffer);
  const glm::vec4* motion = readback.view<glm::vec4>(*motionBuffer);
  const glm::vec4* position = traced ? readback.view<glm::vec4>(*shadow.position) : nullptr;
  glm::vec2 jitter = s.jitterOfFrame(out.frame);
  bool reconstructed = s.renderer.depthMode == DepthMode::Reconstructed;
  out.depth.resize(n);
  out.normal.resize(n);
  out.motion.resize(n);
  out.coverage.resize(n);
  out.position.resize(n);
  for (size_t p = 0; p < n; ++p) {
    out.coverage[p] = normal[p].w;
    out.normal[p] = glm::vec3(normal[p]);
    out.motion[p] = glm::vec2(motion[p]);
    // The depth the shadow rays used: in reconstructed mode, rebuilt as the raygen does.
    out.depth[p] = reconstructed && normal[p].w > 0.0f ? depth[p] + motion[p].z * jitter.x + motion[p].w * jitter.y : depth[p];
    out.position[p] = traced ? glm::vec3(position[p]) : glm::vec3(0.0f);
  }
  for (size_t i = 0; i < s.lights.size(); ++i) {
    LightBuffers lb;
    LightCounters c;
    if (traced) {
      const float* v = readback.view<float>(*shadow.visibility) + i * n;
      const float* h = readback.view<float>(*shadow.hitT) + i * n;
      const float* r = readback.view<float>(*shadow.rays) + i * n;
      lb.visibility.assign(v, v + n);
      lb.hitT.assign(h, h + n);
      lb.rays.assign(r, r + n);
      const uint32_t* k = readback.view<uint32_t>(*shadow.counters) + i * shared::kCounterCount;
      c.raysTraced = k[shared::kCounterRaysTraced];
      c.skippedFacesAway = k[shared::kCounterSkipFacesAway];
      c.skippedOutOfRange = k[shared::kCounterSkipOutOfRange];
      c.skippedOutsideCone = k[shared::kCounterSkipOutsideCone];
      c.samplesBelowHorizon = k[shared::kCounterSamplesBelowHorizon];
      c.raysRetraced = k[shared::kCounterRaysRetraced];
    } else {
      lb.visibility.assign(n, 0.0f);
      lb.hitT.assign(n, shared::kNoBlocker);
      lb.rays.assign(n, 0.0f);
    }
    if (denoisedBuffer) {
      const float* d = readback.view<float>(*denoisedBuffer) + i * n;
      lb.denoised.assign(d, d + n);
    } else if (s.renderer.denoiser.enabled) {
      lb.denoised = lb.visibility;  // nothing traced, nothing to filter
    }
    if (shadowMapBuffer) {
      const float* m = readback.view<float>(*shadowMapBuffer) + i * n;
      lb.shadowmap.assign(m, m + n);
    }
    if (traced && hybridBuffer) {
      const float* b = readback.view<float>(*hybridBuffer) + i * n;
      lb.raytraced = std::move(lb.visibility);
      lb.visibility.assign(b, b + n);
    } else if (s.renderer.shadowMaps.hybrid()) {
      lb.raytraced = lb.visibility;  // nothing traced: both zero, as the blend of zeros is
    }
    out.lights.push_back(std::move(lb));
    out.counters.raysTraced += c.raysTraced;
    out.counters.lights.push_back(c);
  }
}

}  // namespace sb
