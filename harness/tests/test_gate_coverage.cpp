// The parser refuses a gate that no run of its scenario could measure (scene/src/settings_in_use.cpp),
// and measure() decides what a run does measure: this holds the two in step. Over every metric, buffer
// and region, on scenarios that differ in what their passes write (the denoiser or shadow maps on or off), in what
// moves and in how many frames have a reference, each gate the parser accepts finds its key among the
// run's metrics, and each image or temporal gate it refuses gets no value from the run.
#include "shadowbench/harness/gates.h"
#include "shadowbench/harness/measure.h"
#include "shadowbench/vocabulary/metric_catalogue.h"
#include "shadowbench/scene/suite_parser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

namespace sb {
namespace {

using Json = nlohmann::ordered_json;
constexpr uint32_t kSide = 16;

Json variantScenario(const Json& patch) {
  Json s = Json::parse(R"({"name": "v", "description": "d", "resolution": [16, 16], "frames": 3,
    "camera": {"eye": [0, 5, 5], "target": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, -1, 0], "angular_diameter_deg": 2}],
    "geometry": [{"procedural": "straight_edge_blocker"}]})");
  s.merge_patch(patch);
  return s;
}

std::optional<Scenario> parse(const Json& scenario) {
  Diagnostics d;
  Suite s = parseSuiteText(Json{{"scenarios", Json::array({scenario})}}.dump(), "coverage.json", SCENE_TEST_SUITES, d);
  if (!d.empty()) return std::nullopt;
  return s.scenarios.at(0);
}

// Frames and references with the channels the renderer and the reference write for this scenario.
Measurements fakeRun(const Scenario& s) {
  Measurements m;
  const size_t n = static_cast<size_t>(kSide) * kSide;
  auto edge = [&](float shift) {
    std::vector<float> v(n);
    for (size_t p = 0; p < n; ++p) v[p] = std::clamp((static_cast<float>(p % kSide) - 7.0f + shift) / 3.0f, 0.0f, 1.0f);
    return v;
  };
  for (uint32_t k = 0; k < s.frames; ++k) {
    RenderedFrame f;
    f.buffers = ChannelImage(kSide, kSide);
    f.buffers.add("V.0") = edge(0.1f * static_cast<float>(k % 2));
    if (s.renderer.denoiser.enabled) f.buffers.add("denoised.0") = edge(0.0f);
    if (s.renderer.shadowMaps.enabled) f.buffers.add("shadowmap.0") = edge(0.3f);
    if (s.renderer.shadowMaps.hybrid()) f.buffers.add("raytraced.0") = edge(0.2f);
    f.buffers.add("rays.0", 1.0f);
    f.buffers.add("motion.X", 0.0f);
    f.buffers.add("motion.Y", 0.0f);
    f.passMs["shadows"] = 1.0 + 0.1 * k;
    f.counters = {{"rays_cast", static_cast<double>(n)}, {"as_build_ms", 1.0}, {"as_bytes", 1024.0}, {"blas_built", 0.0}, {"blas_refit", 0.0}, {"rays_skipped_faces_away.light0", 0.0},
                  {"rays_skipped_out_of_range.light0", 0.0}, {"rays_skipped_outside_cone.light0", 0.0}};
    m.frames.push_back(f);
    const auto& listed = s.reference.frames;
    if (!listed.empty() && std::find(listed.begin(), listed.end(), k) == listed.end()) continue;
    ReferenceFrame r;
    r.buffers = ChannelImage(kSide, kSide);
    r.buffers.add("V.0") = edge(0.0f);
    r.buffers.add("V_stderr.0", 0.001f);
    r.buffers.add("culled.0", 0.0f);
    r.buffers.add("coverage", 1.0f);
    std::vector<float>& depth = r.buffers.add("depth", 0.5f);
    for (size_t p = n / 2; p < n; ++p) depth[p] = 0.9f;  // a depth edge across the middle
    for (const char* axis : {"P.X", "P.Y", "P.Z"}) r.buffers.add(axis, 1.0f);
    m.references[k] = r;
  }
  m.repeat = m.frames.front();
  return m;
}

struct Variant {
  const char* label;
  Json patch;
};

const Json kMovingCamera = Json::parse(R"({"eye": null, "target": null,
    "path": [{"t": 0, "eye": [0, 5, 5], "target": [0, 0, 0]}, {"t": 1, "eye": [1, 5, 5], "target": [0, 0, 0]}]})");

std::vector<Variant> variants() {
  return {
      {"still, denoiser on", Json{{"renderer", {{"denoiser", {{"enabled", true}}}}}}},
      {"still, denoiser off", Json::object()},
      {"still, shadow maps on", Json{{"renderer", {{"shadow_maps", {{"enabled", true}}}}}}},
      {"camera moves", Json{{"camera", kMovingCamera}, {"renderer", {{"denoiser", {{"enabled", true}}}}}}},
      {"light moves", Json::parse(R"({"lights": [{"type": "point", "position": [0, 5, 0], "keyframes": [{"t": 0}, {"t": 1, "position": [1, 5, 0]}]}]})")},
      {"one frame", Json{{"frames", 1}}},
      {"camera moves, two references", Json{{"camera", kMovingCamera}, {"reference", {{"frames", {0, 2}}}}}},
      {"camera moves, one reference", Json{{"camera", kMovingCamera}, {"reference", {{"frames", {1}}}}}},
      {"camera moves, shadow maps on", Json{{"camera", kMovingCamera}, {"renderer", {{"shadow_maps", {{"enabled", true}}}}}}},
      {"still, hybrid", Json{{"renderer", {{"shadow_maps", {{"enabled", true}, {"ray_traced_distance", 8}, {"blend_width", 4}}}}}}},
  };
}

GateResult evaluate(const Scenario& s, const GateSpec& g) {
  Measurements m = fakeRun(s);
  return evaluateGates(s, {g}, measure(s, m), passStats(m), std::nullopt).at(0);
}

TEST(GateCoverage, WhatTheParserAcceptsIsMeasuredAndWhatItRefusesIsNot) {
  size_t accepted = 0, refused = 0;
  for (const Variant& v : variants()) {
    std::optional<Scenario> plain = parse(variantScenario(v.patch));
    ASSERT_TRUE(plain) << v.label;
    for (const MetricInfo& info : metricCatalogue()) {
      for (const char* buffer : {"visibility", "denoised", "shadowmap", "raytraced", "accumulated"}) {
        for (const char* region : {"all", "penumbra", "before_blend"}) {
          Json gate{{"metric", info.name}, {"buffer", buffer}, {"region", region}, {"threshold", 1}};
          if (info.needsPass) gate["pass"] = "shadows";
          Json scenario = variantScenario(v.patch);
          scenario["gates"] = Json::array({gate});
          const std::string what = std::string(v.label) + ": " + gate.dump();
          if (std::optional<Scenario> s = parse(scenario)) {
            ++accepted;
            GateResult r = evaluate(*s, s->gates.at(0));
            EXPECT_EQ(r.reason.find("the run did not measure"), std::string::npos) << what << " is accepted but " << r.reason;
            continue;
          }
          // A cost gate's buffer and region are refused because they would be ignored, not unmeasured.
          if (info.kind != MetricKind::Image && info.kind != MetricKind::Temporal) continue;
          ++refused;
          GateSpec g;
          g.name = "refused";
          g.metric = std::string(info.name);
          for (const auto& e : bufferNames())
            if (e.name == buffer) g.buffer = e.value;
          g.region = std::string(region) == "all" ? Region::All : Region::Penumbra;
          g.threshold = 1.0;
          EXPECT_EQ(evaluate(*plain, g).verdict, Verdict::Inconclusive) << what << " is refused, but a run measures it";
        }
      }
    }
  }
  EXPECT_GT(accepted, 100u);
  EXPECT_GT(refused, 50u);
}

// A versus gate the parser accepts reads two buffers the run measured, and its value is their difference.
TEST(GateCoverage, AnAcceptedVersusGateReadsBothBuffers) {
  size_t accepted = 0;
  for (const Variant& v : variants()) {
    for (const char* a : {"visibility", "denoised", "shadowmap", "accumulated"}) {
      for (const char* b : {"visibility", "denoised", "shadowmap", "accumulated"}) {
        Json scenario = variantScenario(v.patch);
        scenario["gates"] = Json::array({Json{{"metric", "rmse"}, {"buffer", a}, {"versus", b}, {"region", "all"}, {"threshold", 1}}});
        std::optional<Scenario> s = parse(scenario);
        if (!s) continue;
        ++accepted;
        Measurements m = fakeRun(*s);
        MetricMap metrics = measure(*s, m);
        GateResult r = evaluateGates(*s, s->gates, metrics, passStats(m), std::nullopt).at(0);
        const std::string ka = std::string("rmse/") + a + "/all/light0", kb = std::string("rmse/") + b + "/all/light0";
        ASSERT_TRUE(r.value.value) << v.label << ": " << a << " vs " << b << ": " << r.reason;
        EXPECT_DOUBLE_EQ(*r.value.value, *metrics.at(ka).value - *metrics.at(kb).value);
        EXPECT_EQ(r.metric, ka + " - " + kb);
      }
    }
  }
  EXPECT_GT(accepted, 10u);
}

TEST(GateCoverage, AnAcceptedAgainstGateReadsTheMetricBetweenTheTwoBuffers) {
  size_t accepted = 0;
  for (const Variant& v : variants()) {
    for (const char* a : {"visibility", "denoised", "shadowmap", "raytraced"}) {
      for (const char* b : {"visibility", "denoised", "shadowmap", "raytraced"}) {
        Json scenario = variantScenario(v.patch);
        scenario["gates"] = Json::array({Json{{"metric", "rmse"}, {"buffer", a}, {"against", b}, {"region", "all"}, {"threshold", 1}}});
        std::optional<Scenario> s = parse(scenario);
        if (!s) continue;
        ++accepted;
        Measurements m = fakeRun(*s);
        GateResult r = evaluateGates(*s, s->gates, measure(*s, m), passStats(m), std::nullopt).at(0);
        ASSERT_TRUE(r.value.value) << v.label << ": " << a << " against " << b << ": " << r.reason;
        EXPECT_EQ(r.metric, std::string("rmse/") + a + "-against-" + b + "/all/light0");
        // The fake run's buffers are one edge shifted by 0, 0.1 (odd frames), 0.3 and 0.2 pixels: never equal.
        EXPECT_GT(*r.value.value, 0.0) << v.label << ": " << a << " against " << b;
      }
    }
  }
  EXPECT_GT(accepted, 6u);
}

// Nothing writes the final buffer, so a run never has it: the parser refuses it on every scenario.
TEST(GateCoverage, TheFinalBufferIsNeverMeasuredNorAccepted) {
  for (const Variant& v : variants()) {
    Json scenario = variantScenario(v.patch);
    scenario["gates"] = Json::parse(R"([{"metric": "rmse", "buffer": "final", "threshold": 1}])");
    EXPECT_FALSE(parse(scenario)) << v.label;
    std::optional<Scenario> plain = parse(variantScenario(v.patch));
    ASSERT_TRUE(plain);
    GateSpec g;
    g.name = "final";
    g.metric = "rmse";
    g.buffer = BufferName::Final;
    g.threshold = 1.0;
    EXPECT_EQ(evaluate(*plain, g).verdict, Verdict::Inconclusive) << v.label;
  }
}

}  // namespace
}  // namespace sb
