// The renderer: owns the device and the passes, and runs the frame graph (accel -> G-buffer(s) ->
// shadows) in two submissions: the AS builds first (so the TLAS exists before the frame's descriptors
// are written), then raster and ray tracing.
#include "shadowbench/renderer/renderer.h"

#include "frame_uniforms.h"
#include "passes/accel/accel_pass.h"
#include "passes/accel/scene_buffers.h"
#include "passes/denoise/denoise_pass.h"
#include "passes/gbuffer/gbuffer_pass.h"
#include "passes/shadows/shadow_pass.h"
#include "shadowbench/scene/shadow_light.h"
#include "vk/descriptors.h"
#include "vk/device.h"
#include "vk/timer.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <string>
#include <thread>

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

// blas, tlas, gbuffer, gbuffer_unjittered, shadows, and room to grow.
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

uint32_t lightTypeCode(LightType t) {
  switch (t) {
    case LightType::Directional: return shared::kLightDirectional;
    case LightType::Spot: return shared::kLightSpot;
    case LightType::Point: return shared::kLightPoint;
    case LightType::Rect: return shared::kLightRect;
  }
  return shared::kLightDirectional;
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(const RendererOptions& o)
      : instance(o.validation),
        device(instance, o.device, forceStaging(o)),
        descriptors(device),
        timer(device, kMaxTimedPasses),
        sceneBuffers(device),
        accel(device),
        gbufferJittered(device, descriptors, Pass::Gbuffer, shared::kCameraJittered),
        gbufferUnjittered(device, descriptors, Pass::GbufferUnjittered, shared::kCameraUnjittered),
        shadows(device, descriptors, shadowTracing(o)) {}

  vk::Instance instance;
  vk::Device device;
  vk::FrameDescriptors descriptors;
  vk::PassTimer timer;
  passes::SceneBuffers sceneBuffers;
  passes::AccelPass accel;
  passes::GBufferPass gbufferJittered;
  passes::GBufferPass gbufferUnjittered;  // the talk's fix 1: an extra non-jittered depth pass
  passes::ShadowPass shadows;
  std::unique_ptr<passes::DenoisePass> denoise;  // made the first time a scenario enables it
  vk::Buffer uniforms;
  vk::Buffer lights;
  vk::Readback readback;

  FrameResult render(const Scenario& s, const Scene& scene, uint32_t frame);
  // What the second submission of a frame records, decided once its inputs are bound.
  struct FrameSetup {
    bool extraPass = false;  // the non-jittered G-buffer pass (depth_mode: unjittered)
    bool traced = false;     // a TLAS and at least one light
    bool denoising = false;
    const passes::GBufferPass* shading = nullptr;  // the G-buffer the shadow rays start from
  };
  std::vector<uint32_t> uploadFrameInputs(const Scenario& s, uint32_t frame, double t);
  FrameSetup bindFrame(const Scenario& s, const std::vector<uint32_t>& lightTypes);
  void finishFrame(const Scenario& s, const FrameSetup& f, FrameResult& out);
  void readBack(const Scenario& s, const passes::GBufferPass& gbuffer, bool denoised, FrameResult& out);
  void blendHistory(const Scenario& s, FrameResult& out);
  std::vector<std::vector<float>> history;  // the previous frame's visibility per light (debug.historyWeight)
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
  // debug.fault: the two ways a driver takes the process that called it down, for the supervisor's tests.
  if (s.renderer.debug.fault == DebugFault::Crash) std::raise(SIGSEGV);
  if (s.renderer.debug.fault == DebugFault::Hang) device.waitOnUnsignalledFence();
  if (s.renderer.debug.fault == DebugFault::InvalidVulkanUse) device.createBufferWithoutUsage();
  double t = s.timeOfFrame(frame);
  FrameGeometry geometry = scene.at(t);

  // --- submission 1: acceleration structures ---
  bool rebuilt = sceneBuffers.update(scene, geometry);
  sceneBuffers.updateInstances(geometry);
  VkCommandBuffer cmd = device.beginCommands();
  timer.reset(cmd);
  if (!geometry.instances.empty()) accel.record(cmd, timer, sceneBuffers, geometry, rebuilt, out.counters);
  device.submitAndWait(cmd);

  // --- submission 2: raster and shadows ---
  const std::vector<uint32_t> lightTypes = uploadFrameInputs(s, frame, t);
  const FrameSetup f = bindFrame(s, lightTypes);
  cmd = device.beginCommands();
  gbufferJittered.record(cmd, timer, sceneBuffers);
  if (f.extraPass) gbufferUnjittered.record(cmd, timer, sceneBuffers);
  // Without geometry there is nothing to trace against (and no TLAS to bind): every pixel is uncovered.
  if (f.traced) shadows.record(cmd, timer, lightTypes, s.renderer.adaptive.enabled);
  if (f.denoising) denoise->record(cmd, timer, static_cast<uint32_t>(lightTypes.size()));
  device.submitAndWait(cmd);

  finishFrame(s, f, out);
  return out;
}

// The frame's uniforms and lights, written where the shaders read them; the light types, which pick
// each light's raygen.
std::vector<uint32_t> Renderer::Impl::uploadFrameInputs(const Scenario& s, uint32_t frame, double t) {
  std::vector<uint32_t> lightTypes;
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
    lightTypes.push_back(lightTypeCode(l.type));
    shadowLights.push_back(toShadowLight(l));
  }
  shared::FrameUniforms u = frameUniforms(s, frame);
  vk::ensureSize(uniforms, device, sizeof(u), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::Memory::Upload);
  uniforms.write(&u, sizeof(u));
  vk::ensureSize(lights, device, std::max<size_t>(1, shadowLights.size()) * sizeof(shared::ShadowLight),
                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::Memory::Upload);
  lights.write(shadowLights.data(), shadowLights.size() * sizeof(shared::ShadowLight));
  return lightTypes;
}

// Sizes the passes' outputs for the scenario and writes the descriptors, before recording: the set may
// not change while a command buffer uses it.
Renderer::Impl::FrameSetup Renderer::Impl::bindFrame(const Scenario& s, const std::vector<uint32_t>& lightTypes) {
  FrameSetup f;
  gbufferJittered.resize(s.width, s.height);
  f.extraPass = s.renderer.depthMode == DepthMode::Unjittered;
  if (f.extraPass) gbufferUnjittered.resize(s.width, s.height);
  f.shading = f.extraPass ? &gbufferUnjittered : &gbufferJittered;
  shadows.resize(s.width, s.height, static_cast<uint32_t>(s.lights.size()));
  descriptors.bindBuffer(shared::kBindFrame, uniforms);
  descriptors.bindBuffer(shared::kBindLights, lights);
  sceneBuffers.bind(descriptors);
  f.shading->bindOutputs(descriptors);
  shadows.bindOutputs(descriptors);
  const bool haveTlas = accel.tlas() != VK_NULL_HANDLE;
  if (haveTlas) descriptors.bindTlas(accel.tlas());
  f.traced = haveTlas && !lightTypes.empty();
  f.denoising = s.renderer.denoiser.enabled && f.traced;
  if (f.denoising) {
    if (!denoise) denoise = std::make_unique<passes::DenoisePass>(device, descriptors);
    denoise->resize(s.width, s.height, static_cast<uint32_t>(s.lights.size()));
    denoise->bindOutputs(descriptors);
  }
  return f;
}

// After the frame's fence: timings, counters, the buffers read back, and the debug defects.
void Renderer::Impl::finishFrame(const Scenario& s, const FrameSetup& f, FrameResult& out) {
  out.passMs = timer.read();
  // debug.delayMs: a host sleep of that length after the frame, added to the pass's measured time, so a
  // cost gate sees a known, exact regression (GPU timestamps cannot see a host sleep).
  for (const auto& [pass, ms] : s.renderer.debug.delayMs) {
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms));
    out.passMs[pass] += ms;
  }
  const std::string blas(toString(Pass::Blas)), tlas(toString(Pass::Tlas));
  out.counters.blasBuildMs = out.passMs.count(blas) ? out.passMs[blas] : 0.0;
  out.counters.tlasBuildMs = out.passMs.count(tlas) ? out.passMs[tlas] : 0.0;
  readBack(s, *f.shading, f.denoising, out);
  if (!f.traced) {
    for (auto& l : out.lights) std::fill(l.visibility.begin(), l.visibility.end(), 0.0f);
  }
  // Nothing traced, nothing to filter: the denoised buffer is the (all-zero) visibility.
  if (s.renderer.denoiser.enabled && !f.denoising) {
    for (auto& l : out.lights) l.denoised = l.visibility;
  }
  blendHistory(s, out);
}

// debug.historyWeight: an exponential moving average of visibility with no rejection, the defect a
// lag gate exists for. History starts again at frame 0 and whenever the image size changes.
void Renderer::Impl::blendHistory(const Scenario& s, FrameResult& out) {
  float w = s.renderer.debug.historyWeight;
  if (w <= 0.0f) return;
  bool valid = out.frame != 0 && history.size() == out.lights.size();
  for (size_t i = 0; valid && i < out.lights.size(); ++i) valid = history[i].size() == out.lights[i].visibility.size();
  if (valid) {
    for (size_t i = 0; i < out.lights.size(); ++i)
      for (size_t p = 0; p < history[i].size(); ++p) out.lights[i].visibility[p] = (1.0f - w) * out.lights[i].visibility[p] + w * history[i][p];
  }
  history.resize(out.lights.size());
  for (size_t i = 0; i < out.lights.size(); ++i) history[i] = out.lights[i].visibility;
}

void Renderer::Impl::readBack(const Scenario& s, const passes::GBufferPass& gbuffer, bool denoised, FrameResult& out) {
  size_t n = static_cast<size_t>(s.width) * s.height;
  // The denoiser's output when it ran; else visibility again (fetched once either way).
  const vk::Buffer& denoisedBuffer = denoised ? denoise->denoised() : shadows.visibility();
  readback.fetch(device, {&gbuffer.depth(), &gbuffer.normal(), &gbuffer.motion(), &shadows.position(), &shadows.counters(),
                          &shadows.visibility(), &shadows.hitT(), &shadows.rays(), &denoisedBuffer});
  const float* depth = readback.view<float>(gbuffer.depth());
  const glm::vec4* normal = readback.view<glm::vec4>(gbuffer.normal());
  const glm::vec4* motion = readback.view<glm::vec4>(gbuffer.motion());
  const glm::vec4* position = readback.view<glm::vec4>(shadows.position());
  glm::vec2 jitter = s.jitterOfFrame(out.frame);
  bool reconstructed = s.renderer.depthMode == DepthMode::Reconstructed;
  bool traced = accel.tlas() != VK_NULL_HANDLE && !s.lights.empty();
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
  const uint32_t* counters = readback.view<uint32_t>(shadows.counters());
  for (size_t i = 0; i < s.lights.size(); ++i) {
    LightBuffers lb;
    const float* v = readback.view<float>(shadows.visibility()) + i * n;
    const float* h = readback.view<float>(shadows.hitT()) + i * n;
    const float* r = readback.view<float>(shadows.rays()) + i * n;
    lb.visibility.assign(v, v + n);
    lb.hitT.assign(h, h + n);
    lb.rays.assign(r, r + n);
    if (denoised) {
      const float* d = readback.view<float>(denoisedBuffer) + i * n;
      lb.denoised.assign(d, d + n);
    }
    out.lights.push_back(std::move(lb));
    LightCounters c;
    if (traced) {
      const uint32_t* k = counters + i * shared::kCounterCount;
      c.raysTraced = k[shared::kCounterRaysTraced];
      c.skippedFacesAway = k[shared::kCounterSkipFacesAway];
      c.skippedOutOfRange = k[shared::kCounterSkipOutOfRange];
      c.skippedOutsideCone = k[shared::kCounterSkipOutsideCone];
      c.samplesBelowHorizon = k[shared::kCounterSamplesBelowHorizon];
      c.raysRetraced = k[shared::kCounterRaysRetraced];
    }
    out.counters.raysTraced += c.raysTraced;
    out.counters.lights.push_back(c);
  }
}

}  // namespace sb
