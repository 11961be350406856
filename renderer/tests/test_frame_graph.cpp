// The frame graph as data, from the list render() drives (passes/frame_graph.cpp): every input a pass
// declares is an output of the frame set-up or of a pass that runs before it, under the same binding;
// and every pass the timer knows is timed by exactly one entry of the graph.
#include "passes/accel/scene_buffers.h"
#include "passes/frame_pass.h"
#include "shared/sampling.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace sb::passes {
namespace {

TEST(FrameGraph, EveryInputIsProducedEarlier) {
  std::vector<std::pair<std::string, const SlotTable*>> order = {{"frame", &frameInputs()}, {"scene", &SceneBuffers::slots()}};
  Submission last = Submission::AccelerationStructures;
  for (const GraphEntry& e : frameGraph()) {
    EXPECT_GE(e.submission, last) << e.name << " is listed after a pass of a later submission";
    last = e.submission;
    order.emplace_back(std::string(e.name), &e.slots());
  }
  std::map<std::string, uint32_t> produced;  // name -> binding
  for (const auto& [pass, table] : order) {
    for (const Slot& s : *table) {
      if (s.use != SlotUse::Input) continue;
      auto it = produced.find(s.name);
      ASSERT_NE(it, produced.end()) << pass << " reads '" << s.name << "' that nothing before it writes";
      EXPECT_EQ(it->second, s.binding) << pass << " reads '" << s.name << "' under another binding";
    }
    for (const Slot& s : *table) {
      if (s.use == SlotUse::Output) produced[s.name] = s.binding;
    }
  }
  // What the renderer reads back into FrameResult.
  for (const char* name : {"depth", "normal", "motion", "position", "visibility", "hitT", "rays", "counters", "denoised", "shadowmap", "hybrid"}) {
    EXPECT_TRUE(produced.count(name)) << name;
  }
}

TEST(FrameGraph, EveryTimedPassIsOneEntrysAndNoUntimedOneIs) {
  std::map<Pass, std::string> timedBy;
  std::set<std::string_view> names;
  for (const GraphEntry& e : frameGraph()) {
    EXPECT_TRUE(names.insert(e.name).second) << "two entries named " << e.name;
    for (Pass p : e.timedAs) {
      EXPECT_TRUE(untimedReason(p).empty()) << e.name << " is timed as " << toString(p) << ", which the vocabulary says no frame times";
      EXPECT_TRUE(timedBy.emplace(p, std::string(e.name)).second) << toString(p) << " is timed by " << timedBy[p] << " and " << e.name;
    }
  }
  for (const auto& [name, p] : passTable()) {
    if (!untimedReason(p).empty()) continue;
    EXPECT_TRUE(timedBy.count(p)) << name << " is a timed pass that no entry of the graph times";
  }
}

// The shadow and denoise entries run only where there is something to trace: an empty scene after a
// traced one (the previous scenario's TLAS still alive) reads as pixels without a surface, and the
// denoised buffer is that visibility.
TEST(FrameGraph, AFrameWithNothingToTraceRunsNoShadowPass) {
  using test::Json;
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.3, -1, 0.2}}, {"angular_diameter_deg", 2}}});
  Scenario s = test::scenario("straight_edge_blocker", Json::object(), sun, {{"renderer", {{"denoiser", {{"enabled", true}}}}}});
  FrameResult traced = test::renderer().renderFrame(s, buildScene(s), 0);
  ASSERT_GT(traced.counters.raysTraced, 0u);
  ASSERT_TRUE(traced.passMs.count("shadows"));
  FrameResult empty = test::renderer().renderFrame(s, Scene{}, 0);
  EXPECT_EQ(empty.counters.raysTraced, 0u);
  EXPECT_FALSE(empty.passMs.count("shadows"));
  EXPECT_FALSE(empty.passMs.count("denoise"));
  EXPECT_FALSE(empty.passMs.count("tlas"));
  EXPECT_TRUE(empty.passMs.count("gbuffer"));
  ASSERT_EQ(empty.lights.size(), 1u);
  for (size_t p = 0; p < empty.coverage.size(); ++p) {
    ASSERT_EQ(empty.coverage[p], 0.0f) << p;
    ASSERT_EQ(empty.lights[0].visibility[p], 0.0f) << p;
    ASSERT_EQ(empty.lights[0].hitT[p], shared::kNoBlocker) << p;
    ASSERT_EQ(empty.lights[0].rays[p], 0.0f) << p;
    ASSERT_EQ(empty.lights[0].denoised[p], 0.0f) << p;
  }
  test::expectNoValidationMessages();
}

}  // namespace
}  // namespace sb::passes
