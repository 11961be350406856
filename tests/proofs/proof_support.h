#pragma once
// What the proofs share: scenarios written as suite JSON (so they go through the real parser), one
// Vulkan renderer per test binary under the validation layer, the Embree reference on the same scene,
// and the masks and per-pixel statistics the proofs compare them with.
#include "test_scenes.h"

#include "shadowbench/reference/reference.h"
#include "shadowbench/renderer/renderer.h"
#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/suite_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace sb::proof {

using test::Json;

// A still scenario: `geometry` is the suite's geometry array; `patch` is merged in last (RFC 7386).
inline Scenario scenario(const Json& geometry, const Json& lights, const Json& camera, const Json& patch = Json::object()) {
  Json s = {{"name", "proof"},
            {"description", "renderer against reference"},
            {"resolution", {64, 64}},
            {"frames", 1},
            {"warmup_frames", 0},
            {"camera", camera},
            {"lights", lights},
            {"geometry", geometry}};
  s.merge_patch(patch);
  return test::parsedScenario(s);
}

// One renderer for the whole test binary (pipeline creation is the slow part on lavapipe), with the
// validation layer on: every proof also checks that it stayed silent.
using test::renderer;

inline void expectNoValidationMessages() {
  ValidationCounts v = renderer().validation();
  EXPECT_EQ(v.errors, 0u);
  EXPECT_EQ(v.warnings, 0u);
  for (const std::string& m : v.messages) ADD_FAILURE() << m;
}

inline reference::ReferenceFrame referenceFrame(const Scenario& s, const Scene& scene, uint32_t samples) {
  Scenario r = s;
  r.reference.samplesPerPixel = samples;
  r.reference.hitTSamples = 0;  // the proofs compare V only
  reference::ReferenceRenderer ref(r, scene);
  return ref.render(0);
}

// Pixels both renderers cover, with a covered 3x3 neighbourhood in both: silhouettes, where a raster
// sample and a primary ray may see different surfaces, are left out.
inline std::vector<uint8_t> interiorMask(const FrameResult& f, const reference::ReferenceFrame& r) {
  const int w = static_cast<int>(f.width), h = static_cast<int>(f.height);
  std::vector<uint8_t> m(f.coverage.size(), 0);
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          size_t q = static_cast<size_t>(y + dy) * w + (x + dx);
          all = all && f.coverage[q] > 0.0f && r.coverage[q] > 0.0f;
        }
      }
      m[static_cast<size_t>(y) * w + x] = all ? 1 : 0;
    }
  }
  return m;
}

// Per pixel: the sum and sum of squares of a light's V over frames, so the mean and the frame-to-frame
// variance of the renderer's estimate come out of one pass.
struct PixelMoments {
  std::vector<double> sum, sumSquares;
  uint32_t frames = 0;
  explicit PixelMoments(size_t pixels) : sum(pixels, 0.0), sumSquares(pixels, 0.0) {}
  void add(const std::vector<float>& v) {
    for (size_t p = 0; p < v.size(); ++p) {
      sum[p] += v[p];
      sumSquares[p] += static_cast<double>(v[p]) * v[p];
    }
    ++frames;
  }
  double mean(size_t p) const { return sum[p] / frames; }
  // Unbiased sample variance of one frame's estimate.
  double variance(size_t p) const {
    double m = mean(p);
    return frames > 1 ? std::max(0.0, (sumSquares[p] - frames * m * m) / (frames - 1)) : 0.0;
  }
};

// Frames first .. first + count - 1 of light 0, accumulated.
inline PixelMoments accumulate(const Scenario& s, const Scene& scene, uint32_t first, uint32_t count) {
  PixelMoments m(static_cast<size_t>(s.width) * s.height);
  for (uint32_t k = first; k < first + count; ++k) m.add(renderer().renderFrame(s, scene, k).lights.at(0).visibility);
  return m;
}

}  // namespace sb::proof
