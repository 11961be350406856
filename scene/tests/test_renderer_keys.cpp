// Every key the parser accepts under `renderer` is honoured or refused, never read and ignored: each
// is shown to change the renderer's output or timings by a named test, refused with its reason by a
// named parser case, or exempt by its nature (with the reason written here). A key the parser gains
// fails this test until it is one of the three; a renamed or removed test fails it too.
#include "shadowbench/scene/suite_keys.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace sb {
namespace {

struct Shown {
  const char* key;
  const char* file;  // relative to the source folder
  const char* test;  // "Suite, Name" as written in TEST(...) or TEST_P(...)
};

const Shown kShown[] = {
    {"renderer.depth_mode", "renderer/tests/test_depth_modes.cpp", "DepthModes, JitteredOriginsMove"},
    {"renderer.tile_size", "renderer/tests/test_settings.cpp", "Settings, TileSizeSetsWhereTheSeedPatternRepeats"},
    {"renderer.rays_per_pixel", "renderer/tests/test_settings.cpp", "Settings, RaysPerPixelIsTheSampleCountOfEveryPixel"},
    {"renderer.seed_frame_index", "renderer/tests/test_settings.cpp", "Settings, SeedFrameIndexMakesEachFramesNoiseItsOwn"},
    {"renderer.normal_offset", "renderer/tests/test_far_from_origin.cpp", "FarFromOriginControl, WithoutAnOffsetTheLitPixelsShowAcne"},
    {"renderer.adaptive.enabled", "renderer/tests/test_adaptive.cpp", "Adaptive, ExtraRaysOnlyNearThePenumbra"},
    {"renderer.adaptive.include_center", "tests/proofs/test_adaptive_unbiased.cpp", "AdaptiveAgainstReference, IncludingTheCentreIsMeasurablyBiased"},
    {"renderer.adaptive.visibility_threshold", "renderer/tests/test_settings.cpp", "Settings, AdaptiveVisibilityThresholdDecidesWhereExtraRaysGo"},
    {"renderer.adaptive.hit_t_threshold", "renderer/tests/test_settings.cpp", "Settings, AdaptiveHitTThresholdDecidesWhereExtraRaysGo"},
    {"renderer.denoiser.enabled", "renderer/tests/test_denoise.cpp", "Denoise, OneRayAPixelComesMuchCloserToTheConvergedShadow"},
    {"renderer.denoiser.radius", "renderer/tests/test_settings.cpp", "Settings, DenoiserRadiusCapsHowFarTheKernelReaches"},
    {"renderer.denoiser.edge_stopping", "renderer/tests/test_settings.cpp", "Settings, DenoiserEdgeStoppingChangesTheFilteredShadow"},
    {"renderer.denoiser.depth_sigma", "renderer/tests/test_settings.cpp", "Settings, DenoiserDepthSigmaChangesTheFilteredShadow"},
    {"renderer.denoiser.normal_sigma", "renderer/tests/test_settings.cpp", "Settings, DenoiserNormalSigmaChangesTheFilteredShadow"},
    {"renderer.shadow_maps.enabled", "renderer/tests/test_shadow_maps.cpp", "ShadowMaps, SoftSunPenumbraFollowsTheClosedForm"},
    {"renderer.shadow_maps.cascades", "renderer/tests/test_shadow_map_views.cpp", "ShadowMapViews, MoreCascadesGiveTheNearestFinerTexels"},
    {"renderer.shadow_maps.resolution", "renderer/tests/test_shadow_maps.cpp", "ShadowMaps, ResolutionAndSplitsSetTheEdgesTexel"},
    {"renderer.shadow_maps.split_lambda", "renderer/tests/test_shadow_maps.cpp", "ShadowMaps, ResolutionAndSplitsSetTheEdgesTexel"},
    {"renderer.shadow_maps.max_distance", "renderer/tests/test_shadow_maps.cpp", "ShadowMaps, NothingIsShadowedBeyondTheMaxDistance"},
    {"renderer.shadow_maps.stabilize", "renderer/tests/test_shadow_map_views.cpp", "ShadowMapViews, StabilisedCascadesMoveByWholeTexelsAndKeepTheirSize"},
    {"renderer.shadow_maps.depth_bias", "renderer/tests/test_shadow_maps.cpp", "ShadowMaps, DefaultBiasesShowNoAcneFarFromTheOriginAndNoBiasDoes"},
    {"renderer.shadow_maps.ray_traced_distance", "renderer/tests/test_hybrid.cpp", "Hybrid, RaysBeforeTheBandMapsBeyondAndABlendBetween"},
    {"renderer.shadow_maps.blend_width", "renderer/tests/test_hybrid.cpp", "Hybrid, ZeroWidthIsAStepAndAWiderBandSpreadsIt"},
    {"renderer.shadow_maps.slope_bias", "renderer/tests/test_shadow_maps.cpp", "ShadowMaps, DefaultBiasesShowNoAcneFarFromTheOriginAndNoBiasDoes"},
    {"renderer.debug.alpha_test", "renderer/tests/test_shadows.cpp", "Shadows, AlphaTestOnAndOffDifferOnFenceAndFoliage"},
    {"renderer.debug.translucent_layer_weight", "renderer/tests/test_settings.cpp", "Settings, TranslucentLayerWeightIsTheLightEachPaneTakes"},
    {"renderer.debug.adaptive_phase2_never", "renderer/tests/test_adaptive.cpp", "Adaptive, Phase2NeverGivesOneRayEverywhere"},
    {"renderer.debug.light_size_scale", "renderer/tests/test_settings.cpp", "Settings, LightSizeScaleWidensThePenumbraTheRendererSees"},
    {"renderer.debug.cone_scale", "renderer/tests/test_settings.cpp", "Settings, ConeScaleWidensOrNarrowsTheConeTheRendererSees"},
    {"renderer.debug.range_scale", "renderer/tests/test_settings.cpp", "Settings, RangeScaleLengthensOrShortensTheRangeTheRendererSees"},
    {"renderer.debug.blas_refit", "renderer/tests/test_animation.cpp", "Animation, BlasRefitOffRebuildsTheDeformedMeshEveryFrame"},
    {"renderer.debug.retrace", "renderer/tests/test_settings.cpp", "Settings, RetraceTracesRaysAgainAndChangesNothing"},
    {"renderer.debug.history_weight", "harness/tests/test_frame_loop.cpp", "FrameLoop, HistoryWeightBlendsThePreviousFrameIn"},
    {"renderer.debug.delay_ms", "harness/tests/test_frame_loop.cpp", "FrameLoop, DelayIsASleepAddedToThePassTime"},
    {"renderer.debug.fault", "renderer/tests/test_settings.cpp", "Settings, FaultCrashesOrHangsTheRenderer"},
};

// Refused unless they hold their default, by the parser case named (scene/tests/test_suite_parser.cpp).
struct Refused {
  const char* key;
  const char* parserCase;
};

// None today: every key is honoured (a combination may still be refused, as the hybrid with the denoiser is).
const std::vector<Refused> kRefused = {};

struct Exempt {
  const char* key;
  const char* why;
};

const Exempt kExempt[] = {
    {"renderer.adaptive", "an object: each of its keys is listed on its own"},
    {"renderer.denoiser", "an object: each of its keys is listed on its own"},
    {"renderer.shadow_maps", "an object: each of its keys is listed on its own"},
    {"renderer.debug", "an object: each of its keys is listed on its own"},
};

// Kinds whose keys are names, not settings: delay_ms takes a pass name, and one mechanism adds the
// delay to whichever pass is named (renderer.debug.delay_ms above shows it).
const std::set<std::string> kNameKinds = {"renderer.debug.delay_ms"};

std::string readSource(const std::string& file) {
  std::ifstream in(std::string(SHADOWBENCH_SOURCE_DIR) + "/" + file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::set<std::string> rendererKeys() {
  std::set<std::string> out;
  for (const auto& [kind, keys] : suiteKeys()) {
    const std::string k(kind);
    if (k != "renderer" && k.rfind("renderer.", 0) != 0) continue;
    if (kNameKinds.count(k)) continue;
    for (std::string_view key : keys) out.insert(k + "." + std::string(key));
  }
  return out;
}

TEST(RendererKeys, EachIsShownToTakeEffectRefusedOrExempt) {
  std::map<std::string, int> listed;
  for (const Shown& s : kShown) ++listed[s.key];
  for (const Refused& r : kRefused) ++listed[r.key];
  for (const Exempt& e : kExempt) ++listed[e.key];
  const std::set<std::string> keys = rendererKeys();
  for (const std::string& key : keys) {
    EXPECT_EQ(listed[key], 1) << key << ": give it a test that shows its effect, refuse it in the parser, or exempt it with the reason";
  }
  for (const auto& [key, n] : listed) EXPECT_TRUE(keys.count(key)) << key << " is listed here but the parser has no such key";
  for (const std::string& kind : kNameKinds) EXPECT_TRUE(suiteKeys().count(kind)) << kind;
}

TEST(RendererKeys, TheNamedTestsExist) {
  for (const Shown& s : kShown) {
    const std::string source = readSource(s.file);
    ASSERT_FALSE(source.empty()) << s.file;
    const bool found = source.find("TEST(" + std::string(s.test) + ")") != std::string::npos ||
                       source.find("TEST_P(" + std::string(s.test) + ")") != std::string::npos;
    EXPECT_TRUE(found) << s.key << ": no TEST(" << s.test << ") in " << s.file;
  }
  const std::string parserTests = readSource("scene/tests/test_suite_parser.cpp");
  for (const Refused& r : kRefused) {
    EXPECT_NE(parserTests.find("{\"" + std::string(r.parserCase) + "\","), std::string::npos) << r.key << ": no parser case " << r.parserCase;
  }
}

}  // namespace
}  // namespace sb
