#pragma once
// The Embree reference: ground-truth visibility per pixel and light for the frames of a scenario, as
// docs/definitions.md, "Visibility, defined" states it. The shaded points come from one of two places:
// - independent mode (render): a primary ray through each pixel centre of the non-jittered camera;
//   shadow rays start at offsetOrigin(p, n) (shadow_pass.h), the reference's own offset.
// - matched mode (renderMatched): the renderer's own G-buffer of the frame (MatchedGBuffer), and the
//   renderer's origins, shared::offsetRayOrigin(p, n, renderer.normal_offset) with the light sampled
//   from p, exactly as shadow.rgen does; so a difference from the renderer is in the shadow rays alone.
// Each refuses (std::runtime_error) a scenario whose reference.mode is the other one.
//
// Conventions the renderer and the harness rely on:
// - Pixel (x, y): x to the right, y down, row 0 at the top; the ray passes through the pixel centre
//   (x + 0.5, y + 0.5), unprojected through inverse(clipFromView * viewFromWorld), so it meets the
//   renderer's raster exactly.
// - depth: NDC depth in Vulkan's range 0..1, the value a depth buffer holds (1 for background).
// - N: the geometric triangle normal in world space (normal matrix of the instance), facing the camera.
// - P: the world position on the triangle (barycentric interpolation of world-space vertices).
// - coverage 1 for a surface, 0 for background; background pixels have V = 0, P = N = 0.
// - V_stderr: sample standard deviation / sqrt(N). The samples are stratified, so this over-estimates
//   the true error: a safe bound for gates.
// - hitT: the nearest blocker distance over the first hit_t_samples samples (the minimum over those
//   rays of each ray's nearest blocker); kNoBlocker where none of them found one or V = 0 by rule.
// Primary rays ignore translucent geometry (translucent rendering writes no depth) and alpha-test
// alpha-tested geometry.
#include "shadowbench/scene/scenario.h"
#include "shadowbench/scene/scene.h"
#include "shared/sampling.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sb::reference {

// A hash, taken at build time, of the code the reference's output depends on (reference/, scene/,
// shaders/shared/, image/, vocabulary/, their build files), the Embree version and the compiler
// (reference/cmake/code_hash.cmake). It is part of every cache key, so no edit to that code can be
// answered from references the old code made, and nobody has to remember to bump a version.
std::string_view referenceCodeHash();

inline constexpr float kNoBlocker = shared::kNoBlocker;

struct LightBuffers {
  std::vector<float> visibility;  // V, per pixel
  std::vector<float> stdError;    // standard error of V
  std::vector<float> hitT;        // nearest blocker, or kNoBlocker
  std::vector<float> culled;      // why the light casts no ray here: 0 it does, 1 faces away, 2 out of range, 3 outside the cone
  float meanStdError = 0.0f;      // over covered pixels where the light reaches
  float maxStdError = 0.0f;
};

struct ReferenceFrame {
  uint32_t frame = 0;
  double time = 0.0;
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> coverage;
  std::vector<float> depth;
  std::vector<glm::vec3> position;
  std::vector<glm::vec3> normal;
  std::vector<LightBuffers> lights;  // one per scenario light, in order
};

// Matched mode's input: the renderer's G-buffer of one frame, per pixel in the same order.
struct MatchedGBuffer {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> coverage;      // 1 where the renderer shaded a surface
  std::vector<float> depth;         // the renderer's depth, passed through to the output
  std::vector<glm::vec3> position;  // where its shadow rays start, before the normal offset
  std::vector<glm::vec3> normal;    // its unit geometric normal, facing the camera
};

struct RenderOptions {
  uint32_t threads = 0;  // 0: every core TBB sees
};

// Called with the share of the frame done, 0..1, from TBB's threads, one call at a time.
using ProgressFn = std::function<void(double)>;

class ReferenceRenderer {
 public:
  explicit ReferenceRenderer(const Scenario& scenario);  // builds the scene (throws InputError)
  ReferenceRenderer(const Scenario& scenario, Scene scene);  // a scene built by hand (tests)
  ~ReferenceRenderer();
  ReferenceRenderer(const ReferenceRenderer&) = delete;
  ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

  // One call at a time per renderer (a still scene's Embree scene is built on the first and kept).
  ReferenceFrame render(uint32_t frame, const RenderOptions& options = {}, const ProgressFn& progress = {});
  // Matched mode: the output's coverage, depth, P and N are the input's. Throws std::invalid_argument
  // for a G-buffer of the wrong size.
  ReferenceFrame renderMatched(uint32_t frame, const MatchedGBuffer& gbuffer, const RenderOptions& options = {},
                               const ProgressFn& progress = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> mImpl;
};

// The frames that get a reference: scenario.reference.frames, or every frame when that is empty.
std::vector<uint32_t> referenceFrames(const Scenario& scenario);

// The EXR's channel names are the vocabulary's (shadowbench/vocabulary/names.h).

}  // namespace sb::reference
