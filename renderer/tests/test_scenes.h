#pragma once
// Tiny scenarios for the renderer tests, written as suite JSON so they go through the real parser.
#include "shadowbench/renderer/renderer.h"
#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/suite_parser.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>

namespace sb::test {

using Json = nlohmann::ordered_json;

// One scenario from its JSON, through the real suite parser (assets resolve in suites/); a parse
// error fails the test and gives an empty scenario.
inline Scenario parsedScenario(const Json& scenario) {
  Json suite = {{"scenarios", Json::array({scenario})}};
  Diagnostics d;
  Suite parsed = parseSuiteText(suite.dump(), "test.json", SHADOWBENCH_SOURCE_DIR "/suites", d);
  if (!d.empty()) {
    std::string all;
    for (const Diagnostic& i : d.items()) all += i.str() + "\n";
    ADD_FAILURE() << all;
    return Scenario{};
  }
  return parsed.scenarios.at(0);
}

// A 64x64 scenario with one procedural item; `patch` is merged into it (RFC 7386).
inline Scenario scenario(const std::string& procedural, const Json& params, const Json& lights, const Json& patch = Json::object()) {
  Json s = {{"name", "test"},
            {"description", "renderer test"},
            {"resolution", {64, 64}},
            {"frames", 1},
            {"warmup_frames", 0},
            {"camera", {{"eye", {0, 8, 4}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}}},
            {"lights", lights},
            {"geometry", Json::array({Json{{"procedural", procedural}, {"params", params}}})}};
  s.merge_patch(patch);
  return parsedScenario(s);
}

inline Json hardSunDown() { return Json::array({Json{{"type", "directional"}, {"direction", {0, -1, 0}}, {"angular_diameter_deg", 0}}}); }

// One renderer for the whole test binary: pipeline creation is the slow part on lavapipe.
inline Renderer& renderer() {
  static std::unique_ptr<Renderer> r = std::make_unique<Renderer>(RendererOptions{"", true});
  return *r;
}

// A validated renderer that traces its shadows another way (the ray-query variant, the benchmark's
// minimal raygen), one per way for the test binary.
inline Renderer& renderer(ShadowTracing tracing) {
  static std::map<ShadowTracing, std::unique_ptr<Renderer>> made;
  std::unique_ptr<Renderer>& r = made[tracing];
  if (!r) {
    RendererOptions o{"", true};
    o.shadowTracing = tracing;
    r = std::make_unique<Renderer>(o);
  }
  return *r;
}

inline void expectNoValidationMessages(const Renderer& r = renderer()) {
  ValidationCounts v = r.validation();
  EXPECT_EQ(v.errors, 0u);
  EXPECT_EQ(v.warnings, 0u);
  for (const std::string& m : v.messages) ADD_FAILURE() << m;
}

inline size_t pixelIndex(const FrameResult& f, int x, int y) { return static_cast<size_t>(y) * f.width + x; }

}  // namespace sb::test
