// The frame graph as data: every input a pass declares is an output of the frame set-up or of a pass
// that runs before it, under the same binding.
#include "passes/accel/accel_pass.h"
#include "passes/accel/scene_buffers.h"
#include "passes/denoise/denoise_pass.h"
#include "passes/gbuffer/gbuffer_pass.h"
#include "passes/shadows/shadow_pass.h"

#include <gtest/gtest.h>

#include <map>

namespace sb::passes {
namespace {

TEST(FrameGraph, EveryInputIsProducedEarlier) {
  const std::vector<std::pair<std::string, const SlotTable*>> order = {
      {"frame", &frameInputs()},   {"scene", &SceneBuffers::slots()}, {"accel", &AccelPass::slots()},
      {"gbuffer", &GBufferPass::slots()}, {"shadows", &ShadowPass::slots()}, {"denoise", &DenoisePass::slots()}};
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
  EXPECT_TRUE(produced.count("visibility"));
  EXPECT_TRUE(produced.count("denoised"));
}

}  // namespace
}  // namespace sb::passes
