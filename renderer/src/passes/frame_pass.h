#pragma once
// The frame graph's moving parts: what a pass sees of the frame (FrameContext), what it does with it
// (FramePass), and how the graph lists it (GraphEntry). renderer.cpp drives frameGraph() in order and
// the frame-graph test checks the same list, so a new pass is its folder and one line in frame_graph.cpp.
#include "passes/pass.h"
#include "shadowbench/renderer/frame_result.h"
#include "shadowbench/renderer/renderer.h"
#include "shadowbench/scene/scenario.h"
#include "shadowbench/scene/scene.h"
#include "vk/buffers.h"
#include "vk/descriptors.h"
#include "vk/timer.h"

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sb::passes {

class SceneBuffers;

// The frame is two submissions: the acceleration structures first, so that the TLAS exists before the
// frame's descriptors are written (a set may not change while a recorded command buffer uses it), then
// raster and ray tracing.
enum class Submission : uint8_t { AccelerationStructures, Frame };

struct FrameContext {
  const Scenario& scenario;
  const FrameGeometry& geometry;
  const SceneBuffers& sceneBuffers;
  vk::FrameDescriptors& descriptors;
  vk::PassTimer& timer;
  FrameCounters& counters;
  bool rebuilt = false;                              // SceneBuffers uploaded everything anew: new BLASes
  VkAccelerationStructureKHR tlas = VK_NULL_HANDLE;  // this frame's TLAS, once the accel pass built it
  uint32_t frame = 0;                                // the scenario's frame index
  std::vector<Light> lights;                         // the renderer's lights at the frame's time (debug scales applied), in the Frame submission
  // The frame's buffers by slot name, from the passes that ran; a later pass's output of a name
  // replaces an earlier one's (the non-jittered G-buffer's depth replaces the jittered one's).
  std::map<std::string, const vk::Buffer*, std::less<>> outputs;

  // Shadow rays need a TLAS and a light; without them every pixel is unlit and unshadowed alike (V 0).
  bool traced() const { return tlas != VK_NULL_HANDLE && !lights.empty(); }
};

class FramePass {
 public:
  virtual ~FramePass() = default;
  // Before its submission is recorded: sizes its outputs for the scenario and points the frame's
  // bindings at them.
  virtual void prepare(FrameContext&) {}
  virtual void record(VkCommandBuffer cmd, FrameContext& frame) = 0;
  // The buffer behind one of its output slots (nullptr for an output that is no buffer: the TLAS).
  virtual const vk::Buffer* output(std::string_view slot) const = 0;
};

// What a pass is built from.
struct PassDeps {
  const vk::Device& device;
  const vk::FrameDescriptors& descriptors;
  ShadowTracing tracing;
};

struct GraphEntry {
  std::string_view name;
  Submission submission;
  const SlotTable& (*slots)();
  // Whether it runs this frame; asked after the earlier passes of the frame have been recorded.
  bool (*runs)(const FrameContext&);
  std::unique_ptr<FramePass> (*make)(const PassDeps&);
  // Made with the renderer (so that one that cannot build its pipelines fails then), or the first time
  // it runs (pipeline creation is the slow part of a renderer's start; most scenarios never run it).
  enum class Made : uint8_t { WithRenderer, OnFirstRun } made;
  std::vector<Pass> timedAs;  // the timer's names for it (vocabulary/names.h)
};

// The passes in the order they run.
const std::vector<GraphEntry>& frameGraph();

}  // namespace sb::passes
