// ReferenceRenderer: per frame, the scene at the frame's time, the G-buffer (traced from the
// non-jittered camera, or the renderer's in matched mode), then for each light the visibility pass
// and the hitT pass.
#include "shadowbench/reference/reference.h"

#include "culling.h"
#include "embree_scene.h"
#include "primary_rays.h"
#include "shadow_pass.h"

#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/shadow_light.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace sb::reference {

struct ReferenceRenderer::Impl {
  Scenario scenario;
  Scene scene;
  // A still scene's Embree scene is built once and reused for every frame.
  std::unique_ptr<EmbreeScene> stillScene;

  const EmbreeScene& embreeSceneAt(double t, std::unique_ptr<EmbreeScene>& frameScene) {
    if (!scene.animated()) {
      if (!stillScene) stillScene = std::make_unique<EmbreeScene>(scene, scene.at(0.0));
      return *stillScene;
    }
    frameScene = std::make_unique<EmbreeScene>(scene, scene.at(t));
    return *frameScene;
  }

  void requireMode(ReferenceMode mode) const {
    // Refused rather than answered: a gate would compare against the wrong origins.
    if (scenario.reference.mode == mode) return;
    throw std::runtime_error("scenario " + scenario.name + " asks for reference mode \"" +
                             std::string(toString(scenario.reference.mode)) + "\", not \"" +
                             std::string(toString(mode)) + "\"");
  }

  // gbuffer: the matched G-buffer, or null to trace the primary rays.
  ReferenceFrame render(uint32_t frame, const MatchedGBuffer* gbuffer, const RenderOptions& options,
                        const ProgressFn& progressFn);
};

namespace {

GBuffer fromMatched(const MatchedGBuffer& m, uint32_t width, uint32_t height) {
  const size_t pixels = static_cast<size_t>(width) * height;
  if (m.width != width || m.height != height || m.coverage.size() != pixels || m.depth.size() != pixels ||
      m.position.size() != pixels || m.normal.size() != pixels) {
    throw std::invalid_argument("the matched G-buffer is " + std::to_string(m.width) + " x " + std::to_string(m.height) +
                                " (or its buffers are short); the scenario is " + std::to_string(width) + " x " +
                                std::to_string(height));
  }
  return m;
}

}  // namespace

ReferenceRenderer::ReferenceRenderer(const Scenario& scenario) : ReferenceRenderer(scenario, buildScene(scenario)) {}

ReferenceRenderer::ReferenceRenderer(const Scenario& scenario, Scene scene)
    : mImpl(std::make_unique<Impl>(Impl{scenario, std::move(scene), nullptr})) {}

ReferenceRenderer::~ReferenceRenderer() = default;

ReferenceFrame ReferenceRenderer::render(uint32_t frame, const RenderOptions& options, const ProgressFn& progress) {
  mImpl->requireMode(ReferenceMode::Independent);
  return mImpl->render(frame, nullptr, options, progress);
}

ReferenceFrame ReferenceRenderer::renderMatched(uint32_t frame, const MatchedGBuffer& gbuffer, const RenderOptions& options,
                                                const ProgressFn& progress) {
  mImpl->requireMode(ReferenceMode::Matched);
  return mImpl->render(frame, &gbuffer, options, progress);
}

ReferenceFrame ReferenceRenderer::Impl::render(uint32_t frame, const MatchedGBuffer* gbuffer, const RenderOptions& options,
                                               const ProgressFn& progressFn) {
  const Scenario& sc = scenario;
  ReferenceFrame out;
  out.frame = frame;
  out.time = sc.timeOfFrame(frame);
  out.width = sc.width;
  out.height = sc.height;
  const double pixels = static_cast<double>(sc.width) * sc.height;
  // The visibility pass dominates: weigh each pass by its rays per pixel.
  const double raysPerLight = std::max(1u, sc.reference.samplesPerPixel) + sc.reference.hitTSamples;
  Progress progress(progressFn, pixels * (1.0 + raysPerLight * static_cast<double>(sc.lights.size())));

  tbb::task_arena arena(options.threads > 0 ? static_cast<int>(options.threads) : tbb::task_arena::automatic);
  arena.execute([&] {
    setDenormalsToZero();
    std::unique_ptr<EmbreeScene> frameScene;
    const EmbreeScene& scene = embreeSceneAt(out.time, frameScene);
    progress.setWeight(1.0);
    GBuffer g;
    if (gbuffer) {
      g = fromMatched(*gbuffer, sc.width, sc.height);
      progress.add(pixels);
    } else {
      const CameraView camera{sc.camera.at(out.time), sc.camera.nearZ, sc.camera.farZ};
      g = tracePrimary(scene, camera, sc.width, sc.height, progress);
    }
    out.lights.resize(sc.lights.size());
    for (size_t l = 0; l < sc.lights.size(); ++l) {
      const shared::ShadowLight light = toShadowLight(sc.lights[l].at(out.time));
      const ShadowSettings settings{sc.reference.samplesPerPixel, sc.reference.hitTSamples, static_cast<uint32_t>(l),
                                    gbuffer ? Origins::Renderer : Origins::Reference, sc.renderer.normalOffset};
      progress.setWeight(std::max(1u, sc.reference.samplesPerPixel));
      traceVisibility(scene, g, light, settings, progress, out.lights[l]);
      progress.setWeight(sc.reference.hitTSamples);
      traceHitT(scene, g, light, settings, progress, out.lights[l]);
      out.lights[l].culled = cullChannel(sc.lights[l].at(out.time), g);
    }
    out.coverage = std::move(g.coverage);
    out.depth = std::move(g.depth);
    out.position = std::move(g.position);
    out.normal = std::move(g.normal);
  });
  return out;
}

std::vector<uint32_t> referenceFrames(const Scenario& scenario) {
  if (!scenario.reference.frames.empty()) return scenario.reference.frames;
  std::vector<uint32_t> all(scenario.frames);
  std::iota(all.begin(), all.end(), 0u);
  return all;
}


}  // namespace sb::reference
