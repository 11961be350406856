// The frame graph: every pass of a frame, in the order it runs. renderer.cpp records them from this
// list and tests/test_frame_graph.cpp checks it; a new pass is its folder and one line here.
#include "passes/accel/accel_pass.h"
#include "passes/denoise/denoise_pass.h"
#include "passes/frame_pass.h"
#include "passes/gbuffer/gbuffer_pass.h"
#include "passes/hybrid/hybrid_pass.h"
#include "passes/shadow_maps/shadow_map_pass.h"
#include "passes/shadows/shadow_pass.h"

namespace sb::passes {

const std::vector<GraphEntry>& frameGraph() {
  using S = Submission;
  using M = GraphEntry::Made;
  // clang-format off
  static const std::vector<GraphEntry> graph = {
      {"accel",              S::AccelerationStructures, &AccelPass::slots,   &AccelPass::runs,            &AccelPass::make,              M::WithRenderer, {Pass::Blas, Pass::Tlas}},
      {"gbuffer",            S::Frame,                  &GBufferPass::slots, &GBufferPass::runsJittered,   &GBufferPass::makeJittered,   M::WithRenderer, {Pass::Gbuffer}},
      {"gbuffer_unjittered", S::Frame,                  &GBufferPass::slots, &GBufferPass::runsUnjittered, &GBufferPass::makeUnjittered, M::WithRenderer, {Pass::GbufferUnjittered}},
      {"shadow_maps",        S::Frame,                  &ShadowMapPass::slots, &ShadowMapPass::runs,       &ShadowMapPass::make,          M::OnFirstRun,   {Pass::ShadowMaps}},
      {"shadows",            S::Frame,                  &ShadowPass::slots,  &ShadowPass::runs,           &ShadowPass::make,             M::WithRenderer, {Pass::Shadows}},
      {"denoise",            S::Frame,                  &DenoisePass::slots, &DenoisePass::runs,          &DenoisePass::make,            M::OnFirstRun,   {Pass::Denoise}},
      {"hybrid",             S::Frame,                  &HybridPass::slots,  &HybridPass::runs,           &HybridPass::make,             M::OnFirstRun,   {Pass::Hybrid}},
  };
  // clang-format on
  return graph;
}

}  // namespace sb::passes
